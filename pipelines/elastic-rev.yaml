# The elastic REV of PA6/GF30 (paper sec. 3.4, Table 2): aligned fibres (SF 18, Vf 15.7 %, SR 1.5),
# a random close packing (compacity 0.62 with walls, CV 0.3, z 8.2) whose particles take the phase
# of the fibre they lie in (sfrc-phases), beams calibrated on a homogeneous packing of the same
# kind over (r_mu, b) (sfrc-calibrate; PA6's nu = 0.33, past the beams' limit of ~0.29, is
# reached with the volumetric term, b = -0.27; `--set 'volumetric=[0]'` gives the paper's beams,
# which use the nearest reachable 0.292; interface beams: the means of eqs. 7-8), and a
# linear-static tensile test along the fibres:
# E11 and nu12 against the number of particles, and in the Table 2 layout beside FFT on the same
# fibres, Mori-Tanaka, Tandon-Weng and the paper.
#   sfrc-run pipelines/elastic-rev.yaml                        (reduced: up to 180,000 particles, 96^3 voxels)
#   sfrc-run pipelines/elastic-rev.yaml --set particles=[8000000] --set table_particles=8000000 --set voxels=500 \
#     --set steps.dem.with.linear.amg.prolongator=implicit --set steps.dem_table.with.linear.amg.prolongator=implicit
#                                                              (the paper's size: about 50 min here, 20.6 GB peak)
# Measured (docs/validation.md): the reduced default takes about 3 min on 2 cores (the
# calibration over b 111 s). The linear-static solve is matrix-free (the bonds' own product, a
# single-precision multigrid hierarchy): 3.1 kB per particle, 2.7 kB with the implicit
# prolongator. The paper's 8 million particles ran here in 27 min of sfrc-dem (121 iterations)
# at 20.6 GB peak; packing 6 min, FFT 500^3 11 min.
name: elastic-rev
description: E11 and nu12 of the PA6/GF30 REV by DEM (calibrated beams) against N, FFT and mean-field, with Table 2
cost: "reduced default: about 3 min on 2 cores; paper size (8e6 particles, implicit prolongator): sfrc-dem 27 min and 20.6 GB peak, the whole pipeline about 50 min"
parameters:
  seed: 1
  particles: [20000, 60000, 180000]
  table_particles: 180000   # the table's DEM row (one of `particles` shares its runs)
  calibration_particles: 20000
  # b of the volumetric beam term over which the beams are calibrated (beam.hpp): PA6's nu = 0.33
  # is reached with it; [0] is the paper's calibration (nu 0.33 out of reach).
  volumetric: [-0.6, -0.3]
  voxels: 96
sweep:
  matrix: [particles]
steps:
  fibres:
    tool: sfrc-fibres
    with: {fibre_diameter: 10 um, shape_factor: 18, volume_fraction: 0.157, scale_ratio: 1.5, axis: x, seed: "${seed}"}
  calibration_packing:
    tool: sfrc-pack
    with: {particles: "${calibration_particles}", compacity: 0.62, polydispersity: 0.3, coordination: 8.2, seed: "${seed}",
           box_size: [1 mm, 1 mm, 1 mm], periodic: false}
  calibration:
    tool: sfrc-calibrate
    inputs: [calibration_packing]
    with: {r_mu: [0.05, 0.075, 0.1, 0.15, 0.2, 0.3, 0.4, 0.5, 0.6], volumetric: "${volumetric}", nu_mu: 0.3, axes: [x, y, z],
           degree: {P: 3, S: 3, r: 3, b: 2}, targets: {matrix: pa6, fibre: e-glass}, check: false}
  packing:
    tool: sfrc-pack
    with: {particles: "${particles}", compacity: 0.62, polydispersity: 0.3, coordination: 8.2, seed: "${seed}",
           box_size: [1 mm, 1 mm, 1 mm], periodic: false}
  phases:
    tool: sfrc-phases
    inputs: [packing, fibres]
    with: {box_mapping: scale}
  dem:
    tool: sfrc-dem
    inputs: [phases, calibration]
    with: {scene: tensile, solver: linear-static, matrix: pa6, fibre: e-glass, tensile: {axis: x, strain: 1e-4},
           output: {kind: effective}}
  packing_table:
    tool: sfrc-pack
    with: {particles: "${table_particles}", compacity: 0.62, polydispersity: 0.3, coordination: 8.2, seed: "${seed}",
           box_size: [1 mm, 1 mm, 1 mm], periodic: false}
  phases_table:
    tool: sfrc-phases
    inputs: [packing_table, fibres]
    with: {box_mapping: scale}
  dem_table:
    tool: sfrc-dem
    inputs: [phases_table, calibration]
    with: {scene: tensile, solver: linear-static, matrix: pa6, fibre: e-glass, tensile: {axis: x, strain: 1e-4},
           output: {kind: effective}}
  grid:
    tool: sfrc-voxelise
    inputs: [fibres]
    with: {voxels: "${voxels}", composite: true}
  fft:
    tool: sfrc-fft
    inputs: [grid]
    with: {matrix: pa6, fibre: e-glass, load: uniaxial, axis: x, tolerance: 1e-5}
  meanfield:
    tool: sfrc-meanfield
    with: {matrix: pa6, fibre: e-glass, volume_fraction: 0.157, shape_factor: 18, models: [mori-tanaka, tandon-weng]}
  table:
    tool: sfrc-post
    gather: true
    inputs: [dem_table, fft, meanfield]
    with: {report: effective-table, reference: paper-table2}
  convergence:
    tool: sfrc-post
    gather: true
    inputs: [dem, fft, meanfield]
    with: {report: convergence, x: particles, model: dem, quantities: [E11, nu12], reference_steps: [fft, meanfield],
           reference_models: [fft, mori-tanaka], reference: paper-table2, reference_rows: [dem, fft],
           title: "PA6/GF30 REV (SR 1.5): DEM E11 and nu12 against the number of particles"}
