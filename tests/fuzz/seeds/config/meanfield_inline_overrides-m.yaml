matrix: {E: 2.03 GPa, nu: 0.33}
fibre: {E: 72.5 GPa, nu: 0.22}
volume_fraction: 0.157
