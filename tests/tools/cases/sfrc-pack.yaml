# Cases of tests/tools/test_cli.cpp; see tests/tools/README.md for the keys.
- name: pack_periodic_cube
  run: sfrc-pack -o p.h5 --set particles=2000 --set periodic=true --json
  json: [particles, bonds, compacity, coordination, epsilon, max_overlap, fabric_eigenvalues,
         coordination_histogram, without_bonds, rattlers_moved, bytes_per_particle]
  # Defaults compacity 0.64 and z 8.2, met exactly (z = 2 m / n with m = round(z n / 2)).
  values: {particles: [2000, 0], compacity: [0.64, 1e-9], coordination: [8.2, 1e-12]}
  creates: ["{tmp}/p.h5", "{tmp}/p.xdmf"]

- name: pack_beam_with_units
  files:
    beam.yaml: |
      particles: 3000
      box_size: [4.5 mm, 0.6 mm, 0.3 mm]
      periodic: [true, false, false]
      compacity: 0.55
      polydispersity: 0.3
      epsilon: 0.08
      seed: 3
  run: sfrc-pack beam.yaml -o beam.h5 --json
  json: [particles, epsilon, coordination]
  # The given epsilon; the mean radius from the box in mm: 0.55 x 0.81 mm^3 = 3000 (4/3) pi
  # <r^3>, <r^3> = r^3 (1 + 3 (0.3 x 0.98658)^2) for the truncated Gaussian: r = 30.39 um
  # (1.5 %; a 1 mm cube would give 7 % more).
  values: {epsilon: [0.08, 1e-15], mean_radius: [30.39e-6, 0.45e-6]}
  creates: ["{tmp}/beam.h5", "{tmp}/beam.xdmf"]

- name: pack_unknown_key
  files: {k.yaml: "particles: 100\ncompacty: 0.6\n"}
  run: sfrc-pack k.yaml -o p.h5
  exit: 1
  stderr: [k.yaml, compacty, "did you mean 'compacity'"]
  absent: ["{tmp}/p.h5"]

- name: pack_negative_count
  run: sfrc-pack -o p.h5 --set particles=-5
  exit: 1
  stderr: [particles, "-5", "[1, "]
  absent: ["{tmp}/p.h5"]

- name: pack_compacity_above_the_densest_packing
  run: sfrc-pack -o p.h5 --set compacity=0.75
  exit: 1
  stderr: [compacity, "0.75", "0.7404"]
  absent: ["{tmp}/p.h5"]

- name: pack_compacity_out_of_reach
  run: sfrc-pack -o p.h5 --set particles=400 --set periodic=true --set polydispersity=0 --set compacity=0.7 --set max_iterations=4000
  exit: 1
  stderr: [compacity, "0.7", cannot reach the compacity, highest compacity reached]
  absent: ["{tmp}/p.h5", "{tmp}/p.xdmf"]

- name: pack_count_and_radius
  files: {c.yaml: "particles: 100\nmean_radius: 10 um\n"}
  run: sfrc-pack c.yaml -o p.h5
  exit: 1
  stderr: [c.yaml, particles, only one]
  absent: ["{tmp}/p.h5"]

- name: pack_periodic_needs_three_flags
  run: sfrc-pack -o p.h5 --set "periodic=[true, false]"
  exit: 1
  stderr: [periodic, "[bx, by, bz]"]
  absent: ["{tmp}/p.h5"]

- name: pack_box_in_seconds
  run: sfrc-pack -o p.h5 --set "box_size=[1 mm, 1 s, 1 mm]"
  exit: 1
  stderr: [box_size, wrong unit]
  absent: ["{tmp}/p.h5"]

# The memory guard before anything is allocated: the particles named, nothing written.
- name: pack_refused_above_the_memory_budget
  run: sfrc-pack --version > /dev/null && SFRC_MEMORY_BYTES=1e6 {bin}/sfrc-pack -o p.h5 --set particles=20000
  exit: 1
  stderr: ["field 'particles'", "more memory than the 0.001 GB", "nothing was written"]
  absent: ["{tmp}/p.h5", "{tmp}/p.xdmf"]

# Every default together packs: 10,000 particles in a 1 mm cube with walls at the walls' default
# compacity 0.62 (0.64, the periodic default, jams there at 0.629), met exactly, and removing a
# key with `~` falls back to its default.
- name: pack_defaults_pack
  run: sfrc-pack -o p.h5 --set 'particles=~' --json
  json: [particles, compacity, coordination]
  values: {particles: [10000, 0], compacity: [0.62, 1e-9], coordination: [8.2, 1e-12]}
  creates: ["{tmp}/p.h5"]
