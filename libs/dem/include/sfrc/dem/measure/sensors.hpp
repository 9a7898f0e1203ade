#pragma once
// Sensors: time series of what a scene asked for (resultant force and moment of the supports
// and loads on a group, mean displacement and rotation of a group, energies), and the series
// its scene kind records beside them (SceneSetup::series).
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

}  // namespace sfrc::dem
