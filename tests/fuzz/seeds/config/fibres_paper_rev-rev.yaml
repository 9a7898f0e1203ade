fibre_diameter: 10 um
shape_factor: 18
volume_fraction: 15.7 %
scale_ratio: 1.5
seed: 1
