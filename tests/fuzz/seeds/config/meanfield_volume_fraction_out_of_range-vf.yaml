matrix: pa6
fibre: e-glass
volume_fraction: 1.2
