# Cases of tests/tools/test_cli.cpp; see tests/tools/README.md for the keys.
- name: phases_paper_rev
  run: sfrc-fibres -o f.h5 -q && {bin}/sfrc-pack -o p.h5 -q --set particles=3000 --set periodic=true --set "box_size=[270 um, 270 um, 270 um]" && {bin}/sfrc-phases p.h5 f.h5 -o m.h5 --json
  json: [particles, fibres, glass_particles, volume_fraction_particles, number_fraction_particles,
         volume_fraction_fibres, bonds.matrix, bonds.fibre, bonds.interface, seconds_assign]
  # The fibres' Vf; the particles' an unbiased estimate of it (4 standard deviations of 0.0069
  # at 3000 particles, docs/validation.md, Figure 9); boxes equal: no scaling.
  values: {volume_fraction_fibres: [0.157, 1e-9], volume_fraction_particles: [0.157, 0.028], fibre_scale: [1, 0]}
  creates: ["{tmp}/m.h5", "{tmp}/m.xdmf"]

- name: phases_inputs_in_either_order_and_scaled
  run: sfrc-fibres -o f.h5 -q && {bin}/sfrc-pack -o p.h5 -q --set particles=2000 --set compacity=0.55 && {bin}/sfrc-phases f.h5 p.h5 -o m.h5 --set box_mapping=scale --json
  json: [volume_fraction_particles, fibre_scale]
  # The 270 um fibre box scaled onto the 1 mm packing, Vf kept.
  values: {fibre_scale: [3.7037037037, 1e-9], volume_fraction_fibres: [0.157, 1e-9]}
  creates: ["{tmp}/m.h5"]

- name: phases_mismatched_boxes
  run: sfrc-fibres -o f.h5 -q && {bin}/sfrc-pack -o p.h5 -q --set particles=1000 --set periodic=true && {bin}/sfrc-phases p.h5 f.h5 -o m.h5
  exit: 1
  stderr: [f.h5, p.h5, packing box differ, box_mapping]
  absent: ["{tmp}/m.h5", "{tmp}/m.xdmf"]

- name: phases_scaled_boxes_of_another_shape
  run: sfrc-fibres -o f.h5 -q && {bin}/sfrc-pack -o p.h5 -q --set particles=1000 --set compacity=0.5 --set "box_size=[2 mm, 1 mm, 1 mm]" && {bin}/sfrc-phases p.h5 f.h5 -o m.h5 --set box_mapping=scale
  exit: 1
  stderr: [f.h5, same shape]
  absent: ["{tmp}/m.h5"]

- name: phases_wrong_kind
  run: sfrc-meanfield {data}/examples/pa6-gf30-meanfield.yaml -o eff.h5 -q && {bin}/sfrc-fibres -o f.h5 -q && {bin}/sfrc-phases eff.h5 f.h5 -o m.h5
  exit: 1
  stderr: [eff.h5, wrong kind of input file, packing, fibres]
  absent: ["{tmp}/m.h5"]

- name: phases_two_packings
  run: sfrc-pack -o p.h5 -q --set particles=500 --set compacity=0.5 && {bin}/sfrc-phases p.h5 p.h5 -o m.h5
  exit: 1
  stderr: [p.h5, wrong kind of input file]
  absent: ["{tmp}/m.h5"]

- name: phases_one_input
  run: sfrc-phases p.h5 -o m.h5
  exit: 2
  stderr: [PACKING.h5, FIBRES.h5]
  absent: ["{tmp}/m.h5"]

- name: phases_unknown_key
  run: sfrc-fibres -o f.h5 -q && {bin}/sfrc-pack -o p.h5 -q --set particles=500 --set compacity=0.5 && {bin}/sfrc-phases p.h5 f.h5 -o m.h5 --set box_maping=scale
  exit: 1
  stderr: [box_maping, "did you mean 'box_mapping'"]
  absent: ["{tmp}/m.h5"]

- name: phases_single_fibre_interface_area
  # One fibre of radius 0.2 mm through the 1 mm packing box: its surface inside is the mantle,
  # 2 pi r L = 1.2566e-6 m^2; half as long, centred: the mantle and both caps, 2 pi r L + 2 pi r^2.
  run: sfrc-fibres -o f.h5 -q --set layout=single --set "box_size=[1 mm, 1 mm, 1 mm]" --set "fibre_diameter=0.4 mm" && {bin}/sfrc-pack -o p.h5 -q --set particles=1000 --set compacity=0.55 && {bin}/sfrc-phases p.h5 f.h5 -o m.h5 --json
  json: [interface_area, bonds.interface]
  values: {interface_area: [1.2566370614359173e-06, 1e-18]}
  creates: ["{tmp}/m.h5"]

- name: phases_short_single_fibre_interface_area
  run: sfrc-fibres -o f.h5 -q --set layout=single --set "box_size=[1 mm, 1 mm, 1 mm]" --set "fibre_diameter=0.4 mm" --set "fibre_length=0.5 mm" && {bin}/sfrc-pack -o p.h5 -q --set particles=1000 --set compacity=0.55 && {bin}/sfrc-phases p.h5 f.h5 -o m.h5 --json
  json: [interface_area]
  values: {interface_area: [8.79645943005142e-07, 1e-18]}
  creates: ["{tmp}/m.h5"]
