scene: bending
solver: linear-static
physics: [beams, interface_links]
matrix: {E_mu: 10 GPa, r_mu: 0.3, density: 1140 kg/m^3}
fibre: {E_mu: 250 GPa, r_mu: 0.3, density: 2540 kg/m^3}
interface_links: {surface: fibres, normal_strength: 10 MPa, shear_strength: 10 MPa, area: beam, stiffness: beam, G_Ic: 8 J/m^2, G_IIc: 5 J/m^2}
bending: {displacement: 0.01 mm}
output: {frames: 0}
