matrix: {E: 2 GPa, nu: 0.3}
fibre: {E: 10 GPa, nu: 0.3}
volume_fraction: 0.25
shape_factor: 10
models: [voigt]
