matrix: pa6
fibre: e-glass
tolerance: 1e-4
load: normal
