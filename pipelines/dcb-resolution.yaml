# DCB resolution study (issue: the speed/accuracy trade of the delamination DEM): the DCB of
# dcb.yaml (paper sec. 4.1: 45 x 6 x 3 mm, a0 = 13.5 mm, E = 135 GPa, G_Ic = 0.56 N/mm) at 5,000,
# 15,000 and 40,000 particles: 5.3, 7.7 and 10.6 mean diameters across the thickness 2e (2.7, 3.8
# and 5.3 per arm); the paper's 400,000 has 22 across the thickness. The interface strength is
# scaled with the particle size, sigma = 170 MPa x (n / 5000)^(2/3), so that the cohesive zone
# spans the same number of diameters (dcb.yaml's header; 3.2e3 MPa at 400,000 against the
# paper's 3e3). Explicit over 2 fundamental periods (dcb-trade.yaml: 1.5 to 6 give the same
# curve), the fastest solver at these sizes (docs/validation.md "DCB resolution study").
# The reports give each run's errors against simple and corrected beam theory, its wall time,
# and the error against the time (errors.md, delamination-trade.png).
#   sfrc-run pipelines/dcb-resolution.yaml -j 2                  (about 2.2 h on 2 cores, measured -j 1)
#   sfrc-run pipelines/dcb-resolution.yaml --set 'particles=[5000,15000,40000,400000]' \
#     --set 'strength=[170 MPa,354 MPa,680 MPa,3160 MPa]' --dry-run            (with the paper's size)
name: dcb-resolution
description: DCB by explicit DEM at 5.3 to 10.6 particles across the thickness, errors against beam theory and wall time
cost: "measured: 5,000 particles 199 s, 15,000 742 s, 40,000 7,135 s, each on one core beside other work (docs/validation.md); the paper's 400,000: about 10x the 40,000's particle-steps x 2.2 (time step): about 40 h on one core (--dry-run)"
parameters:
  particles: [5000, 15000, 40000]
  strength: [170 MPa, 354 MPa, 680 MPa]
  seed: 1
  opening: 2 mm
sweep:
  zip: [[particles, strength]]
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
      loading: {periods: 2, damping_ratio: 1, profile: linear}
      output: {frames: 0, series: 300}
  compare:
    tool: sfrc-post
    gather: true
    inputs: [dem]
    with: {report: delamination, correction: none, title: "DCB resolution: DEM against simple beam theory"}
  compare_corrected:
    tool: sfrc-post
    gather: true
    inputs: [dem]
    with: {report: delamination, correction: isotropic, title: "DCB resolution: DEM against corrected beam theory (chi = 0.653)"}
