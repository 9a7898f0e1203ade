scene: tensile
solver: explicit
material: {E_mu: 10 GPa, r_mu: 0.5, density: 1000 kg/m^3}
loading: {periods: 100}
output: {frames: 4}
