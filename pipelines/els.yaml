# ELS (mode II, paper sec. 4.2, Figs. 14-16): free length L = 105 mm from the load line (x = 0) to
# the clamp (the paper's l; the specimen is packed 5 mm longer and that overhang is clamped),
# 2e = 3.6 mm, a0 = 60 mm from the load line, E = 150 GPa, G_IIc = 1.5 N/mm, interface links on the
# mid-plane with contact in the pre-crack (the arms press on each other: no interpenetration), the
# load-point deflection imposed on the whole cracked end; against beam theory with the Timoshenko
# shear term of G12 = 6 GPa (the isotropic beam lattice has G = E / (2 (1 + nu)): the reference's
# shear term is the only place G12 enters).
# Reduced default: width 5 mm instead of 20 mm (beam theory and the DEM force scale with w: the
# report compares per the width of each run) and a shear strength scaled for the cohesive zone
# (about sqrt(E h G_IIc) / tau_max, h = 1.8 mm) to span 3 mean diameters: tau ~ 255 MPa at
# d = 0.82 mm, the paper's 2.5e3 MPa at its 10 particles across the thickness being 0.25 mm.
#   sfrc-run pipelines/els.yaml                                       (reduced: 4,000 particles)
#   sfrc-run pipelines/els.yaml --set width="20 mm" --set particles=198000 --set strength="2.5e3 MPa" --dry-run
#   sfrc-run pipelines/els.yaml --set 'sweep=~' --set steps.dem.with.solver=quasi-static --set 'steps.dem.with.explicit=~' --set 'steps.dem.with.loading=~' \
#     --set 'steps.dem.with.linear={solver: direct}' \
#     --set 'steps.dem.with.quasi_static={control: dissipation, increments: 5, dissipation_step: 4, tolerance: 1e-4, max_iterations: 60}'
#                     (the rate-independent answer by path following: about 13 min, RMS of F 14 % against 34 %; docs/validation.md)
name: els
description: ELS mode II delamination by DEM (interface links, contact) against beam theory
cost: "reduced default (4,000 particles, width 5 mm, 243,000 steps): 2 min 6 s on 2 cores (106 s the DEM run, measured); paper size (198,000 particles, w = 20 mm): about 50x the particle-steps"
parameters:
  particles: 4000
  seed: 1
  width: 5 mm
  strength: 255 MPa
  periods: [5]        # loading time over the fundamental period (the speed/accuracy trade: docs/validation.md)
  deflection: 20 mm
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
           box_size: [110 mm, "${width}", 3.6 mm], periodic: false}
  dem:
    tool: sfrc-dem
    inputs: [specimen, calibration]
    with:
      scene: delamination
      solver: explicit
      physics: [beams, interface_links]
      material: {E: 150 GPa, nu: 0.24, density: 1600 kg/m^3}
      interface_links:
        axis: z
        normal_strength: "${strength}"
        shear_strength: "${strength}"
        G_Ic: 1.5 N/mm
        G_IIc: 1.5 N/mm
        precrack: {axis: x, length: 60 mm}
        contact: true
      delamination: {test: ELS, displacement: "${deflection}", free_length: 105 mm, E: 150 GPa, nu: 0.24, shear_modulus: 6 GPa}
      explicit: {Ct: 0.9}
      loading: {periods: "${periods}", damping_ratio: 1, profile: smooth}
      output: {frames: 3, series: 300}
  compare:
    tool: sfrc-post
    gather: true
    inputs: [dem]
    with: {report: delamination, title: "ELS: DEM against beam theory (with shear)"}
