#include "sfrc/dem/model/state.hpp"

#include <string>

#include "sfrc/core/error.hpp"
#include "sfrc/io/h5.hpp"

namespace sfrc::dem {

void save_model_state(io::Group& g, const Model& model) {
  const Particles& p = model.particles;
  const std::size_t n = p.size();
  io::Group s = g.create_group("particles");
  s.write("position", p.x, {n, 3}, "m");
  s.write("velocity", p.v, {n, 3}, "m/s");
  s.write("orientation", p.q, {n, 4}, "1");
  s.write("angular_velocity", p.w, {n, 3}, "rad/s");
  s.write("reference_position", p.x0, {n, 3}, "m");
  s.write("id", p.id, {n}, "1");
  io::Group b = g.create_group("bond_sets");
  b.set_attribute("count", static_cast<std::int64_t>(model.bonds.size()));
  for (std::size_t k = 0; k < model.bonds.size(); ++k) {
    io::Group bg = b.create_group(std::to_string(k));
    model.bonds[k]->save(bg);
  }
}

void load_model_state(const io::Group& g, Model& model) {
  Particles& p = model.particles;
  const std::size_t n = p.size();
  const io::Group s = g.group("particles");
  const auto id = s.read<std::uint32_t>("id", {n}, "1");
  if (id != p.id)
    throw Error(ErrorContext{g.file_name(), g.path() + "/particles/id", "", "the particles of the input model"},
                "the checkpoint belongs to another model");
  p.x = s.read<double>("position", {n, 3}, "m");
  p.v = s.read<double>("velocity", {n, 3}, "m/s");
  p.q = s.read<double>("orientation", {n, 4}, "1");
  p.w = s.read<double>("angular_velocity", {n, 3}, "rad/s");
  p.x0 = s.read<double>("reference_position", {n, 3}, "m");
  const io::Group b = g.group("bond_sets");
  if (static_cast<std::size_t>(b.attribute_integer("count", 0, io::kLargestExactInteger)) != model.bonds.size())
    throw Error(ErrorContext{g.file_name(), g.path() + "/bond_sets@count", "", std::to_string(model.bonds.size())},
                "the checkpoint has another number of bond sets");
  for (std::size_t k = 0; k < model.bonds.size(); ++k) {
    const io::Group bg = b.group(std::to_string(k));
    const std::size_t before = model.bonds[k]->size();
    model.bonds[k]->load(bg);
    if (model.bonds[k]->size() != before)
      throw Error(ErrorContext{g.file_name(), bg.path(), std::to_string(model.bonds[k]->size()), std::to_string(before)},
                  "the checkpoint has another number of bonds");
  }
}

}  // namespace sfrc::dem
