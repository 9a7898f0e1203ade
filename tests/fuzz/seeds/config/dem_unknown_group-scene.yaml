material: {E_mu: 10 GPa, r_mu: 0.5}
groups:
  base: {plane: {axis: z, at: min}}
boundary:
  - {group: bse, fix: all}
