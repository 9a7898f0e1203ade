shape_factor: 18
fibre_length: 180 um
