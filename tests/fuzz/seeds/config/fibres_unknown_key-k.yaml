scale_ratio: 1.5
seeed: 3
