# Three-point bending of aligned short fibres in PA6 (paper sec. 5.2, Figs. 22-23): a 1 mm cube
# REV of aligned fibres (SF 18, Vf 15.7 %, scale ratio 3: fibre length 1/3 mm, D = 18.5 um, along
# y; the box edge 1.0001 mm), from which the sub-volume 0.1 x 1 x 0.1 mm (long axis along the fibres) is cut; the whole
# beam on two lower edge lines at its ends, pushed down along z on the upper edge at mid-span.
# Materials, calibration and interface links as in bending-single.yaml, with the paper's strengths
# of sec. 5.2 scaled by 0.125 (the paper's tau_max = 4.992e4 MPa, sigma_max = 1.248e4 MPa put the
# elastic onset at 0.36 mm on our beams, beyond the run; scaled, at the paper's 0.045 mm; the
# paper's values are one --set away). Beam theory of the beam with the
# Mori-Tanaka moduli of the REV (sfrc-meanfield, fibres along y: the modulus along the fibres and
# the longitudinal shear in the y-z plane) is the elastic reference: the run's own
# transformed section treats the short fibres as continuous (docs/validation.md, "Bending").
# PA6 at nu = 0.26 (r_mu ~0.28), not at the reachable 0.292 (r_mu 0.06): the beam is slender
# (span / thickness 10) and its outer fibres reach ~4 % strain by 0.06 mm; with r_mu 0.06 the
# explicit run blew up at 0.063 mm, before any link broke, within the stable time step. Our
# reading: the thin beams buckle (an Euler strain of order r_mu^2 (r/L)^2 ~ 0.2 %, against ~5 %
# at r_mu 0.28); not yet shown.
#   sfrc-run pipelines/bending-multi.yaml                          (reduced: 20,000 particles, about 9 min)
#   sfrc-run pipelines/bending-multi.yaml --set particles=400000 --dry-run     (paper)
# Particles across a fibre diameter: 18.5 um / (2 r) = 2.4 at 20,000, 6.4 at 400,000; across the
# beam's 0.1 mm thickness 13 and 35.
name: bending-multi
description: Three-point bending of an aligned short-fibre PA6/GF30 beam with fibre/matrix debonding (DEM, paper sec. 5.2)
cost: "reduced default (20,000 particles, explicit over 3 periods from a smooth start, 100,000 steps): 9 min on 2 cores (measured); paper size (400,000 particles): about 20^(4/3) = 54x the particle-steps, 8 h here"
parameters:
  particles: 20000
  seed: 1
  deflection: 0.1 mm
  periods: 3          # loading time over the fundamental period T1 (explicit; smooth start: docs/validation.md, "Bending")
  tau_max: 6240 MPa    # the paper's 4.992e4 MPa x 0.125 (header)
  sigma_max: 1560 MPa  # the paper's 1.248e4 MPa x 0.125
  G_c: 0.5 N/mm
steps:
  fibres:
    tool: sfrc-fibres
    with: {fibre_diameter: 18.52 um, shape_factor: 18, volume_fraction: 0.157, scale_ratio: 3, axis: y, seed: "${seed}",
           subvolume: {origin: [0.45 mm, 0 mm, 0.45 mm], size: [0.1 mm, 1 mm, 0.1 mm]}}
  calibration_packing:
    tool: sfrc-pack
    with: {particles: 20000, compacity: 0.62, polydispersity: 0.3, coordination: 8.2, seed: "${seed}",
           box_size: [1 mm, 1 mm, 1 mm], periodic: false}
  calibration:
    tool: sfrc-calibrate
    inputs: [calibration_packing]
    with: {r_mu: [0.05, 0.075, 0.1, 0.15, 0.2, 0.3, 0.4, 0.5, 0.6], nu_mu: 0.3, axes: [x, y, z], degree: {P: 3, S: 3},
           targets: {matrix: pa6, fibre: e-glass}, check: false}
  specimen:
    tool: sfrc-pack
    with: {particles: "${particles}", compacity: 0.6, polydispersity: 0.3, coordination: 8.2, seed: "${seed}",
           box_origin: [0.45 mm, 0 mm, 0.45 mm], box_size: [0.1 mm, 1 mm, 0.1 mm], periodic: false}
  phases:
    tool: sfrc-phases
    inputs: [specimen, fibres]
  elastic:
    tool: sfrc-dem
    inputs: [phases, calibration]
    with:
      scene: bending
      physics: [beams, interface_links]
      matrix: {E: 2.03 GPa, nu: 0.26, density: 1130 kg/m^3}   # PA6 with r_mu ~0.28 (header)
      fibre: e-glass
      interface_links: {surface: fibres, area: beam, stiffness: beam, normal_strength: "${sigma_max}",
                        shear_strength: "${tau_max}", G_Ic: "${G_c}", G_IIc: "${G_c}"}
      bending: {displacement: "${deflection}", length_axis: y, load_axis: z, symmetry: false}
      solver: linear-static
      output: {frames: 1}
  dem:
    tool: sfrc-dem
    inputs: [phases, calibration]
    with:
      scene: bending
      physics: [beams, interface_links]
      matrix: {E: 2.03 GPa, nu: 0.26, density: 1130 kg/m^3}   # PA6 with r_mu ~0.28 (header)
      fibre: e-glass
      interface_links: {surface: fibres, area: beam, stiffness: beam, normal_strength: "${sigma_max}",
                        shear_strength: "${tau_max}", G_Ic: "${G_c}", G_IIc: "${G_c}"}
      bending: {displacement: "${deflection}", length_axis: y, load_axis: z, symmetry: false}
      solver: explicit
      explicit: {Ct: 0.9}
      loading: {periods: "${periods}", damping_ratio: 1, profile: smooth}
      output: {frames: 5, series: 300}
  meanfield:
    tool: sfrc-meanfield
    with: {matrix: pa6, fibre: e-glass, volume_fraction: 0.157, shape_factor: 18, models: [mori-tanaka], axis: y}
  report:
    tool: sfrc-post
    gather: true
    inputs: [elastic, dem, meanfield]
    with: {report: bending, reference: paper-bending, reference_row: multi, cut: {axis: y, at: 0.5 mm},
           title: "Aligned short fibres in PA6, three-point bending"}
