scene: bending
solver: linear-static
physics: [beams, interface_links]
matrix: {E_mu: 10 GPa, r_mu: 0.3, density: 1140 kg/m^3}
fibre: {E_mu: 250 GPa, r_mu: 0.3, density: 2540 kg/m^3}
interface_links: {surface: fibres, normal_strength: 6.24e3 MPa, shear_strength: 2.496e4 MPa, area: beam, stiffness: beam, G_Ic: 0.5 N/mm, G_IIc: 0.5 N/mm}
bending: {displacement: 0.01 mm}
output: {frames: 0}
