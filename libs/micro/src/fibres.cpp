#include "sfrc/micro/fibres.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

#include "sfrc/core/error.hpp"
#include "sfrc/io/schema.hpp"
#include "sfrc/io/xdmf.hpp"

namespace sfrc::micro {

void FibreSet::add(const std::array<double, 3>& c, double len, double r) {
  centre.insert(centre.end(), c.begin(), c.end());
  length.push_back(len);
  radius.push_back(r);
}

namespace {
// Area of {X^2 + Y^2 <= r^2, 0 <= X <= x, 0 <= Y <= y} for 0 <= x, y <= r.
double quadrant_area(double r, double x, double y) {
  if (x * x + y * y <= r * r) return x * y;
  const double xc = std::sqrt(std::max(0.0, r * r - y * y));  // where the circle's height is y
  auto primitive = [r](double X) {  // int sqrt(r^2 - X^2) dX
    const double s = std::clamp(X / r, -1.0, 1.0);
    return 0.5 * (X * std::sqrt(std::max(0.0, r * r - X * X)) + r * r * std::asin(s));
  };
  return xc * y + primitive(x) - primitive(xc);
}
// Oriented area int_0^x int_0^y 1_disk dY dX.
double signed_quadrant(double r, double x, double y) {
  const double sx = x < 0 ? -1.0 : 1.0, sy = y < 0 ? -1.0 : 1.0;
  return sx * sy * quadrant_area(r, std::min(std::abs(x), r), std::min(std::abs(y), r));
}
}  // namespace

double disk_rectangle_area(double r, double x0, double x1, double y0, double y1) {
  if (x1 <= x0 || y1 <= y0 || r <= 0) return 0.0;
  return signed_quadrant(r, x1, y1) - signed_quadrant(r, x0, y1) - signed_quadrant(r, x1, y0) +
         signed_quadrant(r, x0, y0);
}

double FibreSet::volume_fraction() const {
  const double V = box_volume();
  if (!(V > 0)) return 0.0;
  const bool all_periodic = periodic[0] && periodic[1] && periodic[2];
  double sum = 0;
  const int b = (axis + 1) % 3, c = (axis + 2) % 3;
  for (std::size_t i = 0; i < size(); ++i) {
    const double r = radius[i], L = length[i];
    if (all_periodic) {
      sum += M_PI * r * r * L;
      continue;
    }
    // Non-periodic box: the part of the cylinder inside it.
    const double* p = &centre[3 * i];
    const double lo = box_origin[axis], hi = box_origin[axis] + box_size[axis];
    const double axial = interval_overlap(p[axis] - L / 2, p[axis] + L / 2, lo, hi);
    const double area = disk_rectangle_area(r, box_origin[b] - p[b], box_origin[b] + box_size[b] - p[b],
                                            box_origin[c] - p[c], box_origin[c] + box_size[c] - p[c]);
    sum += axial * area;
  }
  return sum / V;
}

void write_fibres(const std::string& path, const FibreSet& f, const FibresFileInfo& info) {
  const std::size_t n = f.size();
  io::OutputFile out(path);
  io::File& file = out.file();
  io::write_header(file, "fibres", {info.tool, info.command_line, info.config_yaml, ""});
  file.set_attribute("volume_fraction_target", f.volume_fraction_target);
  file.set_attribute("volume_fraction", f.volume_fraction());
  file.set_attribute("seed", static_cast<std::int64_t>(f.seed));
  file.set_attribute("fibre_count", static_cast<std::int64_t>(n));
  std::vector<double> direction(3 * n, 0.0);
  for (std::size_t i = 0; i < n; ++i) direction[3 * i + f.axis] = 1.0;
  io::Group g = file.create_group("fibres");
  g.write("centre", f.centre, {n, 3}, "m");
  g.write("direction", direction, {n, 3}, "1");
  g.write("length", f.length, {n}, "m");
  g.write("radius", f.radius, {n}, "m");
  io::Group box = file.create_group("box");
  box.write("size", f.box_size.data(), {3}, "m");
  box.write("origin", f.box_origin.data(), {3}, "m");
  const std::uint8_t periodic[3] = {f.periodic[0], f.periodic[1], f.periodic[2]};
  box.write("periodic", periodic, {3}, "1");
  // For ParaView: each fibre as a line between its end points (apply a Tube filter, radius
  // from the cell array `radius`). Periodic fibres are drawn unwrapped across faces.
  std::vector<double> ends(6 * n);
  std::vector<std::uint32_t> segments(2 * n);
  for (std::size_t i = 0; i < n; ++i) {
    for (int k = 0; k < 3; ++k) ends[6 * i + k] = ends[6 * i + 3 + k] = f.centre[3 * i + k];
    ends[6 * i + f.axis] -= f.length[i] / 2;
    ends[6 * i + 3 + f.axis] += f.length[i] / 2;
    segments[2 * i] = static_cast<std::uint32_t>(2 * i);
    segments[2 * i + 1] = static_cast<std::uint32_t>(2 * i + 1);
  }
  io::Group view = file.create_group("view");
  view.write("end_points", ends, {2 * n, 3}, "m");
  view.write("segments", segments, {n, 2}, "1");
  out.commit();
  io::XdmfPoints x;
  x.points = 2 * n;
  x.positions = "/view/end_points";
  x.lines = n;
  x.line_connectivity = "/view/segments";
  x.line_arrays.push_back({"radius", "/fibres/radius", "Float", 8, 1, "Cell"});
  x.line_arrays.push_back({"length", "/fibres/length", "Float", 8, 1, "Cell"});
  io::write_xdmf(io::xdmf_companion(path), path, x);
}

FibreSet read_fibres(const std::string& path) {
  io::File file = io::open_kind(path, "fibres");
  FibreSet f;
  io::Shape shape;
  f.centre = file.read<double>("fibres/centre", {0, 3}, "m", &shape);
  const std::size_t n = shape[0];
  const auto direction = file.read<double>("fibres/direction", {n, 3}, "1");
  f.length = file.read<double>("fibres/length", {n}, "m");
  f.radius = file.read<double>("fibres/radius", {n}, "m");
  const auto size = file.read<double>("box/size", {3}, "m");
  const auto periodic = file.read<std::uint8_t>("box/periodic", {3}, "1");
  std::vector<double> origin{0, 0, 0};
  if (file.exists("box/origin")) origin = file.read<double>("box/origin", {3}, "m");
  for (int k = 0; k < 3; ++k) {
    f.box_size[k] = size[k];
    f.box_origin[k] = origin[k];
    f.periodic[k] = periodic[k] != 0;
    if (!(size[k] > 0) || !std::isfinite(size[k]))
      throw Error(ErrorContext{path, "/box/size", std::to_string(size[k]), "(0, inf) m, finite"}, "box edge not positive");
    if (!std::isfinite(origin[k]))
      throw Error(ErrorContext{path, "/box/origin", std::to_string(origin[k]), "a finite coordinate"}, "box origin not finite");
  }
  f.volume_fraction_target = file.attribute_number("volume_fraction_target");
  if (!(f.volume_fraction_target >= 0 && f.volume_fraction_target <= 1))
    throw Error(ErrorContext{path, "/@volume_fraction_target", std::to_string(f.volume_fraction_target), "[0, 1]"},
                "not a volume fraction");
  f.seed = static_cast<std::uint64_t>(file.attribute_integer("seed", 0, io::kLargestSeed));
  // All fibres must share one coordinate axis (the generator's case; voxeliser and phases
  // rely on it).
  f.axis = 0;
  for (std::size_t i = 0; i < n; ++i) {
    int axis = -1;
    for (int k = 0; k < 3; ++k)
      if (std::abs(direction[3 * i + k] - 1.0) < 1e-12) axis = k;
    if (i == 0 && axis >= 0) f.axis = axis;
    if (axis != f.axis)
      throw Error(ErrorContext{path, "/fibres/direction", "row " + std::to_string(i), "unit vectors along one common axis"},
                  "only fibres aligned with a common coordinate axis are supported");
    for (const auto& [name, value] : {std::pair<const char*, double>{"/fibres/length", f.length[i]}, {"/fibres/radius", f.radius[i]}})
      if (!(value > 0 && std::isfinite(value)))
        throw Error(ErrorContext{path, name, "row " + std::to_string(i) + ": " + std::to_string(value), "(0, inf) m"},
                    "a fibre's length and radius must be positive and finite");
  }
  return f;
}

}  // namespace sfrc::micro
