matrix: {E: 1e308, nu: 0.33}
fibre: e-glass
volume_fraction: 0.157
