# Cases of tests/tools/test_cli.cpp; see tests/tools/README.md for the keys.
- name: voxelise_rev
  run: sfrc-fibres -o rev.h5 -q && {bin}/sfrc-voxelise rev.h5 -o grid.h5 --set voxels=32 --set composite=true --json
  json: [cells, volume_fraction, volume_fraction_composite, volume_fraction_exact, memory_bytes]
  # --set voxels=32 on a cube; the fibres' Vf, held exactly by composite voxels (float storage).
  values: {cells.0: [32, 0], cells.2: [32, 0], volume_fraction_exact: [0.157, 1e-12], volume_fraction_composite: [0.157, 1e-6]}
  creates: ["{tmp}/grid.h5", "{tmp}/grid.xdmf"]

- name: voxelise_wrong_kind
  run: sfrc-meanfield {data}/examples/pa6-gf30-meanfield.yaml -o eff.h5 -q && {bin}/sfrc-voxelise eff.h5 -o grid.h5
  exit: 1
  stderr: [eff.h5, wrong kind, fibres]
  absent: ["{tmp}/grid.h5"]

- name: voxelise_not_hdf5
  files: {junk.h5: "this is not HDF5"}
  run: sfrc-voxelise junk.h5 -o grid.h5
  exit: 1
  stderr: [junk.h5, not an HDF5 file]
  absent: ["{tmp}/grid.h5"]

- name: voxelise_missing_input
  run: sfrc-voxelise -o grid.h5
  exit: 2
  stderr: [FIBRES.h5]
  absent: ["{tmp}/grid.h5"]

- name: voxelise_zero_voxels
  run: sfrc-fibres -o rev.h5 -q && {bin}/sfrc-voxelise rev.h5 -o grid.h5 --set voxels=0
  exit: 1
  stderr: [voxels, "[1, 4096]"]
  absent: ["{tmp}/grid.h5"]

# No output destroys data (the guard of every tool's -o, libs/app).
- name: voxelise_output_is_its_input
  run: >-
    sfrc-fibres -o f.h5 -q && sh -c 'sha256sum f.h5 > before.txt; {bin}/sfrc-voxelise f.h5 -o f.h5; a=$?;
    {bin}/sfrc-voxelise f.h5 -o ./o/../f.h5; b=$?; sha256sum -c before.txt >/dev/null && test $a -eq 1 && test $b -eq 1'
  stderr: ["-o", "./o/../f.h5", "is the input f.h5"]

- name: voxelise_output_is_a_hard_link_of_its_input
  run: sfrc-fibres -o f.h5 -q && ln f.h5 g.h5 && {bin}/sfrc-voxelise f.h5 -o g.h5
  exit: 1
  stderr: ["-o", g.h5, "is the input f.h5"]

- name: voxelise_companion_is_the_inputs_companion
  run: >-
    sfrc-fibres -o ff.h5 -q && sh -c 'sha256sum ff.xdmf > before.txt; {bin}/sfrc-voxelise ff.h5 -o ff.hdf5; a=$?;
    sha256sum -c before.txt >/dev/null && test $a -eq 1'
  stderr: ["-o", ff.hdf5, companion]
  absent: ["{tmp}/ff.hdf5"]

- name: voxelise_input_is_a_folder
  run: sfrc-voxelise {tmp} -o grid.h5
  exit: 1
  stderr: [a folder, not a file]
  absent: ["{tmp}/grid.h5"]

- name: voxelise_empty_output
  run: sfrc-fibres -o f.h5 -q && {bin}/sfrc-voxelise f.h5 -o ''
  exit: 1
  stderr: ["-o", an empty path]

- name: voxelise_nan_radius_names_the_radius
  run: >-
    sfrc-fibres -o f.h5 -q && /usr/bin/python3 -c "import h5py; f = h5py.File('f.h5', 'r+'); f['fibres/radius'][0] = float('nan')" &&
    {bin}/sfrc-voxelise f.h5 -o g.h5
  exit: 1
  stderr: [f.h5, /fibres/radius, row 0, positive and finite]
  absent: ["{tmp}/g.h5"]

# Found by tests/fuzz/fuzz_files: an infinite seed attribute was cast to an integer (undefined
# behaviour); an infinite box edge passed the positivity check.
- name: voxelise_infinite_seed_names_the_seed
  run: >-
    sfrc-fibres -o f.h5 -q && /usr/bin/python3 -c "import h5py; f = h5py.File('f.h5', 'r+'); f.attrs['seed'] = float('inf')" &&
    {bin}/sfrc-voxelise f.h5 -o g.h5
  exit: 1
  stderr: [f.h5, "@seed", "an integer in [0, 9007000000000000]"]
  absent: ["{tmp}/g.h5"]

- name: voxelise_infinite_box_names_the_box
  run: >-
    sfrc-fibres -o f.h5 -q && /usr/bin/python3 -c "import h5py; f = h5py.File('f.h5', 'r+'); f['box/size'][1] = float('inf')" &&
    {bin}/sfrc-voxelise f.h5 -o g.h5
  exit: 1
  stderr: [f.h5, /box/size, inf]
  absent: ["{tmp}/g.h5"]
