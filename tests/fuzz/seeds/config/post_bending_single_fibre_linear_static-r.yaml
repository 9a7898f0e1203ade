report: bending
reference: paper-bending
reference_row: single
cut: {axis: x, at: 0.5 mm}
