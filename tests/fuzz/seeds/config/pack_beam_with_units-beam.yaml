particles: 3000
box_size: [4.5 mm, 0.6 mm, 0.3 mm]
periodic: [true, false, false]
compacity: 0.55
polydispersity: 0.3
epsilon: 0.08
seed: 3
