particles: 100
compacty: 0.6
