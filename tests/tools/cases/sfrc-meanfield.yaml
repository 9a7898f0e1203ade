# Cases of tests/tools/test_cli.cpp; see tests/tools/README.md for the keys.
- name: meanfield_paper_example
  run: sfrc-meanfield {data}/examples/pa6-gf30-meanfield.yaml -o {tmp}/mf.h5 --json
  json: [models.mori-tanaka.E11, models.mori-tanaka.C, models.tandon-weng.nu12, models.halpin-tsai.G23,
         models.voigt.E22, models.reuss.nu23, models.hashin-shtrikman-lower.G12, models.hashin-shtrikman-upper.E11]
  stderr: [mori-tanaka, "9.233", "paper"]
  values: {models.mori-tanaka.E11: [9.233e9, 0.5e6]}  # the paper's Table 2
  creates: ["{tmp}/mf.h5"]

- name: meanfield_inline_overrides
  files:
    m.yaml: |
      matrix: {E: 2.03 GPa, nu: 0.33}
      fibre: {E: 72.5 GPa, nu: 0.22}
      volume_fraction: 0.157
  run: sfrc-meanfield m.yaml -o out.h5 --set shape_factor=5 --set models=[mori-tanaka,halpin-tsai] --set axis=z --json
  json: [models.mori-tanaka.E33]
  # Halpin-Tsai by hand: along z zeta = 2 x 5 (eta 0.75938) gives 5.0526 GPa, across it zeta = 2
  # (eta 0.920455) 3.0587 GPa; shape factor 18 or axis x would give other values.
  values: {models.halpin-tsai.E33: [5.05258e9, 1e5], models.halpin-tsai.E11: [3.05874e9, 1e5]}
  creates: ["{tmp}/out.h5"]

- name: meanfield_missing_file
  run: sfrc-meanfield {tmp}/nowhere.yaml -o {tmp}/x.h5
  exit: 1
  stderr: [nowhere.yaml, no such file]
  absent: ["{tmp}/x.h5"]

- name: meanfield_malformed_yaml
  files: {bad.yaml: "matrix: {E: 2 GPa, nu: 0.3\nfibre: e-glass\n"}
  run: sfrc-meanfield bad.yaml -o x.h5
  exit: 1
  stderr: [bad.yaml, malformed YAML, line]
  absent: ["{tmp}/x.h5"]

- name: meanfield_unknown_key
  files: {typo.yaml: "matrix: pa6\nfibre: e-glass\nvolume_fracton: 0.157\nvolume_fraction: 0.157\n"}
  run: sfrc-meanfield typo.yaml -o x.h5
  exit: 1
  stderr: [typo.yaml, volume_fracton, unknown key, "did you mean 'volume_fraction'"]
  absent: ["{tmp}/x.h5"]

- name: meanfield_negative_modulus
  files: {neg.yaml: "matrix: {E: -2.03 GPa, nu: 0.33}\nfibre: e-glass\nvolume_fraction: 0.157\n"}
  run: sfrc-meanfield neg.yaml -o x.h5
  exit: 1
  stderr: [neg.yaml, matrix.E, "-2.03 GPa", "(0.001, 1e+18) Pa"]
  absent: ["{tmp}/x.h5"]

- name: meanfield_poisson_too_large
  files: {nu.yaml: "matrix: {E: 2 GPa, nu: 0.5}\nfibre: e-glass\nvolume_fraction: 0.157\n"}
  run: sfrc-meanfield nu.yaml -o x.h5
  exit: 1
  stderr: [nu.yaml, matrix.nu, "0.5", "(-1, 0.5)"]
  absent: ["{tmp}/x.h5"]

- name: meanfield_volume_fraction_out_of_range
  files: {vf.yaml: "matrix: pa6\nfibre: e-glass\nvolume_fraction: 1.2\n"}
  run: sfrc-meanfield vf.yaml -o x.h5
  exit: 1
  stderr: [vf.yaml, volume_fraction, "1.2", "[0, 1]"]
  absent: ["{tmp}/x.h5"]

- name: meanfield_aspect_ratio_not_positive
  files: {sf.yaml: "matrix: pa6\nfibre: e-glass\nvolume_fraction: 0.157\nshape_factor: 0\n"}
  run: sfrc-meanfield sf.yaml -o x.h5
  exit: 1
  stderr: [sf.yaml, shape_factor, "(0, inf)"]
  absent: ["{tmp}/x.h5"]

- name: meanfield_wrong_unit
  files: {unit.yaml: "matrix: {E: 2.03 mm, nu: 0.33}\nfibre: e-glass\nvolume_fraction: 0.157\n"}
  run: sfrc-meanfield unit.yaml -o x.h5
  exit: 1
  stderr: [unit.yaml, matrix.E, wrong unit, pressure]
  absent: ["{tmp}/x.h5"]

- name: meanfield_unknown_model
  files: {mod.yaml: "matrix: pa6\nfibre: e-glass\nvolume_fraction: 0.157\nmodels: [mori-tanka]\n"}
  run: sfrc-meanfield mod.yaml -o x.h5
  exit: 1
  stderr: [mod.yaml, models, mori-tanka, mori-tanaka]
  absent: ["{tmp}/x.h5"]

- name: meanfield_unknown_material
  files: {mat.yaml: "matrix: pa66\nfibre: e-glass\nvolume_fraction: 0.157\n"}
  run: sfrc-meanfield mat.yaml -o x.h5
  exit: 1
  stderr: [mat.yaml, matrix, pa66, no such material]
  absent: ["{tmp}/x.h5"]

- name: meanfield_nan_value
  files: {nan.yaml: "matrix: pa6\nfibre: e-glass\nvolume_fraction: .nan\n"}
  run: sfrc-meanfield nan.yaml -o x.h5
  exit: 1
  stderr: [nan.yaml, volume_fraction]
  absent: ["{tmp}/x.h5"]

- name: meanfield_needs_output
  run: sfrc-meanfield {data}/examples/pa6-gf30-meanfield.yaml
  exit: 2
  stderr: [-o OUTPUT]
  absent: ["{tmp}/pa6-gf30-meanfield.h5", "{data}/examples/pa6-gf30-meanfield.h5"]

- name: meanfield_version
  run: sfrc-meanfield --version
  exit: 0
  stdout: ["sfrc-meanfield 0.1.0 (git "]  # the project's version (CMakeLists.txt)


- name: meanfield_modulus_out_of_range_names_it
  files: {m.yaml: "matrix: {E: 1e308, nu: 0.33}\nfibre: e-glass\nvolume_fraction: 0.157\n"}
  run: sfrc-meanfield m.yaml -o m.h5
  exit: 1
  stderr: [m.yaml, matrix.E, 1e308, "(0.001, 1e+18) Pa"]
  absent: ["{tmp}/m.h5"]
