#include <filesystem>
#include <sstream>

#include <fmt/format.h>

#include "run_parts.hpp"
#include "sfrc/io/xdmf.hpp"

namespace fs = std::filesystem;

namespace sfrc::dem::run_parts {

std::string frame_file(const std::string& work, std::uint64_t step) {
  return (fs::path(work) / fmt::format("frame_{:012d}.h5", step)).string();
}

void write_frame(io::Group& g, const Model& model, double t, std::uint64_t step, bool dynamic) {
  const Particles& p = model.particles;
  const std::size_t n = p.size();
  g.set_attribute("time", t);
  g.set_attribute("step", static_cast<std::int64_t>(step));
  g.write("position", p.x, {n, 3}, "m");
  std::vector<float> u(3 * n), q(4 * n);
  for (std::size_t k = 0; k < 3 * n; ++k) u[k] = static_cast<float>(p.x[k] - p.x0[k]);
  for (std::size_t k = 0; k < 4 * n; ++k) q[k] = static_cast<float>(p.q[k]);
  g.write("displacement", u, {n, 3}, "m");
  g.write("orientation", q, {n, 4}, "1");
  if (dynamic) {
    std::vector<float> v(3 * n);
    for (std::size_t k = 0; k < 3 * n; ++k) v[k] = static_cast<float>(p.v[k]);
    g.write("velocity", v, {n, 3}, "m/s");
  }
  // Per-bond arrays over all bonds (the order of /model/bonds/pairs), zero for the other sets.
  const std::size_t m = model.bond_count();
  std::size_t offset = 0;
  for (const auto& set : model.bonds) {
    for (const auto& a : set->outputs(p)) {
      std::vector<float> v(m, 0.0f);
      std::copy(a.values.begin(), a.values.end(), v.begin() + static_cast<std::ptrdiff_t>(offset));
      g.write("bond_" + a.name, v, {m}, a.units);
    }
    offset += set->size();
  }
}

void copy_frame(const io::Group& from, io::Group& to) {
  to.set_attribute("time", from.attribute_number("time"));
  to.set_attribute("step", from.attribute_integer("step", 0, io::kLargestExactInteger));
  for (const auto& name : from.children()) {
    io::Shape shape;
    const io::Group::Info info = from.info(name);
    if (info.type == io::ElementType::f64) {
      const auto v = from.read<double>(name, {}, "", &shape);
      to.write(name, v, shape, from.units(name));
    } else {
      const auto v = from.read<float>(name, {}, "", &shape);
      to.write(name, v, shape, from.units(name));
    }
  }
}

void write_xdmf_series(const std::string& xdmf, const std::string& h5, const Model& model,
                       const std::vector<double>& times, bool dynamic) {
  const std::size_t n = model.size();
  const std::string file = fs::path(h5).filename().string();
  std::ostringstream s;
  s.precision(17);
  s << "<?xml version=\"1.0\" ?>\n<!DOCTYPE Xdmf SYSTEM \"Xdmf.dtd\" []>\n<Xdmf Version=\"3.0\">\n  <Domain>\n";
  auto item = [&](const std::string& path, const std::string& dims, const std::string& type, int precision) {
    s << "          <DataItem Dimensions=\"" << dims << "\" NumberType=\"" << type << "\" Precision=\"" << precision
      << "\" Format=\"HDF\">" << file << ":" << path << "</DataItem>\n";
  };
  auto attribute = [&](const std::string& name, const std::string& path, const std::string& kind, const std::string& dims,
                       const std::string& center, int precision, const std::string& type = "Float") {
    s << "        <Attribute Name=\"" << name << "\" AttributeType=\"" << kind << "\" Center=\"" << center << "\">\n";
    item(path, dims, type, precision);
    s << "        </Attribute>\n";
  };
  const std::size_t m = model.bond_count();
  for (int part = 0; part < (m ? 2 : 1); ++part) {
    s << "    <Grid Name=\"" << (part == 0 ? "particles" : "bonds") << "\" GridType=\"Collection\" CollectionType=\"Temporal\">\n";
    for (std::size_t f = 0; f < times.size(); ++f) {
      const std::string fr = fmt::format("/frames/{:06d}", f);
      s << "      <Grid Name=\"" << (part == 0 ? "particles" : "bonds") << "\" GridType=\"Uniform\">\n"
        << "        <Time Value=\"" << times[f] << "\"/>\n";
      if (part == 0) {
        s << "        <Topology TopologyType=\"Polyvertex\" NumberOfElements=\"" << n << "\" NodesPerElement=\"1\"/>\n";
      } else {
        s << "        <Topology TopologyType=\"Polyline\" NumberOfElements=\"" << m << "\" NodesPerElement=\"2\">\n";
        item("/model/bonds/pairs", std::to_string(m) + " 2", "UInt", 4);
        s << "        </Topology>\n";
      }
      s << "        <Geometry GeometryType=\"XYZ\">\n";
      item(fr + "/position", std::to_string(n) + " 3", "Float", 8);
      s << "        </Geometry>\n";
      if (part == 0) {
        attribute("radius", "/model/particles/radius", "Scalar", std::to_string(n), "Node", 8);
        attribute("phase", "/model/particles/phase", "Scalar", std::to_string(n), "Node", 1, "UChar");
        attribute("displacement", fr + "/displacement", "Vector", std::to_string(n) + " 3", "Node", 4);
        if (dynamic) attribute("velocity", fr + "/velocity", "Vector", std::to_string(n) + " 3", "Node", 4);
      } else {
        for (const auto& set : model.bonds)
          for (const auto& a : set->outputs(model.particles))
            attribute(a.name, fr + "/bond_" + a.name, "Scalar", std::to_string(m), "Cell", 4);
      }
      s << "      </Grid>\n";
    }
    s << "    </Grid>\n";
  }
  s << "  </Domain>\n</Xdmf>\n";
  io::write_text_atomic(xdmf, s.str());
}

void write_model_info(io::File& f, const Model& model, const Specimen& sp) {
  const Particles& p = model.particles;
  const std::size_t n = p.size();
  io::Group g = f.create_group("model/particles");
  g.write("reference_position", p.x0, {n, 3}, "m");
  g.write("radius", p.radius, {n}, "m");
  g.write("mass", p.mass, {n}, "kg");
  g.write("phase", p.phase, {n}, "1");
  g.write("input_index", p.id, {n}, "1");
  io::Group b = f.create_group("model/bonds");
  std::vector<std::uint32_t> pairs;
  std::vector<std::uint8_t> kind;
  for (const auto& set : model.bonds) {
    pairs.insert(pairs.end(), set->pairs().begin(), set->pairs().end());
    for (std::size_t k = 0; k < set->size(); ++k) kind.push_back(set->kind(k));
  }
  if (!pairs.empty()) {
    b.write("pairs", pairs, {pairs.size() / 2, 2}, "1");
    if (kind.size() == pairs.size() / 2) b.write("kind", kind, {kind.size()}, "1");
  }
  f.group("model").set_attribute("source", sp.source);
}

}  // namespace sfrc::dem::run_parts
