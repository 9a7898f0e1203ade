# The paper's three-point bending of PA6/GF30 with fibre/matrix debonding (sec. 5): specimens,
# interface parameters and the few values its text states about the curves. Values are as
# printed; the comment beside each gives the line of ../shared/reference/paper-dem-sfrc-debonding.txt
# it comes from. Only what the text states is here (the curves of Figs. 21 and 23 are not in the
# text): the text gives no deflection for the single fibre's 10.910 N, nor for the multi-fibre's
# 49.89 % broken. "Displacement" in the text is the loading line's deflection along Z.
source: "paper-dem-sfrc-debonding.txt, sec. 5.1 single-fibre composite (lines 879-924), sec. 5.2 multi-fibre composite (lines 930-966)"
description: "Three-point bending of PA6/GF30 simulated by DEM with mixed-mode interface links on the fibre/matrix interface: specimen, particles, interface strengths and fracture energies, and the force, deflection and broken-link ratio the text reports"
rows:
  single:
    length: 5 mm                        # "length l = 5mm", line 883
    width: 1 mm                         # "square section 1mm x 1mm", lines 882-883
    thickness: 1 mm                     # lines 882-883
    length_over_fibre_diameter: 11      # "d = l/11", line 884
    volume_fraction: 15.7 %             # fibres in the composite, line 884
    particles: 200000                   # "200 000 particles", line 883
    velocity: 5 mm/min                  # along Z on the upper edge, line 894
    tau_max: 2.496e4 MPa                # "2.496 x 10^4 MPa", line 895
    sigma_max: 6.24e3 MPa               # "6.24 x 10^3 MPa", line 896
    G_Ic: 0.5 N/mm                      # line 897
    G_IIc: 0.5 N/mm                     # line 897
    linear_limit_force: 7.684 N         # the force evolves linearly until 7.684 N, line 899
    linear_limit_deflection: 0.238 mm   # at 0.238 mm, lines 899-900
    slope_change_force: 8 N             # "a change in slope for a force of 8 N", line 903
    slope_change_deflection: 0.419 mm   # line 904
    rise_force: 10.910 N                # "the force rises again up to a value of 10.910 N", lines 905-906
    damage_onset_deflection: 0.201 mm   # "damage appears for a displacement equal to 0.201 mm", line 919
    final_broken_ratio: 58.482 %        # of the interfacial bonds, line 921
    final_deflection: 0.800 mm          # where 58.482 % are broken, line 922
    cut_x: 0.5 mm                       # the debonding area's cutting plane X = 0.5 mm, line 918
  multi:
    rev_size: 1 mm                      # "a cubic REV (1mm x 1mm x 1mm)", line 931
    subvolume_x: 0.1 mm                 # "sub-volume (0.1mm x 1mm x 0.1mm)", line 932
    subvolume_y: 1 mm                   # line 932
    subvolume_z: 0.1 mm                 # line 932
    scale_ratio: 3                      # "evolved from 1.5 to 3", line 933
    particles: 400000                   # "400 000 DE", lines 938-939
    tau_max: 4.992e4 MPa                # "4.992 x 10^4 MPa", line 942
    sigma_max: 1.248e4 MPa              # "1.248 x 10^4 MPa", line 942
    G_Ic: 0.5 N/mm                      # "the same material properties as ... the single-fibre model", lines 940-941
    G_IIc: 0.5 N/mm                     # lines 940-941
    linear_limit_force: 0.502 N         # the force develops linearly until 0.502 N, line 946
    linear_limit_deflection: 0.045 mm   # line 946; the broken ratio starts to increase there, lines 946-947
    saturation_deflection: 0.055 mm     # "a stage of saturation arises", line 949
    saturation_force: 0.528 N           # line 950; after it the force decreases, lines 952-953
    midplane_broken_ratio: 49.89 %      # broken when the debonding reaches the middle plane, lines 948-949
    cut_y: 1 mm                         # "cutting plane Y = 1 mm", Fig. 23 caption, line 966
