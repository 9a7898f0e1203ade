r_mu: [0.1, 0.2, 0.4, 0.6, 0.9]
axes: [x]
degree: {P: 2, S: 2}
targets: {matrix: pa6, fibre: e-glass}
