matrix: pa6
fibre: e-glass
volume_fracton: 0.157
volume_fraction: 0.157
