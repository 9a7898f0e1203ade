matrix: pa6
fibre: e-glass
volume_fraction: 0.157
models: [mori-tanka]
