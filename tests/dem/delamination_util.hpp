#pragma once
// The small delamination scenes and specimens of the DEM tests (tests/dem/test_delamination.cpp,
// test_mpi.cpp), and the DCB run file's series read back.
#include <string>
#include <vector>

#include "dem_run_util.hpp"
#include "sfrc/io/h5.hpp"

namespace sfrc::dem::test {

// A delamination scene of these tests' material (strengths 60 MPa): the rest of the interface
// links' settings, the test and the solver block.
inline std::string delamination_scene(const std::string& links, const std::string& test, const std::string& solver) {
  return "scene: delamination\nphysics: [beams, interface_links]\n"
         "material: {E_mu: 50 GPa, r_mu: 0.5, density: 1500 kg/m^3}\n"
         "interface_links: {normal_strength: 60 MPa, shear_strength: 60 MPa, " +
         links + "}\ndelamination: " + test + "\noutput: {frames: 0, series: 200}\n" + solver + "\n";
}

// The DCB scene of these tests (one material and interface): pre-crack, opening, solver block.
inline std::string dcb_scene(const std::string& precrack, const std::string& displacement, const std::string& solver) {
  return delamination_scene("G_Ic: 300 J/m^2, G_IIc: 300 J/m^2, precrack: {length: " + precrack + "}, contact: false",
                            "{test: DCB, displacement: " + displacement + ", E: 20 GPa}", solver);
}

// The quasi-static DCB's specimen: 12 x 2 x 2 mm, 600 particles.
inline std::string qs_specimen() { return packed_box("dcb_qs_specimen", {12e-3, 2e-3, 2e-3}, 600, 0.55, 5); }

// To the first growth of the crack only (an opening of 0.25 mm): the comparisons of settings.
inline std::string short_scene(const std::string& solver) { return dcb_scene("4 mm", "0.25 mm", solver); }

inline std::string quasi_static(const std::string& settings) {
  return "solver: quasi-static\nlinear: {solver: direct}\nquasi_static: " + settings;
}

// The series and the specimen's record of a DCB run file.
struct DcbRun {
  std::vector<double> d, F, a, diss, work, balance;
  double w = 0, h = 0, a0 = 0;  // width, half thickness (arm), initial crack length
  std::string test;
};

inline DcbRun read_dcb(const std::string& path) {
  const io::File f = io::File::open_read(path);
  const io::Group s = f.group("series");
  DcbRun r;
  r.d = s.read<double>("displacement");
  r.F = s.read<double>("force");
  r.a = s.read<double>("crack_length");
  r.diss = s.read<double>("dissipated");
  r.work = s.read<double>("external_work");
  r.balance = s.read<double>("energy_balance_error");
  const io::Group g = f.group("delamination");
  r.w = g.attribute_number("width");
  r.h = 0.5 * g.attribute_number("thickness");
  r.a0 = g.attribute_number("crack_length");
  r.test = g.attribute_string("test");
  return r;
}

}  // namespace sfrc::dem::test
