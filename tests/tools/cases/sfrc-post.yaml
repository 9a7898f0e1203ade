# Cases of tests/tools/test_cli.cpp; see tests/tools/README.md for the keys.
- name: post_effective_table
  files: {t.yaml: "report: effective-table\nreference: paper-table2\n"}
  run: sfrc-meanfield {data}/examples/pa6-gf30-meanfield.yaml -o mf.h5 -q && {bin}/sfrc-post t.yaml mf.h5 -o report --json
  json: [models.mori-tanaka.E11, files, text]
  values: {models.mori-tanaka.E11: [9.233e9, 0.5e6]}  # the paper's Table 2
  creates: ["{tmp}/report/table.csv", "{tmp}/report/table.md"]

- name: post_unknown_report
  run: sfrc-meanfield {data}/examples/pa6-gf30-meanfield.yaml -o mf.h5 -q && {bin}/sfrc-post mf.h5 -o report --set report=tabel
  exit: 1
  stderr: [report, tabel, effective-table]
  absent: ["{tmp}/report"]

- name: post_convergence_without_members
  run: sfrc-meanfield {data}/examples/pa6-gf30-meanfield.yaml -o mf.h5 -q && {bin}/sfrc-post mf.h5 -o report --set report=convergence --set x=voxels
  exit: 1
  stderr: [members, sfrc-run]
  absent: ["{tmp}/report"]

- name: post_wrong_kind
  run: sfrc-fibres -o f.h5 -q && {bin}/sfrc-post f.h5 -o report --set report=effective-table
  exit: 1
  stderr: [f.h5, wrong kind, effective]
  absent: ["{tmp}/report"]

- name: post_delamination_wrong_kind
  run: sfrc-meanfield {data}/examples/pa6-gf30-meanfield.yaml -o mf.h5 -q && {bin}/sfrc-post mf.h5 -o report --set report=delamination
  exit: 1
  stderr: [mf.h5, wrong kind, run]
  absent: ["{tmp}/report"]

- name: post_delamination_unknown_correction
  run: sfrc-meanfield {data}/examples/pa6-gf30-meanfield.yaml -o mf.h5 -q && {bin}/sfrc-post mf.h5 -o report --set report=delamination --set correction=williams
  exit: 1
  stderr: [correction, williams, isotropic]
  absent: ["{tmp}/report"]

# The output folder: only a new, an empty or an earlier sfrc-post report folder is replaced.
- name: post_output_is_the_working_folder
  files: {t.yaml: "report: effective-table\n", keep.txt: "data"}
  run: sfrc-meanfield {data}/examples/pa6-gf30-meanfield.yaml -o mf.h5 -q && {bin}/sfrc-post t.yaml mf.h5 -o .
  exit: 1
  stderr: ["-o", working folder, earlier sfrc-post report]
  creates: ["{tmp}/keep.txt", "{tmp}/mf.h5", "{tmp}/t.yaml"]

- name: post_output_is_a_file
  files: {t.yaml: "report: effective-table\n", notes.txt: "my notes"}
  run: sfrc-meanfield {data}/examples/pa6-gf30-meanfield.yaml -o mf.h5 -q && {bin}/sfrc-post t.yaml mf.h5 -o notes.txt
  exit: 1
  stderr: [notes.txt, not a folder]
  creates: ["{tmp}/notes.txt"]

- name: post_output_holds_other_files
  files: {t.yaml: "report: effective-table\n"}
  run: sfrc-meanfield {data}/examples/pa6-gf30-meanfield.yaml -o mf.h5 -q && mkdir mine && echo 1,2 > mine/data.csv && {bin}/sfrc-post t.yaml mf.h5 -o mine
  exit: 1
  stderr: [mine, not an sfrc-post report]
  creates: ["{tmp}/mine/data.csv"]
  absent: ["{tmp}/mine/table.csv"]

- name: post_output_holds_an_input
  files: {t.yaml: "report: effective-table\n"}
  run: sfrc-meanfield {data}/examples/pa6-gf30-meanfield.yaml -o mf.h5 -q && mkdir out && mv mf.h5 out/ && {bin}/sfrc-post t.yaml out/mf.h5 -o out
  exit: 1
  stderr: [out, holds the input]
  creates: ["{tmp}/out/mf.h5"]

- name: post_replaces_its_own_report
  files: {t.yaml: "report: effective-table\n"}
  run: >-
    sfrc-meanfield {data}/examples/pa6-gf30-meanfield.yaml -o mf.h5 -q && {bin}/sfrc-post t.yaml mf.h5 -o report -q &&
    echo stale > report/table.md && {bin}/sfrc-post t.yaml mf.h5 -o report -q && ! grep -q stale report/table.md
  creates: ["{tmp}/report/table.md", "{tmp}/report/.sfrc-post-report"]

- name: post_wrong_kind_names_it_with_its_article
  run: sfrc-fibres -o f.h5 -q && {bin}/sfrc-post f.h5 -o report --set report=effective-table
  exit: 1
  stderr: ["must be an 'effective' file"]
  absent: ["{tmp}/report"]

# report: bending on a linear-static run of the single-fibre half beam (paper sec. 5.1) at 600
# particles, with interface links on the fibre's surface: a two-record run's slope is F / d, the
# peak at the imposed deflection, G_c the smaller of G_Ic and G_IIc, the run predicts its own onset.
- name: post_bending_single_fibre_linear_static
  files:
    single.yaml: "layout: single\nbox_size: [5 mm, 1 mm, 1 mm]\nfibre_diameter: 0.45454545 mm\n"
    lin.yaml: |
      scene: bending
      solver: linear-static
      physics: [beams, interface_links]
      matrix: {E_mu: 10 GPa, r_mu: 0.3, density: 1140 kg/m^3}
      fibre: {E_mu: 250 GPa, r_mu: 0.3, density: 2540 kg/m^3}
      interface_links: {surface: fibres, normal_strength: 10 MPa, shear_strength: 10 MPa, area: beam, stiffness: beam, G_Ic: 8 J/m^2, G_IIc: 5 J/m^2}
      bending: {displacement: 0.01 mm}
      output: {frames: 0}
    r.yaml: "report: bending\nreference: paper-bending\nreference_row: single\ncut: {axis: x, at: 0.5 mm}\n"
  run: >-
    sfrc-fibres single.yaml -o f.h5 -q && {bin}/sfrc-pack -o p.h5 -q --set particles=600 --set compacity=0.55
    --set "box_size=[5 mm, 1 mm, 1 mm]" && {bin}/sfrc-phases p.h5 f.h5 -o m.h5 -q && {bin}/sfrc-dem lin.yaml m.h5 -o run.h5 -q &&
    {bin}/sfrc-post r.yaml run.h5 -o report --json
  json: [runs.run.slope_N_per_m, runs.run.predicted_onset_deflection_m, runs.run.map_links, reference.values.rise_force, files]
  values: {runs.run.peak_deflection_m: [1e-5, 1e-15], runs.run.slope_points: [1, 0], runs.run.G_c_J_per_m2: [5, 0],
           runs.run.final_broken_ratio: [0, 0], runs.run.predicted_onset_from: run, reference.values.rise_force: [10.910, 1e-12]}
  creates: ["{tmp}/report/run-curve.csv", "{tmp}/report/run-map.csv", "{tmp}/report/bending.csv", "{tmp}/report/bending.md"]

# report: bending with an effective input beside the run: the Voigt bound of two isotropic phases
# of one Poisson ratio is isotropic, E = 0.75 * 2 GPa + 0.25 * 10 GPa = 4 GPa, G = E / 2.6; each run
# gets the beam theory of its beam with them, the effective file no row.
- name: post_bending_beside_the_homogenised_moduli
  files:
    mf.yaml: "matrix: {E: 2 GPa, nu: 0.3}\nfibre: {E: 10 GPa, nu: 0.3}\nvolume_fraction: 0.25\nshape_factor: 10\nmodels: [voigt]\n"
    lin.yaml: "scene: bending\nsolver: linear-static\nmaterial: {E_mu: 10 GPa, r_mu: 0.3, density: 1000 kg/m^3}\nbending: {displacement: 0.01 mm}\noutput: {frames: 0}\n"
  run: >-
    sfrc-pack -o p.h5 -q --set particles=400 --set compacity=0.55 --set "box_size=[5 mm, 1 mm, 1 mm]" &&
    {bin}/sfrc-dem lin.yaml p.h5 -o run.h5 -q && {bin}/sfrc-meanfield mf.yaml -o mf.h5 -q &&
    {bin}/sfrc-post run.h5 mf.h5 -o report --set report=bending --json
  json: [runs.run.effective.voigt.slope_timoshenko_N_per_m, runs.run.effective.voigt.slope_timoshenko_error,
         runs.run.effective.voigt.slope_euler_bernoulli_N_per_m, text]
  values: {runs.run.effective.voigt.E_L_Pa: [4e9, 1e-3], runs.run.effective.voigt.G_LZ_Pa: [1538461538.461538, 1e-3],
           effective.voigt.model: voigt, effective.voigt.axis: x}
  absent: ["{tmp}/report/mf-curve.csv"]
  creates: ["{tmp}/report/run-curve.csv", "{tmp}/report/bending.csv", "{tmp}/report/bending.md"]

- name: post_bending_refuses_a_tensile_run
  run: >-
    sfrc-pack -o pack.h5 --set particles=300 --set compacity=0.55 -q && {bin}/sfrc-dem pack.h5 -o run.h5 -q --set scene=tensile
    --set material.E_mu="1 GPa" --set material.r_mu=0.5 && {bin}/sfrc-post run.h5 -o report --set report=bending
  exit: 1
  stderr: [run.h5, "/bending", missing group, bending scene]
  absent: ["{tmp}/report"]

- name: post_bending_refuses_a_cut_plane_outside_the_specimen
  files:
    lin.yaml: "scene: bending\nsolver: linear-static\nmaterial: {E_mu: 10 GPa, r_mu: 0.3, density: 1000 kg/m^3}\nbending: {displacement: 0.01 mm}\noutput: {frames: 0}\n"
  run: >-
    sfrc-pack -o p.h5 -q --set particles=400 --set compacity=0.55 --set "box_size=[5 mm, 1 mm, 1 mm]" &&
    {bin}/sfrc-dem lin.yaml p.h5 -o run.h5 -q && {bin}/sfrc-post run.h5 -o report --set report=bending --set cut.axis=y --set cut.at="2 mm"
  exit: 1
  stderr: [run.h5, cut.at, "0.002 m", the specimen along y]
  absent: ["{tmp}/report"]
