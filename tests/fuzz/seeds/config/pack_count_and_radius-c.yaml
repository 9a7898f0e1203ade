particles: 100
mean_radius: 10 um
