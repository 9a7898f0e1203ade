matrix: {E: 2 GPa, nu: 0.3
fibre: e-glass
