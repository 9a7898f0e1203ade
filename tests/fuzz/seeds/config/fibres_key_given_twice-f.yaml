volume_fraction: 0.1
seed: 3
volume_fraction: 0.2
