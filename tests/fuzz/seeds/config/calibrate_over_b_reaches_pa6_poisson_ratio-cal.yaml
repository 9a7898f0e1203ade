r_mu: [0.05, 0.2, 0.4, 0.7]
volumetric: [-0.6, -0.3]
axes: [x]
degree: {P: 2, S: 2, r: 2, b: 2}
targets: {matrix: {E: 3 GPa, nu: 0.33}}
