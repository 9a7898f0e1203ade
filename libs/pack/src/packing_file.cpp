#include "sfrc/pack/packing_file.hpp"

#include <cmath>
#include <string>

#include "sfrc/core/error.hpp"
#include "sfrc/io/schema.hpp"
#include "sfrc/io/xdmf.hpp"

namespace sfrc::pack {
namespace {

void write_content(io::File& file, const Packing& p) {
  const std::size_t n = p.size(), m = p.bonds();
  file.set_attribute("compacity", p.compacity());
  file.set_attribute("coordination", p.coordination());
  file.set_attribute("epsilon", p.epsilon);
  file.set_attribute("seed", static_cast<std::int64_t>(p.seed));
  file.set_attribute("particle_count", static_cast<std::int64_t>(n));
  file.set_attribute("bond_count", static_cast<std::int64_t>(m));
  io::Group particles = file.create_group("particles");
  particles.write("position", p.position, {n, 3}, "m");
  particles.write("radius", p.radius, {n}, "m");
  io::Group bonds = file.create_group("bonds");
  bonds.write("pairs", p.pairs, {m, 2}, "1");
  io::Group box = file.create_group("box");
  box.write("size", p.box.size.data(), {3}, "m");
  box.write("origin", p.box.origin.data(), {3}, "m");
  const std::uint8_t periodic[3] = {p.box.periodic[0], p.box.periodic[1], p.box.periodic[2]};
  box.write("periodic", periodic, {3}, "1");
}

io::XdmfPoints points_view(const Packing& p) {
  io::XdmfPoints x;
  x.points = p.size();
  x.positions = "/particles/position";
  x.lines = p.bonds();
  x.line_connectivity = p.bonds() ? "/bonds/pairs" : "";
  x.point_arrays.push_back({"radius", "/particles/radius", "Float", 8, 1, "Node"});
  return x;
}

[[noreturn]] void bad(const std::string& path, const std::string& field, const std::string& value,
                      const std::string& allowed, const std::string& problem) {
  throw Error(ErrorContext{path, field, value, allowed}, problem);
}

Packing read_content(const io::File& file, const std::string& path) {
  Packing p;
  io::Shape shape;
  p.position = file.read<double>("particles/position", {0, 3}, "m", &shape);
  const std::size_t n = shape[0];
  p.radius = file.read<double>("particles/radius", {n}, "m");
  p.pairs = file.read<std::uint32_t>("bonds/pairs", {0, 2}, "1");
  const auto size = file.read<double>("box/size", {3}, "m");
  const auto origin = file.read<double>("box/origin", {3}, "m");
  const auto periodic = file.read<std::uint8_t>("box/periodic", {3}, "1");
  for (int k = 0; k < 3; ++k) {
    if (!(size[k] > 0) || !std::isfinite(size[k]))
      bad(path, "/box/size", std::to_string(size[k]), "(0, inf) m", "box edge not positive");
    p.box.size[k] = size[k];
    p.box.origin[k] = origin[k];
    p.box.periodic[k] = periodic[k] != 0;
  }
  p.epsilon = file.attribute_number("epsilon");
  p.seed = static_cast<std::uint64_t>(file.attribute_integer("seed", 0, io::kLargestSeed));
  file.attribute_number("compacity");
  file.attribute_number("coordination");
  for (std::size_t i = 0; i < n; ++i) {
    if (!(p.radius[i] > 0) || !std::isfinite(p.radius[i]))
      bad(path, "/particles/radius", "row " + std::to_string(i) + ": " + std::to_string(p.radius[i]), "(0, inf) m",
          "radius not positive");
    for (int k = 0; k < 3; ++k) {
      const double x = p.position[3 * i + k], lo = p.box.origin[k], hi = lo + p.box.size[k];
      const double tol = 1e-9 * p.box.size[k];
      if (!(x >= lo - tol && x <= hi + tol))
        bad(path, "/particles/position", "row " + std::to_string(i) + ", component " + std::to_string(k) + ": " +
                                             std::to_string(x),
            "[" + std::to_string(lo) + ", " + std::to_string(hi) + "] m (the box)", "particle centre outside the box");
    }
  }
  const std::size_t m = p.pairs.size() / 2;
  for (std::size_t b = 0; b < m; ++b) {
    const std::uint32_t i = p.pairs[2 * b], j = p.pairs[2 * b + 1];
    if (!(i < j) || j >= n)
      bad(path, "/bonds/pairs", "row " + std::to_string(b) + ": [" + std::to_string(i) + ", " + std::to_string(j) + "]",
          "0 <= i < j < " + std::to_string(n), j >= n ? "particle index out of range" : "pair not ordered (i < j)");
  }
  return p;
}

}  // namespace

void write_packing(const std::string& path, const Packing& p, const FileInfo& info, const Quality* q) {
  {
    io::OutputFile out(path);
    io::File& file = out.file();
    io::write_header(file, "packing", {info.tool, info.command_line, info.config_yaml, ""});
    write_content(file, p);
    if (q) {
      file.set_attribute("max_overlap", q->max_overlap);
      file.set_attribute("fabric_eigenvalues", std::vector<double>(q->fabric.begin(), q->fabric.end()));
      file.set_attribute("particles_without_bonds", static_cast<std::int64_t>(q->without_bonds));
      std::vector<std::int64_t> hist(q->coordination_histogram.begin(), q->coordination_histogram.end());
      file.create_group("quality").write("coordination_histogram", hist, {hist.size()}, "1");
    }
    out.commit();
  }
  io::write_xdmf(io::xdmf_companion(path), path, points_view(p));
}

void write_model(const std::string& path, const Model& model, const FileInfo& info,
                 const std::vector<std::pair<std::string, double>>& attributes) {
  const Packing& p = model.packing;
  if (model.phase.size() != p.size() || model.kind.size() != p.bonds())
    throw Error(ErrorContext{path, "/particles/phase", "", "one phase per particle and one kind per bond"},
                "inconsistent model");
  std::size_t interface = 0;
  for (auto k : model.kind) interface += k == 2;
  // Normals are written when the model has them (a model built without them writes none).
  const bool normals = model.interface_normal.size() == 3 * interface;
  if (!normals && !model.interface_normal.empty())
    throw Error(ErrorContext{path, "/bonds/interface_normal", std::to_string(model.interface_normal.size()) + " values",
                             "3 per interface bond (" + std::to_string(3 * interface) + ")"},
                "inconsistent model");
  {
    io::OutputFile out(path);
    io::File& file = out.file();
    io::write_header(file, "model", {info.tool, info.command_line, info.config_yaml, ""});
    write_content(file, p);
    for (const auto& [name, value] : attributes) file.set_attribute(name, value);
    file.group("particles").write("phase", model.phase, {p.size()}, "1");
    file.group("bonds").write("kind", model.kind, {p.bonds()}, "1");
    if (normals) file.group("bonds").write("interface_normal", model.interface_normal, {interface, 3}, "1");
    if (normals || model.interface_area != 0) file.set_attribute("interface_area", model.interface_area);
    out.commit();
  }
  io::XdmfPoints x = points_view(p);
  x.point_arrays.push_back({"phase", "/particles/phase", "UChar", 1, 1, "Node"});
  if (p.bonds()) x.line_arrays.push_back({"kind", "/bonds/kind", "UChar", 1, 1, "Cell"});
  io::write_xdmf(io::xdmf_companion(path), path, x);
}

Packing read_packing(const std::string& path) {
  const io::File file = io::open_kind(path, "packing");
  return read_content(file, path);
}

Model read_model(const std::string& path) {
  const io::File file = io::open_kind(path, "model");
  Model m;
  m.packing = read_content(file, path);
  const std::size_t n = m.packing.size(), nb = m.packing.bonds();
  m.phase = file.read<std::uint8_t>("particles/phase", {n}, "1");
  m.kind = file.read<std::uint8_t>("bonds/kind", {nb}, "1");
  for (std::size_t i = 0; i < n; ++i)
    if (m.phase[i] > 1)
      bad(path, "/particles/phase", "row " + std::to_string(i) + ": " + std::to_string(m.phase[i]), "0 (matrix), 1 (fibre)",
          "unknown phase");
  for (std::size_t b = 0; b < nb; ++b) {
    const std::uint8_t a = m.phase[m.packing.pairs[2 * b]], c = m.phase[m.packing.pairs[2 * b + 1]];
    const std::uint8_t want = a != c ? 2 : a;
    if (m.kind[b] != want)
      bad(path, "/bonds/kind", "row " + std::to_string(b) + ": " + std::to_string(m.kind[b]),
          std::to_string(want) + " for phases " + std::to_string(a) + ", " + std::to_string(c),
          "bond kind inconsistent with the phases of its particles");
  }
  std::size_t interface = 0;
  for (auto k : m.kind) interface += k == 2;
  if (file.exists("bonds/interface_normal")) {
    io::Shape shape;
    m.interface_normal = file.read<double>("bonds/interface_normal", {0, 3}, "1", &shape);
    if (shape[0] != interface)
      bad(path, "/bonds/interface_normal", std::to_string(shape[0]) + " rows",
          std::to_string(interface) + " (one per interface bond, kind 2)", "wrong number of interface normals");
    for (std::size_t r = 0; r < interface; ++r) {
      const double* v = &m.interface_normal[3 * r];
      const double len = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
      if (!(std::abs(len - 1) <= 1e-6))
        bad(path, "/bonds/interface_normal",
            "row " + std::to_string(r) + ": [" + std::to_string(v[0]) + ", " + std::to_string(v[1]) + ", " +
                std::to_string(v[2]) + "], length " + std::to_string(len),
            "a unit vector (length 1 within 1e-6)", "interface normal not a unit vector");
    }
  }
  if (file.has_attribute("interface_area")) {
    m.interface_area = file.attribute_number("interface_area");
    if (!(m.interface_area >= 0) || !std::isfinite(m.interface_area))
      bad(path, "@interface_area", std::to_string(m.interface_area), "[0, inf) m^2", "negative or infinite fibre surface");
  }
  return m;
}

}  // namespace sfrc::pack
