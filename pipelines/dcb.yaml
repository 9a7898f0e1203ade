# DCB (mode I, paper sec. 4.1, Figs. 11-13): a 45 x 6 x 3 mm beam (l = specimen length from the
# load line at x = 0 to the far end, w = 6 mm, 2e = 3 mm), beams calibrated to E = 135 GPa,
# nu = 0.24, interface links on the mid-plane z = 1.5 mm with a pre-crack a0 = 13.5 mm from the
# loaded end (links deleted there), the opening imposed on both arms' load lines (Delta per arm,
# the paper's displacement), solved quasi-statically; force and crack length against Delta beside
# simple beam theory (libs/post, docs/validation.md "Delamination").
#
# Interface strength: sigma_max sets the cohesive zone, which must span a few particles for the
# energy criterion (G_Ic) to govern the onset. Between slender arms its length is about
# (E h^3 G_Ic / sigma^2)^(1/4) (h = 1.5 mm): 3 mean diameters at the paper's 22 particles across
# the thickness (d = 0.14 mm) for the paper's 3e3 MPa, but less than one at the reduced size here,
# where a strength scaled by (d_paper / d)^2 keeps the same number of diameters.
#   sfrc-run pipelines/dcb.yaml                                        (reduced: 5,000 particles, about 2.2 min)
#   sfrc-run pipelines/dcb.yaml --set particles=400000 --set strength="3e3 MPa" --dry-run   (paper)
name: dcb
description: DCB mode I delamination by DEM (interface links) against beam theory
cost: "reduced default (5,000 particles, explicit over 2 periods, 189,000 steps): 2 min 12 s on 2 cores (108 s the DEM run, measured); paper size (400,000 particles, 22 across the thickness): about 80x the particle-steps: about 2.4 h here"
parameters:
  particles: 5000
  seed: 1
  strength: 170 MPa
  periods: [2]        # loading time over the fundamental period: 1.5-6 give the same curve (docs/validation.md, dcb-trade.yaml)
  opening: 2 mm
sweep:
  matrix: [periods]
steps:
  calibration_packing:
    tool: sfrc-pack
    with: {particles: 20000, compacity: 0.59, polydispersity: 0.3, coordination: 8.2, seed: "${seed}",
           box_size: [1 mm, 1 mm, 1 mm], periodic: false}
  calibration:
    tool: sfrc-calibrate
    inputs: [calibration_packing]
    with: {r_mu: [0.2, 0.3, 0.4, 0.5, 0.6, 0.8], nu_mu: 0.3, axes: [x, y, z], degree: {P: 3, S: 3}, check: false}
  specimen:
    tool: sfrc-pack
    with: {particles: "${particles}", compacity: 0.59, polydispersity: 0.3, coordination: 8.2, seed: "${seed}",
           box_size: [45 mm, 6 mm, 3 mm], periodic: false}
  dem:
    tool: sfrc-dem
    inputs: [specimen, calibration]
    with:
      scene: delamination
      solver: explicit
      physics: [beams, interface_links]
      material: {E: 135 GPa, nu: 0.24, density: 1600 kg/m^3}
      interface_links:
        axis: z
        normal_strength: "${strength}"
        shear_strength: "${strength}"
        G_Ic: 0.56 N/mm
        G_IIc: 0.56 N/mm
        precrack: {axis: x, length: 13.5 mm}
        contact: false
      delamination: {test: DCB, displacement: "${opening}", E: 135 GPa, nu: 0.24}
      explicit: {Ct: 0.9}
      loading: {periods: "${periods}", damping_ratio: 1, profile: linear}
      output: {frames: 3, series: 300}
  compare:
    tool: sfrc-post
    gather: true
    inputs: [dem]
    with: {report: delamination, correction: none, title: "DCB: DEM against simple beam theory"}
  compare_corrected:
    tool: sfrc-post
    gather: true
    inputs: [dem]
    with: {report: delamination, correction: isotropic, title: "DCB: DEM against corrected beam theory (chi = 0.653)"}
