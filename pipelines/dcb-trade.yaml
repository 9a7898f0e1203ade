# Speed against accuracy of the explicit DCB (docs/validation.md "Delamination by DEM"):
# a small DCB (16 x 3 x 2 mm, a0 = 5 mm, 1,500 particles, E = 20 GPa, G_Ic = 300 J/m^2,
# sigma_max = 60 MPa: a cohesive zone of about 3 diameters) loaded over 1.5 to 6 fundamental
# periods with 0.5 to 2 times critical damping of the fundamental mode, and once quasi-statically
# (path following by the crack-tip link: the rate-independent answer). The report gives each run's
# peak force and force RMS against beam theory; each run's wall time is in its done.json.
#   sfrc-run pipelines/dcb-trade.yaml -j 2          (about 7 min on 2 cores)
name: dcb-trade
description: explicit DCB, error against loading time (periods) and damping, beside the quasi-static answer
cost: "about 8 min on 2 cores (9 explicit runs of 15-70 s, one quasi-static, a 1 min calibration)"
parameters:
  seed: 1
  periods: [1.5, 3, 6]
  damping: [0.5, 1, 2]
sweep:
  matrix: [periods, damping]
steps:
  calibration_packing:
    tool: sfrc-pack
    with: {particles: 20000, compacity: 0.57, polydispersity: 0.3, coordination: 8.2, seed: "${seed}",
           box_size: [1 mm, 1 mm, 1 mm], periodic: false}
  calibration:
    tool: sfrc-calibrate
    inputs: [calibration_packing]
    with: {r_mu: [0.2, 0.3, 0.4, 0.5, 0.6, 0.8], nu_mu: 0.3, axes: [x, y, z], degree: {P: 3, S: 3}, check: false}
  specimen:
    tool: sfrc-pack
    with: {particles: 1500, compacity: 0.57, polydispersity: 0.3, coordination: 8.2, seed: 3,
           box_size: [16 mm, 3 mm, 2 mm], periodic: false}
  dem:
    tool: sfrc-dem
    inputs: [specimen, calibration]
    with:
      scene: delamination
      solver: explicit
      physics: [beams, interface_links]
      material: {E: 20 GPa, nu: 0.24, density: 1500 kg/m^3}
      interface_links:
        normal_strength: 60 MPa
        shear_strength: 60 MPa
        G_Ic: 300 J/m^2
        G_IIc: 300 J/m^2
        precrack: {length: 5 mm}
        contact: false
      delamination: {test: DCB, displacement: 1.0 mm, E: 20 GPa, nu: 0.24}
      explicit: {Ct: 0.9}
      loading: {periods: "${periods}", damping_ratio: "${damping}", profile: linear}
      output: {frames: 0, series: 300}
  dem_static:
    # The rate-independent answer: quasi-static path following by the crack-tip link (one run).
    tool: sfrc-dem
    inputs: [specimen, calibration]
    with:
      scene: delamination
      solver: quasi-static
      physics: [beams, interface_links]
      material: {E: 20 GPa, nu: 0.24, density: 1500 kg/m^3}
      interface_links:
        normal_strength: 60 MPa
        shear_strength: 60 MPa
        G_Ic: 300 J/m^2
        G_IIc: 300 J/m^2
        precrack: {length: 5 mm}
        contact: false
      delamination: {test: DCB, displacement: 1.0 mm, E: 20 GPa, nu: 0.24}
      linear: {solver: direct}
      quasi_static: {control: crack-tip, tip_step: 1, increments: 10, max_iterations: 60}
      output: {frames: 0, series: 300}
  compare:
    tool: sfrc-post
    gather: true
    inputs: [dem, dem_static]
    with: {report: delamination, correction: none, title: "DCB: loading time and damping"}
