scene: delamination
physics: [beams, interface_links]
material: {E_mu: 50 GPa, r_mu: 0.5, density: 1500 kg/m^3}
interface_links: {normal_strength: 60 MPa, shear_strength: 60 MPa, G_Ic: 300 J/m^2, G_IIc: 300 J/m^2, precrack: {length: 20 mm}}
delamination: {test: DCB, displacement: 0.3 mm, E: 20 GPa}
