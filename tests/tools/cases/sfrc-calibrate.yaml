# Cases of tests/tools/test_cli.cpp for sfrc-calibrate; see tests/tools/README.md for the keys.
- name: calibrate_and_use_in_dem
  files:
    cal.yaml: |
      r_mu: [0.1, 0.2, 0.4, 0.6, 0.9]
      axes: [x]
      degree: {P: 2, S: 2}
      targets: {matrix: pa6, fibre: e-glass}
    tensile.yaml: |
      scene: tensile
      material: pa6
  run: >-
    sfrc-pack -o pack.h5 --set particles=400 --set compacity=0.55 -q &&
    {bin}/sfrc-calibrate cal.yaml pack.h5 -o cal.h5 -q &&
    {bin}/sfrc-dem tensile.yaml pack.h5 cal.h5 -o run.h5 -q &&
    {bin}/sfrc-calibrate cal.yaml pack.h5 -o cal2.h5 --json
  json: [nu_min, nu_max, fit_error_r, fit_error_E, P, S, targets.matrix.r_mu, targets.matrix.E_mu, targets.matrix.note,
         targets.matrix.nu_used, targets.fibre.E_check, grid]
  # The check tensile test at the calibrated (r_mu, E_mu) gives back the targets' moduli (5 %).
  values: {targets.fibre.E_check: [72.5e9, 3.6e9], targets.matrix.E_check: [2.03e9, 0.1e9]}
  creates: ["{tmp}/cal.h5", "{tmp}/run.h5"]

- name: calibrate_too_few_points
  run: sfrc-pack -o pack.h5 --set particles=300 --set compacity=0.55 -q && {bin}/sfrc-calibrate pack.h5 -o cal.h5 --set r_mu=[0.1,0.5]
  exit: 1
  stderr: [r_mu, too few grid points]
  absent: ["{tmp}/cal.h5"]

- name: calibrate_radius_ratio_out_of_range
  run: sfrc-pack -o pack.h5 --set particles=300 --set compacity=0.55 -q && {bin}/sfrc-calibrate pack.h5 -o cal.h5 --set r_mu=[0.1,0.5,1.5]
  exit: 1
  stderr: [r_mu, "1.5", "(0, 1]"]
  absent: ["{tmp}/cal.h5"]

- name: calibrate_negative_target_modulus
  run: >-
    sfrc-pack -o pack.h5 --set particles=300 --set compacity=0.55 -q &&
    {bin}/sfrc-calibrate pack.h5 -o cal.h5 --set 'targets.m={E: -2 GPa, nu: 0.3}'
  exit: 1
  stderr: [targets.m.E, "(0.001, 1e+18) Pa"]
  absent: ["{tmp}/cal.h5"]

- name: calibrate_unknown_key
  run: sfrc-calibrate --check --set nu_mue=0.3
  exit: 1
  stderr: [nu_mue, "did you mean 'nu_mu'"]
  absent: ["{tmp}/calibration.h5"]

- name: calibrate_wrong_kind
  run: sfrc-fibres -o fibres.h5 -q && {bin}/sfrc-calibrate fibres.h5 -o cal.h5
  exit: 1
  stderr: [fibres.h5, wrong kind]
  absent: ["{tmp}/cal.h5"]

- name: calibrate_repeated_grid_points
  run: sfrc-pack -o pack.h5 --set particles=300 --set compacity=0.55 -q && {bin}/sfrc-calibrate pack.h5 -o cal.h5 --set r_mu=[0.5,0.5,0.5,0.5]
  exit: 1
  stderr: [r_mu, given twice, distinct]
  absent: ["{tmp}/cal.h5"]

- name: calibrate_wrong_kind_does_not_name_another_tool
  run: sfrc-fibres -o f.h5 -q && {bin}/sfrc-calibrate f.h5 -o cal.h5
  exit: 1
  stderr: [f.h5, "the specimen is a 'packing'"]
  absent: ["{tmp}/cal.h5"]

# The calibration over (r_mu, b): PA6's nu = 0.33, past the beams' limit on this packing
# (~0.26), is reached with the volumetric term, and sfrc-dem maps (E, nu) through it to the
# same b; its tensile test gives back nu and E (the inputs).
- name: calibrate_over_b_reaches_pa6_poisson_ratio
  files:
    cal.yaml: |
      r_mu: [0.05, 0.2, 0.4, 0.7]
      volumetric: [-0.6, -0.3]
      axes: [x]
      degree: {P: 2, S: 2, r: 2, b: 2}
      targets: {matrix: {E: 3 GPa, nu: 0.33}}
    tensile.yaml: |
      scene: tensile
      material: {E: 3 GPa, nu: 0.33}
      tensile: {axis: x}
      solver: linear-static
  run: >-
    sfrc-pack -o pack.h5 --set particles=400 --set compacity=0.55 -q &&
    {bin}/sfrc-calibrate cal.yaml pack.h5 -o cal.h5 -q &&
    {bin}/sfrc-dem tensile.yaml pack.h5 cal.h5 -o run.h5 --json
  json: [phases.0.volumetric, phases.0.r_mu, tensile.E]
  values: {tensile.nu: [0.33, 0.01], tensile.E: [3.0e9, 0.09e9], phases.0.nu_used: [0.33, 1e-12]}
  creates: ["{tmp}/cal.h5", "{tmp}/run.h5"]

- name: calibrate_volumetric_out_of_range
  run: sfrc-pack -o pack.h5 --set particles=300 --set compacity=0.55 -q && {bin}/sfrc-calibrate pack.h5 -o cal.h5 --set volumetric=[-1.5]
  exit: 1
  stderr: [volumetric, "-1.5", "[-0.9, 4]"]
  absent: ["{tmp}/cal.h5"]

# Found by tests/fuzz/fuzz_files: a NaN fit degree in a calibration file was cast to an integer
# (undefined behaviour); now an error naming the attribute and its range.
- name: calibrate_file_with_nan_degree_is_refused_by_dem
  files:
    cal.yaml: |
      r_mu: [0.1, 0.3, 0.5]
      volumetric: [-0.3]
      axes: [x]
      degree: {P: 2, S: 2, r: 2, b: 1}
    tensile.yaml: |
      scene: tensile
      material: {E: 3 GPa, nu: 0.3}
  run: >-
    sfrc-pack -o pack.h5 --set particles=300 --set compacity=0.55 -q &&
    {bin}/sfrc-calibrate cal.yaml pack.h5 -o cal.h5 -q &&
    /usr/bin/python3 -c "import h5py; f = h5py.File('cal.h5', 'r+'); f['calibration/volumetric'].attrs['degree_r'] = float('nan')" &&
    {bin}/sfrc-dem tensile.yaml pack.h5 cal.h5 -o run.h5
  exit: 1
  stderr: [cal.h5, "@degree_r", "an integer in [0, 8]"]
  absent: ["{tmp}/run.h5"]
