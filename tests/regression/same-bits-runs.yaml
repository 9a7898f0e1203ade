# The runs of the same-bits guard (test_same_bits.cpp): small runs of every tool and solver whose
# outputs must keep their bits through any refactoring. Each run is a command line in one shared
# working folder ({bin}: the tools' folder); `outputs` are the HDF5 files it writes, whose
# datasets and attributes are hashed (same-bits-checksums.yaml). `ignore` lists what legitimately
# changes from run to run: provenance, paths, wall-clock times.
ignore:
  attributes: [created, creator, command_line, seconds, wall_seconds, peak_memory_bytes, source, calibration_source]
  groups: [/provenance]
files:
  tensile-linear.yaml: |
    scene: tensile
    solver: linear-static
    material: {E_mu: 10 GPa, r_mu: 0.5}
    tensile: {axis: x, strain: 1e-4}
  tensile-explicit.yaml: |
    scene: tensile
    solver: explicit
    material: {E_mu: 10 GPa, r_mu: 0.5, density: 1000 kg/m^3}
    loading: {periods: 2}
    output: {frames: 2, series: 20}
  tensile-quasi-static.yaml: |
    scene: tensile
    solver: quasi-static
    material: {E_mu: 10 GPa, r_mu: 0.5}
    quasi_static: {increments: 2}
  dcb.yaml: |
    scene: delamination
    physics: [beams, interface_links]
    material: {E_mu: 50 GPa, r_mu: 0.5, density: 1500 kg/m^3}
    interface_links: {normal_strength: 60 MPa, shear_strength: 60 MPa, G_Ic: 300 J/m^2, G_IIc: 300 J/m^2, precrack: {length: 4 mm}, contact: false}
    delamination: {test: DCB, displacement: 0.3 mm, E: 20 GPa}
    output: {frames: 2, series: 50}
    solver: explicit
    explicit: {Ct: 0.9}
    loading: {periods: 2.5, damping_ratio: 1, profile: linear}
  dcb-quasi-static.yaml: |
    scene: delamination
    physics: [beams, interface_links]
    material: {E_mu: 50 GPa, r_mu: 0.5, density: 1500 kg/m^3}
    interface_links: {normal_strength: 60 MPa, shear_strength: 60 MPa, G_Ic: 300 J/m^2, G_IIc: 300 J/m^2, precrack: {length: 4 mm}, contact: false}
    delamination: {test: DCB, displacement: 0.3 mm, E: 20 GPa}
    output: {frames: 2, series: 50}
    solver: quasi-static
    linear: {solver: direct}
    quasi_static: {control: dissipation, increments: 10, max_iterations: 60}
  els-quasi-static.yaml: |
    scene: delamination
    physics: [beams, interface_links]
    material: {E_mu: 50 GPa, r_mu: 0.5, density: 1500 kg/m^3}
    interface_links: {normal_strength: 60 MPa, shear_strength: 60 MPa, G_Ic: 150 J/m^2, G_IIc: 300 J/m^2, precrack: {length: 12 mm}, contact: true}
    delamination: {test: ELS, displacement: 2 mm, free_length: 21 mm, E: 20 GPa}
    output: {frames: 1, series: 50}
    solver: quasi-static
    linear: {solver: direct}
    quasi_static: {control: dissipation, tolerance: 1e-5, max_iterations: 60}
runs:
  - name: fibres_voxels_fft
    run: >-
      sfrc-fibres -o fibres.h5 -q && {bin}/sfrc-voxelise fibres.h5 -o grid.h5 --set voxels=64 --set composite=true -q &&
      {bin}/sfrc-fft grid.h5 -o fft.h5 --set matrix=pa6 --set fibre=e-glass --set planning=estimate -q
    outputs: [fibres.h5, grid.h5, fft.h5]
  - name: packing_20k_and_phases
    run: >-
      {bin}/sfrc-pack -o pack20k.h5 -q --set particles=20000 --set periodic=true &&
      {bin}/sfrc-phases pack20k.h5 fibres.h5 -o model20k.h5 --set box_mapping=scale -q
    outputs: [pack20k.h5, model20k.h5]
  - name: calibration
    run: >-
      sfrc-pack -o pack300.h5 --set particles=300 --set compacity=0.55 -q &&
      {bin}/sfrc-calibrate pack300.h5 -o calibration.h5 --set r_mu=[0.1,0.3,0.5,0.7] -q
    outputs: [pack300.h5, calibration.h5]
  - name: tensile_each_solver
    run: >-
      sfrc-pack -o pack400.h5 --set particles=400 --set compacity=0.55 -q &&
      {bin}/sfrc-dem tensile-linear.yaml pack400.h5 -o tensile-linear.h5 -q &&
      {bin}/sfrc-dem tensile-explicit.yaml pack400.h5 -o tensile-explicit.h5 -q &&
      {bin}/sfrc-dem tensile-quasi-static.yaml pack400.h5 -o tensile-quasi-static.h5 -q
    outputs: [pack400.h5, tensile-linear.h5, tensile-explicit.h5, tensile-quasi-static.h5]
  - name: dcb_explicit_and_quasi_static
    run: >-
      sfrc-pack -o dcb-pack.h5 -q --set particles=600 --set compacity=0.55 --set seed=5 --set "box_size=[12 mm, 2 mm, 2 mm]" &&
      {bin}/sfrc-dem dcb.yaml dcb-pack.h5 -o dcb.h5 -q &&
      {bin}/sfrc-dem dcb-quasi-static.yaml dcb-pack.h5 -o dcb-quasi-static.h5 -q
    outputs: [dcb-pack.h5, dcb.h5, dcb-quasi-static.h5]
  - name: els_quasi_static
    run: >-
      sfrc-pack -o els-pack.h5 -q --set particles=1000 --set compacity=0.55 --set seed=11 --set "box_size=[23 mm, 2 mm, 2 mm]" &&
      {bin}/sfrc-dem els-quasi-static.yaml els-pack.h5 -o els.h5 -q
    outputs: [els-pack.h5, els.h5]
