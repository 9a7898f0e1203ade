layout: single
box_size: [5 mm, 1 mm, 1 mm]
seed: 3
