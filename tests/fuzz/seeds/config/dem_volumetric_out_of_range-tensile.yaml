scene: tensile
solver: linear-static
material: {E_mu: 10 GPa, r_mu: 0.5, volumetric: -2}
