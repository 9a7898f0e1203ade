# MMB (mixed mode I+II, paper sec. 4.3, Fig. 17): half-span L = 50 mm (hinge at the cracked end
# x = 0 to the mid-span roller; the paper's l in eqs. 19-20), lever arm c = 50 mm, 2e = 3 mm,
# a0 = 30 mm from the hinge, E = 135 GPa, G_Ic = G_IIc = 4 N/mm, power law alpha = 1 (eq. 26).
# Supports: the lower arm held at the hinge and at the far end (x = 2L). A rigid weightless lever
# (`lever: true`) pulls the upper arm's hinge with F1 = F c/L (eq. 19) and pushes the mid-span
# roller with F2 = F (c+L)/L (eq. 20); its load point moves by `displacement` (through a penalty
# spring 20 times stiffer than the specimen), so the force ratio is the lever's at every crack
# length. (The paper's V2/V1 = 0.027 matches no crack length: docs/validation.md; `lever: false`
# with `velocity_ratio` imposes the two displacements instead.) Reported: the lever's load F
# against its load-point displacement (c/L) delta_1 + ((c+L)/L) delta_2.
# Reduced default: width 5 mm (10 mm in the paper) and strengths scaled for cohesive zones of
# about 3 mean diameters (sigma ~ 306 MPa, tau ~ 430 MPa at d = 0.7 mm; the paper: 1.4e4 / 3.5e3 MPa).
#   sfrc-run pipelines/mmb.yaml                                        (reduced: 5,000 particles)
#   sfrc-run pipelines/mmb.yaml --set width="10 mm" --set particles=237000 --set normal_strength="1.4e4 MPa" --set shear_strength="3.5e3 MPa" --dry-run
#   sfrc-run pipelines/mmb.yaml --set 'sweep=~' --set steps.dem.with.solver=quasi-static --set 'steps.dem.with.explicit=~' --set 'steps.dem.with.loading=~' \
#     --set 'steps.dem.with.linear={solver: direct}' \
#     --set 'steps.dem.with.quasi_static={control: dissipation, increments: 5, dissipation_step: 4, tolerance: 1e-4, max_iterations: 60}'
#                     (the rate-independent answer by path following; docs/validation.md)
name: mmb
description: MMB mixed-mode delamination by DEM (interface links) against beam theory
cost: "reduced default (5,000 particles, width 5 mm, explicit over 4 periods): about 4 min on 2 cores (193 s the DEM run, measured); paper size (237,000 particles): about 50x"
parameters:
  particles: 5000
  seed: 1
  width: 5 mm
  normal_strength: 306 MPa
  shear_strength: 430 MPa
  periods: [4]        # loading time over the fundamental period of the supported beam
  opening: 15 mm      # the lever's load-point displacement at the end (beam theory: a = L at 14.55 mm)
sweep:
  matrix: [periods]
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
    with: {particles: "${particles}", compacity: 0.57, polydispersity: 0.3, coordination: 8.2, seed: "${seed}",
           box_size: [101 mm, "${width}", 3 mm], periodic: false}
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
        normal_strength: "${normal_strength}"
        shear_strength: "${shear_strength}"
        G_Ic: 4 N/mm
        G_IIc: 4 N/mm
        alpha: 1
        precrack: {axis: x, length: 30 mm}
        contact: true
      delamination: {test: MMB, displacement: "${opening}", half_span: 50 mm, lever_arm: 50 mm, lever: true,
                     E: 135 GPa, nu: 0.24}
      explicit: {Ct: 0.9}
      loading: {periods: "${periods}", damping_ratio: 1, profile: smooth}
      output: {frames: 3, series: 300}
  compare:
    tool: sfrc-post
    gather: true
    inputs: [dem]
    with: {report: delamination, title: "MMB: DEM against beam theory"}
