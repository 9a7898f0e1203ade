matrix: pa66
fibre: e-glass
volume_fraction: 0.157
