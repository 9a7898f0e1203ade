# Cases of tests/tools/test_cli.cpp for sfrc-dem; see tests/tools/README.md for the keys.
- name: dem_tensile_linear_static
  files:
    tensile.yaml: |
      scene: tensile
      solver: linear-static
      material: {E_mu: 10 GPa, r_mu: 0.5}
      tensile: {axis: x, strain: 1e-4}
  run: sfrc-pack -o pack.h5 --set particles=400 --set compacity=0.55 -q && {bin}/sfrc-dem tensile.yaml pack.h5 -o run.h5 --json
  json: [tensile.E, tensile.nu, tensile.nu_lateral, solver_report.method, solver_report.residual, solver_report.reaction_balance]
  # The file's strain; a direct solve in equilibrium to rounding; E near the calibration table's
  # E_M / E_mu = 0.2057 at r_mu 0.5 (docs/validation.md; 12 % for a 400-particle packing at 0.55).
  values: {tensile.strain: [1e-4, 1e-12], solver_report.residual: [0, 1e-9], solver_report.reaction_balance: [0, 1e-9],
           tensile.E: [2.057e9, 0.25e9]}
  creates: ["{tmp}/run.h5", "{tmp}/run.xdmf"]

- name: dem_tensile_explicit_effective
  files:
    tensile.yaml: |
      scene: tensile
      solver: explicit
      material: {E_mu: 10 GPa, r_mu: 0.5, density: 1000 kg/m^3}
      loading: {periods: 2}
      output: {kind: effective}
  run: >-
    sfrc-pack -o pack.h5 --set particles=400 --set compacity=0.55 -q && {bin}/sfrc-dem tensile.yaml pack.h5 -o eff.h5 -q &&
    {bin}/sfrc-post eff.h5 -o table --set report=effective-table --set reference=paper-table2 -q &&
    grep -q "| dem | " table/table.md && {bin}/sfrc-dem tensile.yaml pack.h5 -o eff2.h5 --json
  json: [tensile.E, solver_report.time_step, solver_report.dt_limit, solver_report.fundamental_period, solver_report.energy_balance_error]
  # The file's loading periods, energy conserved, E as dem_tensile_linear_static.
  values: {solver_report.loading_periods: [2, 1e-12], solver_report.energy_balance_error: [0, 1e-3], tensile.E: [2.057e9, 0.25e9]}
  creates: ["{tmp}/eff.h5", "{tmp}/table/table.md", "{tmp}/eff2.h5"]

- name: dem_resume_after_interrupt
  files:
    tensile.yaml: |
      scene: tensile
      solver: explicit
      material: {E_mu: 10 GPa, r_mu: 0.5, density: 1000 kg/m^3}
      loading: {periods: 2}
  run: >-
    sfrc-pack -o pack.h5 --set particles=400 --set compacity=0.55 -q &&
    (SFRC_DEM_INTERRUPT_AFTER_STEPS=100 {bin}/sfrc-dem tensile.yaml pack.h5 -o run.h5 -q; test $? -eq 1) &&
    test -f .run.h5.work/checkpoint.h5 && test ! -f run.h5 &&
    {bin}/sfrc-dem tensile.yaml pack.h5 -o run.h5 --resume
  stderr: [resumed from, step 100]
  creates: ["{tmp}/run.h5"]
  absent: ["{tmp}/.run.h5.work"]

- name: dem_unknown_key
  run: sfrc-pack -o pack.h5 --set particles=300 --set compacity=0.55 -q && {bin}/sfrc-dem pack.h5 -o run.h5 --set scene=tensile --set material.E_mu="1 GPa" --set material.r_mu=0.5 --set tensile.strian=1e-4
  exit: 1
  stderr: [strian, "did you mean 'strain'"]
  absent: ["{tmp}/run.h5"]

- name: dem_negative_modulus
  run: sfrc-pack -o pack.h5 --set particles=300 --set compacity=0.55 -q && {bin}/sfrc-dem pack.h5 -o run.h5 --set scene=tensile --set material.E_mu="-1 GPa" --set material.r_mu=0.5
  exit: 1
  stderr: [material.E_mu, "-1 GPa", "(0, inf) Pa"]
  absent: ["{tmp}/run.h5"]

- name: dem_nan_radius_ratio
  run: sfrc-pack -o pack.h5 --set particles=300 --set compacity=0.55 -q && {bin}/sfrc-dem pack.h5 -o run.h5 --set scene=tensile --set material.E_mu="1 GPa" --set material.r_mu=nan
  exit: 1
  stderr: [material.r_mu, not finite]
  absent: ["{tmp}/run.h5"]

- name: dem_time_step_above_limit
  files:
    tensile.yaml: |
      scene: tensile
      solver: explicit
      material: {E_mu: 10 GPa, r_mu: 0.5, density: 1000 kg/m^3}
      explicit: {time_step: 1 ms}
  run: sfrc-pack -o pack.h5 --set particles=300 --set compacity=0.55 -q && {bin}/sfrc-dem tensile.yaml pack.h5 -o run.h5
  exit: 1
  stderr: [explicit.time_step, stability limit, "allowed: (0, "]
  absent: ["{tmp}/run.h5", "{tmp}/.run.h5.work"]

- name: dem_explicit_needs_density
  run: sfrc-pack -o pack.h5 --set particles=300 --set compacity=0.55 -q && {bin}/sfrc-dem pack.h5 -o run.h5 --set scene=tensile --set solver=explicit --set material.E_mu="1 GPa" --set material.r_mu=0.5
  exit: 1
  stderr: [material.density, explicit solver needs the density]
  absent: ["{tmp}/run.h5"]

- name: dem_wrong_kind_of_input
  run: sfrc-fibres -o fibres.h5 -q && {bin}/sfrc-dem fibres.h5 -o run.h5 --set scene=tensile --set material.E_mu="1 GPa" --set material.r_mu=0.5
  exit: 1
  stderr: [fibres.h5, wrong kind, "'packing' or 'model'"]
  absent: ["{tmp}/run.h5"]

- name: dem_macroscopic_material_needs_calibration
  run: sfrc-pack -o pack.h5 --set particles=300 --set compacity=0.55 -q && {bin}/sfrc-dem pack.h5 -o run.h5 --set scene=tensile --set material=pa6
  exit: 1
  stderr: [material, calibration]
  absent: ["{tmp}/run.h5"]

- name: dem_unknown_group
  files:
    scene.yaml: |
      material: {E_mu: 10 GPa, r_mu: 0.5}
      groups:
        base: {plane: {axis: z, at: min}}
      boundary:
        - {group: bse, fix: all}
  run: sfrc-pack -o pack.h5 --set particles=300 --set compacity=0.55 -q && {bin}/sfrc-dem scene.yaml pack.h5 -o run.h5
  exit: 1
  stderr: [scene.yaml, "boundary.0.group", unknown group, bse]
  absent: ["{tmp}/run.h5"]

- name: dem_check_only
  files:
    tensile.yaml: |
      scene: tensile
      material: {E_mu: 10 GPa, r_mu: 0.5}
  run: sfrc-dem tensile.yaml --check
  stderr: [configuration ok]

- name: dem_estimate_of_an_explicit_run
  # The cost model beside the solver (dem::run_cost): 8e4 steps per period at 6.4e6
  # particle-steps/s (one thread), 1,282 B per particle: 1,000 particles over 5 periods, 62.5 s
  # and 1.282 MB.
  run: sfrc-dem --check --estimate --input-particles 1000 --set scene=tensile --set solver=explicit --set material.E_mu="1 GPa" --set material.r_mu=0.5 --set material.density="1000 kg/m^3" --set loading.periods=5
  values: {seconds: [62.5, 1e-9], bytes: [1282000, 1e-6]}

- name: dem_two_runs_on_one_output
  # The first run holds the output's lock; the second, started while it runs, refuses at once
  # (before, both shared one work folder and the file kept 1 of 4 snapshots); the first ends well.
  files:
    slow.yaml: |
      scene: tensile
      solver: explicit
      material: {E_mu: 10 GPa, r_mu: 0.5, density: 1000 kg/m^3}
      loading: {periods: 100}
      output: {frames: 4}
  run: >-
    sfrc-pack -o pack.h5 --set particles=400 --set compacity=0.55 -q && sh -c '{bin}/sfrc-dem slow.yaml pack.h5 -o run.h5 -q & first=$!;
    sleep 0.5; {bin}/sfrc-dem slow.yaml pack.h5 -o run.h5 -q; second=$?; wait $first; test $? -eq 0 && test $second -eq 1'
  stderr: ["-o", run.h5, another process is writing this output]
  creates: ["{tmp}/run.h5"]
  absent: ["{tmp}/.run.h5.lock", "{tmp}/.run.h5.work"]

- name: dem_failed_linear_static_run_leaves_no_work_folder
  # A linear-static run that fails after its first snapshot (a model with no boundary cannot be
  # solved) leaves neither output nor work folder (it has nothing to resume).
  run: sfrc-pack -o pack.h5 --set particles=300 --set compacity=0.55 -q && {bin}/sfrc-dem pack.h5 -o run.h5 --set material.E_mu="1 GPa" --set material.r_mu=0.5 --set linear.solver=direct
  exit: 1
  absent: ["{tmp}/run.h5", "{tmp}/.run.h5.work"]

- name: dem_precrack_longer_than_the_specimen
  # Names the pre-crack (before, the error blamed the boundary).
  files:
    dcb.yaml: |
      scene: delamination
      physics: [beams, interface_links]
      material: {E_mu: 50 GPa, r_mu: 0.5, density: 1500 kg/m^3}
      interface_links: {normal_strength: 60 MPa, shear_strength: 60 MPa, G_Ic: 300 J/m^2, G_IIc: 300 J/m^2, precrack: {length: 20 mm}}
      delamination: {test: DCB, displacement: 0.3 mm, E: 20 GPa}
  run: sfrc-pack -o p.h5 -q --set particles=600 --set compacity=0.55 --set "box_size=[12 mm, 2 mm, 2 mm]" && {bin}/sfrc-dem dcb.yaml p.h5 -o run.h5
  exit: 1
  stderr: [interface_links.precrack.length, shorter than the specimen]
  absent: ["{tmp}/run.h5"]

- name: dem_bending_brittle_links_name_the_bond_length_that_would_not_be
  # The paper's strengths on the beam section (area: beam, stiffness: beam) make every link
  # brittle; the warning gives the bond length below which mode I would not be: 2 G_Ic E_mu /
  # sigma_max^2 = 2 x 500 x 130 GPa / (6.24e3 MPa)^2 = 3.34 um (E_mu of the interface beams: the
  # mean of 10 and 250 GPa).
  files:
    single.yaml: "layout: single\nbox_size: [5 mm, 1 mm, 1 mm]\nfibre_diameter: 0.45454545 mm\n"
    lin.yaml: |
      scene: bending
      solver: linear-static
      physics: [beams, interface_links]
      matrix: {E_mu: 10 GPa, r_mu: 0.3, density: 1140 kg/m^3}
      fibre: {E_mu: 250 GPa, r_mu: 0.3, density: 2540 kg/m^3}
      interface_links: {surface: fibres, normal_strength: 6.24e3 MPa, shear_strength: 2.496e4 MPa, area: beam, stiffness: beam, G_Ic: 0.5 N/mm, G_IIc: 0.5 N/mm}
      bending: {displacement: 0.01 mm}
      output: {frames: 0}
  run: >-
    sfrc-fibres single.yaml -o f.h5 -q && {bin}/sfrc-pack -o p.h5 -q --set particles=600 --set compacity=0.55
    --set "box_size=[5 mm, 1 mm, 1 mm]" && {bin}/sfrc-phases p.h5 f.h5 -o m.h5 -q && {bin}/sfrc-dem lin.yaml m.h5 -o run.h5
  stderr: [links brittle in mode I, "bonds shorter than 3.34 um"]
  creates: ["{tmp}/run.h5"]

# The memory guard of every tool (libs/app): the cost model with the input's own size, against
# the budget SFRC_MEMORY_BYTES sets (a batch job's limit). 14.5 kB per particle for a
# linear-static run (docs/benchmarks.md): 300 particles need ~4.4 MB and run under a 10 MB
# budget, 2,000 need ~29 MB and are refused before anything is written; with the cost model's
# default size (10,000) the first would be refused too.
- name: dem_memory_budget_from_the_input_size
  run: >-
    sfrc-pack -o small.h5 --set particles=300 --set compacity=0.55 -q &&
    {bin}/sfrc-pack -o large.h5 --set particles=2000 --set compacity=0.55 -q &&
    SFRC_MEMORY_BYTES=1e7 {bin}/sfrc-dem small.h5 -o small-run.h5 --set scene=tensile --set material.E_mu="10 GPa" --set material.r_mu=0.5 -q &&
    SFRC_MEMORY_BYTES=1e7 {bin}/sfrc-dem large.h5 -o large-run.h5 --set scene=tensile --set material.E_mu="10 GPa" --set material.r_mu=0.5
  exit: 1
  stderr: ["the specimen input's particles", "about 0.029 GB", "at most 0.01 GB", "nothing was written"]
  creates: ["{tmp}/small-run.h5"]
  absent: ["{tmp}/large-run.h5", "{tmp}/large-run.xdmf", "{tmp}/.large-run.h5.work"]

- name: dem_memory_budget_not_a_number
  run: sfrc-pack --version > /dev/null && SFRC_MEMORY_BYTES=lots {bin}/sfrc-pack -o p.h5
  exit: 1
  stderr: [SFRC_MEMORY_BYTES, lots, "(0, inf) bytes"]
  absent: ["{tmp}/p.h5"]

# The volumetric beam term's b outside the range where bonded packings stay positive definite.
- name: dem_volumetric_out_of_range
  files:
    tensile.yaml: |
      scene: tensile
      solver: linear-static
      material: {E_mu: 10 GPa, r_mu: 0.5, volumetric: -2}
  run: sfrc-pack -o pack.h5 --set particles=300 --set compacity=0.55 -q && {bin}/sfrc-dem tensile.yaml pack.h5 -o run.h5
  exit: 1
  stderr: [material.volumetric, "-2", "[-0.9, 4]"]
  absent: ["{tmp}/run.h5"]

# With E and nu the calibration chooses b: a b beside them is refused.
- name: dem_volumetric_with_macroscopic_moduli
  files:
    tensile.yaml: |
      scene: tensile
      solver: linear-static
      material: {E: 3 GPa, nu: 0.33, volumetric: -0.4}
  run: sfrc-pack -o pack.h5 --set particles=300 --set compacity=0.55 -q && {bin}/sfrc-dem tensile.yaml pack.h5 -o run.h5
  exit: 1
  stderr: [material.volumetric, "the calibration chooses it"]
  absent: ["{tmp}/run.h5"]

- name: dem_estimate_of_a_distributed_petsc_solve
  # dem::run_cost for linear.solver: petsc on 2 processes: 2.1e-4 s per particle over 2 x 0.83,
  # 16.4 kB per particle on each process (the model is on every one): 10,000 particles, 1.265 s
  # and 164 MB.
  run: sfrc-dem --check --estimate --input-particles 10000 --processes 2 --set scene=tensile --set solver=linear-static --set material.E_mu="1 GPa" --set material.r_mu=0.5 --set linear.solver=petsc
  values: {seconds: [1.26506, 1e-4], bytes: [164000000, 1e-3]}
