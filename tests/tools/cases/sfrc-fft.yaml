# Cases of tests/tools/test_cli.cpp; see tests/tools/README.md for the keys.
- name: fft_rev_small
  files:
    fft.yaml: |
      matrix: pa6
      fibre: e-glass
      tolerance: 1e-4
      load: normal
  run: sfrc-fibres -o rev.h5 -q && {bin}/sfrc-voxelise rev.h5 -o grid.h5 --set voxels=16 -q && {bin}/sfrc-fft fft.yaml grid.h5 -o eff.h5 --json
  json: [models.fft.E11, models.fft.nu12, models.fft.iterations, models.fft.residual, models.fft.C, models.fft.cases]
  # The file's load (three normal strains) and tolerance (residual within 1e-4).
  values: {models.fft.cases.0.name: xx, models.fft.cases.2.name: zz, models.fft.residual: [5e-5, 5e-5]}
  creates: ["{tmp}/eff.h5"]

- name: fft_uniaxial_composite_fields
  run: >-
    sfrc-fibres -o rev.h5 -q && {bin}/sfrc-voxelise rev.h5 -o grid.h5 --set voxels=12 --set composite=true -q &&
    {bin}/sfrc-fft grid.h5 -o eff.h5 --set matrix=pa6 --set fibre=e-glass --set load=uniaxial --set fields=true --json
  json: [models.fft.E11, models.fft.nu12, models.fft.nu13]
  # --set load=uniaxial; E11 within Reuss and Voigt of PA6/GF30 at Vf 0.157 (2.396-13.168 GPa).
  values: {models.fft.cases.0.name: uniaxial x, models.fft.E11: [7.782e9, 5.386e9]}
  creates: ["{tmp}/eff.h5", "{tmp}/eff.xdmf"]

- name: fft_wrong_kind
  run: sfrc-fibres -o rev.h5 -q && {bin}/sfrc-fft rev.h5 -o eff.h5 --set matrix=pa6 --set fibre=e-glass
  exit: 1
  stderr: [rev.h5, wrong kind, grid]
  absent: ["{tmp}/eff.h5"]

- name: fft_missing_material
  run: sfrc-fibres -o rev.h5 -q && {bin}/sfrc-voxelise rev.h5 -o grid.h5 --set voxels=8 -q && {bin}/sfrc-fft grid.h5 -o eff.h5 --set matrix=pa6
  exit: 1
  stderr: [fibre, missing material]
  absent: ["{tmp}/eff.h5"]

- name: fft_unknown_scheme
  run: sfrc-fibres -o rev.h5 -q && {bin}/sfrc-voxelise rev.h5 -o grid.h5 --set voxels=8 -q && {bin}/sfrc-fft grid.h5 -o eff.h5 --set matrix=pa6 --set fibre=e-glass --set scheme=eyre-miltn
  exit: 1
  stderr: [scheme, eyre-miltn, "did you mean 'eyre-milton'"]
  absent: ["{tmp}/eff.h5"]

- name: fft_composite_without_fractions
  run: sfrc-fibres -o rev.h5 -q && {bin}/sfrc-voxelise rev.h5 -o grid.h5 --set voxels=8 -q && {bin}/sfrc-fft grid.h5 -o eff.h5 --set matrix=pa6 --set fibre=e-glass --set composite=laminate
  exit: 1
  stderr: [composite, fibre_fraction]
  absent: ["{tmp}/eff.h5"]

- name: fft_not_converged_writes_nothing
  run: sfrc-fibres -o rev.h5 -q && {bin}/sfrc-voxelise rev.h5 -o grid.h5 --set voxels=12 -q && {bin}/sfrc-fft grid.h5 -o eff.h5 --set matrix=pa6 --set fibre=e-glass --set max_iterations=3
  exit: 1
  stderr: [max_iterations, did not reach the tolerance]
  absent: ["{tmp}/eff.h5"]

- name: fft_cg_one_field_refused
  run: sfrc-fibres -o rev.h5 -q && {bin}/sfrc-voxelise rev.h5 -o grid.h5 --set voxels=8 -q && {bin}/sfrc-fft grid.h5 -o eff.h5 --set matrix=pa6 --set fibre=e-glass --set scheme=cg --set memory=one-field
  exit: 1
  stderr: [memory, four fields]
  absent: ["{tmp}/eff.h5"]

- name: fft_estimate_per_process
  # A distributed run's memory per process (fft::homogenisation_cost): 100 bytes per voxel of
  # fields and phases over the 4 processes (each holds its slab); 100^3 voxels:
  # 1e6 x 100 / 4 = 25 MB. Its time: one process's (3 cases x 65 iterations x 2.2e-9 s x
  # V log2 V = 8.551 s) over 4 x 0.75 = 2.850 s.
  run: >-
    sfrc-fft --check --estimate --input-voxels 100 --set matrix=pa6 --set fibre=e-glass --set load=normal --processes 4
  values: {bytes: [25000000, 1e-3], seconds: [2.85023, 1e-3]}
