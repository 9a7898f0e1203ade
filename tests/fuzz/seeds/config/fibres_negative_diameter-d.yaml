fibre_diameter: -10 um
