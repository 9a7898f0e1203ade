# Three-point bending of a single UD glass fibre in PA6 (paper sec. 5.1, Figs. 20-21): the half
# beam (1 x 1 mm section, l = 5 mm from the mid-span symmetry plane to the support on the lower
# edge of the far end) with one fibre of diameter l / 11 along it, beams calibrated to PA6 and
# E-glass (sfrc-calibrate; PA6's nu = 0.33 out of reach: the nearest reachable value), interface
# links on every fibre/matrix bond (sfrc-phases' fibre surface normals), no pre-crack, the
# loading line pushed down on the upper edge at the symmetry plane to 0.8 mm.
# Interface links as the paper has them: the strengths act on the mean beam section (area: beam;
# eqs. 11-16), the links as stiff as the beams they replace (stiffness: beam), G_Ic = G_IIc =
# 0.5 N/mm; brittle at these strengths (a link breaks at onset). The paper's tau_max = 2.496e4 MPa
# and sigma_max = 6.24e3 MPa act on its own beam sections, whose calibration it does not give:
# on ours the first link of the elastic solution reaches its onset at 2.9 mm (16 N), beyond the
# run. The defaults scale both by 0.069 so that this onset falls at the paper's 0.2 mm; the
# paper's values are one --set away (docs/validation.md, "Bending").
#   sfrc-run pipelines/bending-single.yaml                        (reduced: 10,000 particles, about 2.3 min)
#   sfrc-run pipelines/bending-single.yaml --set sigma_max="6.24e3 MPa" --set tau_max="2.496e4 MPa"
#   sfrc-run pipelines/bending-single.yaml --set particles=200000 --dry-run     (paper)
# Particles across the fibre diameter: about 0.45 mm / (2 r) = 5.5 at 10,000, 15 at 200,000;
# across the beam's thickness 12 and 33.
name: bending-single
description: Three-point bending of a single-fibre PA6/GF30 beam with fibre/matrix debonding (DEM, paper sec. 5.1)
cost: "reduced default (10,000 particles, explicit over 3 periods from a smooth start, 89,000 steps): about 2.3 min on 2 cores (1.7 min measured at 67,000 steps); paper size (200,000 particles, 234,000 steps): about 4 h here"
parameters:
  particles: 10000
  seed: 1
  deflection: 0.8 mm
  periods: 3          # loading time over the fundamental period T1 (explicit; smooth start: docs/validation.md, "Bending")
  tau_max: 1718 MPa   # the paper's 2.496e4 MPa x 0.0688 (header)
  sigma_max: 430 MPa  # the paper's 6.24e3 MPa x 0.0688
  G_c: 0.5 N/mm
steps:
  fibre:
    tool: sfrc-fibres
    with: {layout: single, box_size: [5 mm, 1 mm, 1 mm], fibre_diameter: 0.45454545 mm, axis: x}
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
           box_size: [5 mm, 1 mm, 1 mm], periodic: false}
  phases:
    tool: sfrc-phases
    inputs: [specimen, fibre]
  elastic:
    tool: sfrc-dem
    inputs: [phases, calibration]
    with:
      scene: bending
      physics: [beams, interface_links]
      matrix: pa6
      fibre: e-glass
      interface_links: {surface: fibres, area: beam, stiffness: beam, normal_strength: "${sigma_max}",
                        shear_strength: "${tau_max}", G_Ic: "${G_c}", G_IIc: "${G_c}"}
      bending: {displacement: "${deflection}", length_axis: x, load_axis: z, symmetry: true}
      solver: linear-static
      output: {frames: 1}
  dem:
    tool: sfrc-dem
    inputs: [phases, calibration]
    with:
      scene: bending
      physics: [beams, interface_links]
      matrix: pa6
      fibre: e-glass
      interface_links: {surface: fibres, area: beam, stiffness: beam, normal_strength: "${sigma_max}",
                        shear_strength: "${tau_max}", G_Ic: "${G_c}", G_IIc: "${G_c}"}
      bending: {displacement: "${deflection}", length_axis: x, load_axis: z, symmetry: true}
      solver: explicit
      explicit: {Ct: 0.9}
      loading: {periods: "${periods}", damping_ratio: 1, profile: smooth}
      output: {frames: 5, series: 300}
  report:
    tool: sfrc-post
    gather: true
    inputs: [elastic, dem]
    with: {report: bending, reference: paper-bending, reference_row: single, cut: {axis: x, at: 0.5 mm},
           title: "Single fibre in PA6, three-point bending (half beam)"}
