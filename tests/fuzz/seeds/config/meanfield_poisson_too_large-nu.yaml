matrix: {E: 2 GPa, nu: 0.5}
fibre: e-glass
volume_fraction: 0.157
