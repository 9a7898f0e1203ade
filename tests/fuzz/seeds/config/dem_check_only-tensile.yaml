scene: tensile
material: {E_mu: 10 GPa, r_mu: 0.5}
