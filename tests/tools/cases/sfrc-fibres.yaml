# Cases of tests/tools/test_cli.cpp; see tests/tools/README.md for the keys.
- name: fibres_paper_rev
  files:
    rev.yaml: |
      fibre_diameter: 10 um
      shape_factor: 18
      volume_fraction: 15.7 %
      scale_ratio: 1.5
      seed: 1
  run: sfrc-fibres rev.yaml -o rev.h5 --json
  json: [fibres, volume_fraction, box_size, placed_by_rsa]
  # Box 1.5 x 18 x 10 um = 270 um; 0.157 x 270^3 / (pi 5^2 180) um^3 = 218.6 fibres: 219, the
  # last one shortened to meet Vf exactly.
  values: {fibres: [219, 0], volume_fraction: [0.157, 1e-12], box_size.0: [270e-6, 1e-15]}
  creates: ["{tmp}/rev.h5", "{tmp}/rev.xdmf"]

- name: fibres_box_smaller_than_fibre
  run: sfrc-fibres -o f.h5 --set scale_ratio=0.8
  exit: 1
  stderr: [scale_ratio, "0.8", own periodic image]
  absent: ["{tmp}/f.h5"]

- name: fibres_unreachable_fraction
  run: sfrc-fibres -o f.h5 --set volume_fraction=0.85 --set relaxation_sweeps=200
  exit: 1
  stderr: [volume_fraction, cannot reach, relaxation reached]
  absent: ["{tmp}/f.h5"]

- name: fibres_negative_diameter
  files: {d.yaml: "fibre_diameter: -10 um\n"}
  run: sfrc-fibres d.yaml -o f.h5
  exit: 1
  stderr: [d.yaml, fibre_diameter, "-10 um", "(0, inf) m"]
  absent: ["{tmp}/f.h5"]

- name: fibres_two_length_definitions
  files: {l.yaml: "shape_factor: 18\nfibre_length: 180 um\n"}
  run: sfrc-fibres l.yaml -o f.h5
  exit: 1
  stderr: [l.yaml, shape_factor, only one]
  absent: ["{tmp}/f.h5"]

- name: fibres_unknown_key
  files: {k.yaml: "scale_ratio: 1.5\nseeed: 3\n"}
  run: sfrc-fibres k.yaml -o f.h5
  exit: 1
  stderr: [k.yaml, seeed, "did you mean 'seed'"]
  absent: ["{tmp}/f.h5"]


- name: fibres_output_is_a_device
  run: sfrc-fibres -o /dev/full
  exit: 1
  stderr: ["-o", /dev/full, not a regular file]

- name: fibres_output_is_an_xdmf
  run: sfrc-fibres -o x.xdmf
  exit: 1
  stderr: ["-o", x.xdmf, companion]
  absent: ["{tmp}/x.xdmf"]

- name: fibres_output_is_a_folder
  run: sfrc-fibres -o .
  exit: 1
  stderr: ["-o", folder]

- name: fibres_too_many_for_the_memory
  # shape_factor 1e6: about 7e11 fibres in the box, refused before anything is allocated.
  run: sfrc-fibres -o f.h5 --set shape_factor=1e6
  exit: 1
  stderr: [shape_factor, fibres, "GB"]
  absent: ["{tmp}/f.h5"]

- name: fibres_diameter_without_volume
  run: sfrc-fibres -o f.h5 --set fibre_diameter=1e-300
  exit: 1
  stderr: [fibre_diameter, no volume]
  absent: ["{tmp}/f.h5"]

- name: fibres_key_given_twice
  files: {f.yaml: "volume_fraction: 0.1\nseed: 3\nvolume_fraction: 0.2\n"}
  run: sfrc-fibres f.yaml -o f.h5
  exit: 1
  stderr: [f.yaml, volume_fraction, given twice]
  absent: ["{tmp}/f.h5"]

- name: fibres_stale_temporary_of_a_dead_process_is_removed
  # A temporary of this output whose process is gone (no process has pid 2147483646: Linux's
  # pid_max is at most 2^22) is removed by the next writer; a live process's (this shell's) is kept.
  run: sfrc-fibres -o f.h5 -q && sh -c 'touch .g.h5.tmp.2147483646 .g.h5.tmp.$$ && {bin}/sfrc-fibres -o g.h5 -q && test ! -e .g.h5.tmp.2147483646 && test -e .g.h5.tmp.$$ && rm .g.h5.tmp.$$'
  creates: ["{tmp}/g.h5"]

- name: fibres_single_fibre_of_the_bending_specimen
  # Paper sec. 5.1: one fibre of D = 5 mm / 11 along x through a 5 x 1 x 1 mm box, not periodic:
  # Vf = pi D^2 / 4 / (1 mm^2) = 0.16227 (the paper quotes 15.7 %).
  files:
    single.yaml: |
      layout: single
      box_size: [5 mm, 1 mm, 1 mm]
      fibre_diameter: 0.45454545454545453 mm
  run: sfrc-fibres single.yaml -o single.h5 --json
  json: [fibres, volume_fraction, box_size]
  values: {fibres: [1, 0], volume_fraction: [0.16227234780939015, 1e-12], box_size.0: [5e-3, 1e-15],
           box_size.1: [1e-3, 1e-15]}
  creates: ["{tmp}/single.h5", "{tmp}/single.xdmf"]

- name: fibres_single_refuses_keys_of_random_sets
  files: {s.yaml: "layout: single\nbox_size: [5 mm, 1 mm, 1 mm]\nseed: 3\n"}
  run: sfrc-fibres s.yaml -o f.h5
  exit: 1
  stderr: [s.yaml, seed, "layout: single", box_size]
  absent: ["{tmp}/f.h5"]

- name: fibres_single_thicker_than_the_box
  run: sfrc-fibres -o f.h5 --set layout=single --set "box_size=[5 mm, 1 mm, 2 mm]" --set "fibre_diameter=1 mm"
  exit: 1
  stderr: [fibre_diameter, 1 mm, cross-section, "(0, 0.001) m"]
  absent: ["{tmp}/f.h5"]

- name: fibres_single_longer_than_the_box
  run: sfrc-fibres -o f.h5 --set layout=single --set "box_size=[5 mm, 1 mm, 1 mm]" --set "fibre_length=6 mm"
  exit: 1
  stderr: [fibre_length, 6 mm, "(0, 0.005] m"]
  absent: ["{tmp}/f.h5"]

- name: fibres_box_size_without_layout_single
  run: sfrc-fibres -o f.h5 --set "box_size=[1 mm, 1 mm, 1 mm]"
  exit: 1
  stderr: [box_size, "layout: single"]
  absent: ["{tmp}/f.h5"]

# Found by tests/fuzz/fuzz_config: a mapping key that is itself a mapping (YAML's `? {...}`)
# ended in yaml-cpp's exception (terminate) when an error looked for a typo among the keys.
- name: fibres_key_that_is_a_mapping
  files: {f.yaml: "seed: 1\n? {a: 1}\n: 2\n"}
  run: sfrc-fibres f.yaml -o f.h5
  exit: 1
  stderr: [f.yaml, "line 2", a mapping key that is not a name]
  absent: ["{tmp}/f.h5"]
