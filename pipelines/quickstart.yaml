# Quickstart: PA6/GF30 in about a minute on 2 cores. Random aligned fibres (SF 18, Vf 15.7 %,
# SR 1.5) -> voxels -> FFT (Eyre-Milton, uniaxial stress along the fibres) for 3 seeds and 3
# resolutions; mean-field estimates; a small DEM REV (20,000 particles, beams calibrated over
# (r_mu, b) so that PA6 gets its nu = 0.33 through the volumetric term, a linear-static tensile
# test along the fibres of seed 1); the paper's Table 2 beside ours (DEM, FFT, mean-field in one
# table); E11 and nu12 against voxels. The DEM row is far from converged at this size (about 1
# particle per fibre diameter; docs/validation.md, "The elastic REV").
#   sfrc-run pipelines/quickstart.yaml            (outputs in runs/quickstart/)
#   sfrc-run pipelines/quickstart.yaml --dry-run --set voxels=[128,256]   (plan and cost)
name: quickstart
description: fibres -> voxels -> FFT, mean-field, comparison table and convergence plot
cost: "reduced default: about 1 min on 2 cores (35 jobs, 49 s measured); see --dry-run --set voxels=[128,256] for larger grids"
parameters:
  seed: [1, 2, 3]
  voxels: [32, 64, 96]
  table_voxels: 96       # resolution of the table's FFT row (one of `voxels` shares their runs)
  scale_ratio: 1.5
  composite: true        # exact fibre fraction per voxel, laminate rule
  dem_particles: 20000   # the DEM REV row (the paper: 8 x 10^6)
sweep:
  matrix: [seed, voxels]
steps:
  fibres:
    tool: sfrc-fibres
    with: {fibre_diameter: 10 um, shape_factor: 18, volume_fraction: 0.157, scale_ratio: "${scale_ratio}", seed: "${seed}"}
  grid:
    tool: sfrc-voxelise
    inputs: [fibres]
    with: {voxels: "${voxels}", composite: "${composite}"}
  fft:
    tool: sfrc-fft
    inputs: [grid]
    with: {matrix: pa6, fibre: e-glass, load: uniaxial, axis: x, tolerance: 1e-5}
  grid_table:
    tool: sfrc-voxelise
    inputs: [fibres]
    with: {voxels: "${table_voxels}", composite: "${composite}"}
  fft_table:
    tool: sfrc-fft
    inputs: [grid_table]
    with: {matrix: pa6, fibre: e-glass, load: uniaxial, axis: x, tolerance: 1e-5}
  fibres_dem:
    tool: sfrc-fibres
    with: {fibre_diameter: 10 um, shape_factor: 18, volume_fraction: 0.157, scale_ratio: "${scale_ratio}", seed: 1}
  packing_dem:
    tool: sfrc-pack
    with: {particles: "${dem_particles}", compacity: 0.62, polydispersity: 0.3, coordination: 8.2, seed: 1,
           box_size: [1 mm, 1 mm, 1 mm], periodic: false}
  calibration:
    tool: sfrc-calibrate
    inputs: [packing_dem]
    with: {r_mu: [0.05, 0.3, 0.6], volumetric: [-0.6, -0.3], axes: [x, y, z], degree: {P: 2, S: 2, r: 2, b: 2},
           targets: {matrix: pa6, fibre: e-glass}, check: false}
  phases_dem:
    tool: sfrc-phases
    inputs: [packing_dem, fibres_dem]
    with: {box_mapping: scale}
  dem:
    tool: sfrc-dem
    inputs: [phases_dem, calibration]
    with: {scene: tensile, solver: linear-static, matrix: pa6, fibre: e-glass, tensile: {axis: x, strain: 1e-4},
           output: {kind: effective}}
  meanfield:
    tool: sfrc-meanfield
    with: {matrix: pa6, fibre: e-glass, volume_fraction: 0.157, shape_factor: 18,
           models: [mori-tanaka, tandon-weng, halpin-tsai, hashin-shtrikman-lower, hashin-shtrikman-upper]}
  table:
    tool: sfrc-post
    gather: true
    inputs: [dem, fft_table, meanfield]
    with: {report: effective-table, reference: paper-table2}
  convergence:
    tool: sfrc-post
    gather: true
    inputs: [fft, meanfield]
    with: {report: convergence, x: voxels, model: fft, quantities: [E11, nu12], reference_steps: [meanfield],
           reference_models: [mori-tanaka],
           reference: paper-table2, reference_rows: [fft], title: "PA6/GF30 REV, SR 1.5: FFT against voxels per edge"}
