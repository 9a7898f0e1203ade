#pragma once
// Sensors: time series of what a scene asked for (resultant force and moment of the supports
// and loads on a group, mean displacement and rotation of a group, energies), and the tensile
// test's E and nu (nu from the lateral contraction of the central region).
#include <string>
#include <vector>

#include "sfrc/dem/solvers/explicit.hpp"
#include "sfrc/dem/scenes/scene.hpp"

namespace sfrc::io {
class Group;
}

namespace sfrc::dem {

struct Series {
  std::string name, units;
  int components = 1;
  std::vector<double> values;  // [points][components]
};

class Recorder {
 public:
  explicit Recorder(const ResolvedScene& scene);
  // One point at time t: reactions per constraint, loads evaluated at `t`, energies when the
  // scene has an energies sensor (may be null otherwise).
  void record(double t, std::uint64_t step, const Model& model, const std::vector<double>& reactions,
              const Energies* energies);
  const std::vector<Series>& series() const { return series_; }
  const Series& get(const std::string& name) const;
  std::size_t points() const { return series_.empty() ? 0 : series_[0].values.size(); }
  // The last value of a 3-component sensor.
  V3 last(const std::string& name) const;
  void save(io::Group& g) const;
  void load(const io::Group& g);

 private:
  const ResolvedScene& scene_;
  std::vector<Series> series_;
};

// The resultant force on a sensor's group (supports and loads) and its moment about the group's
// reference centre, at time t.
void resultant(const ResolvedSensor& s, const Model& model, const Boundary& b, const std::vector<double>& reactions,
               double t, V3& force, V3& moment);

struct TensileResult {
  double E = 0;          // (F_top / A) / eps_axial of the central region (an extensometer)
  double E_faces = 0;    // (F_top / A) / (u_top / L): the faces' strain
  double nu = 0;         // -(eps_l1 + eps_l2) / (2 eps_axial), central region
  double nu_lateral[2] = {0, 0};
  double stress = 0, strain = 0, strain_gauge[3] = {0, 0, 0};  // strain_gauge in axis, lateral1, lateral2 order
  double force_top = 0, force_bottom = 0;
  double length = 0, area = 0, displacement = 0;
};
// The crack length of a delamination test from the broken interface links (from the loaded end).
double crack_length(const DelaminationSetup& setup, const Model& model);

// From the current state and the axial reactions of the two faces.
TensileResult analyse_tensile(const TensileSetup& t, const Model& model, double force_top, double force_bottom);

// The axial resultants of the top and bottom faces from the reactions of a resolved tensile scene.
void tensile_forces(const ResolvedScene& scene, const std::vector<double>& reactions, double& top, double& bottom);

// The tensile scene solved linear-statically on `model` (left in its loaded state).
TensileResult solve_tensile_linear(Model& model, const Scene& scene, LinearReport* report = nullptr);

}  // namespace sfrc::dem
