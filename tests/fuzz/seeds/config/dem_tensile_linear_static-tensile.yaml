scene: tensile
solver: linear-static
material: {E_mu: 10 GPa, r_mu: 0.5}
tensile: {axis: x, strain: 1e-4}
