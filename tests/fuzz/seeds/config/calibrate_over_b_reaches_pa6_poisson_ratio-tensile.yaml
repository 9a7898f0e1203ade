scene: tensile
material: {E: 3 GPa, nu: 0.33}
tensile: {axis: x}
solver: linear-static
