layout: single
box_size: [5 mm, 1 mm, 1 mm]
fibre_diameter: 0.45454545 mm
