matrix: {E: 2.03 mm, nu: 0.33}
fibre: e-glass
volume_fraction: 0.157
