scene: tensile
solver: linear-static
material: {E: 3 GPa, nu: 0.33, volumetric: -0.4}
