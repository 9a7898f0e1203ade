scene: bending
solver: linear-static
material: {E_mu: 10 GPa, r_mu: 0.3, density: 1000 kg/m^3}
bending: {displacement: 0.01 mm}
output: {frames: 0}
