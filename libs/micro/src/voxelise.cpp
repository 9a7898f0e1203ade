#include "sfrc/micro/voxelise.hpp"

#include <omp.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <optional>

#include "sfrc/core/error.hpp"
#include "sfrc/io/schema.hpp"
#include "sfrc/io/xdmf.hpp"

namespace sfrc::micro {

double Grid::phase_fraction() const {
  if (phase.empty()) return 0.0;
  std::size_t ones = 0;
  for (auto p : phase) ones += p;
  return static_cast<double>(ones) / static_cast<double>(phase.size());
}

double Grid::fraction_mean() const {
  if (fibre_fraction.empty()) return std::numeric_limits<double>::quiet_NaN();
  double s = 0;
  for (float f : fibre_fraction) s += f;
  return s / static_cast<double>(fibre_fraction.size());
}

namespace {

// Index range of voxels along one axis whose centre lies in [lo, hi], or that overlap (lo, hi),
// in unwrapped voxel indices.
struct Span {
  long first, last;  // inclusive; empty when last < first
};
Span centres_within(double lo, double hi, double origin, double h) {
  return {static_cast<long>(std::ceil((lo - origin) / h - 0.5)), static_cast<long>(std::floor((hi - origin) / h - 0.5))};
}
Span cells_overlapping(double lo, double hi, double origin, double h) {
  return {static_cast<long>(std::floor((lo - origin) / h)), static_cast<long>(std::ceil((hi - origin) / h)) - 1};
}

// Unwrapped index -> grid index; -1 outside a non-periodic grid.
inline long wrap_index(long i, long n, bool periodic) {
  if (periodic) return ((i % n) + n) % n;
  return (i < 0 || i >= n) ? -1 : i;
}

}  // namespace

Grid voxelise(const FibreSet& f, const VoxeliseSettings& s) {
  if (s.voxels < 1) throw Error(ErrorContext{"", "voxels", std::to_string(s.voxels), "[1, inf)"}, "no voxels");
  Grid g;
  const double longest = *std::max_element(f.box_size.begin(), f.box_size.end());
  const double h0 = longest / static_cast<double>(s.voxels);
  for (int k = 0; k < 3; ++k) {
    g.cells[k] = std::max<std::size_t>(1, static_cast<std::size_t>(std::llround(f.box_size[k] / h0)));
    g.spacing[k] = f.box_size[k] / static_cast<double>(g.cells[k]);
    g.origin[k] = f.box_origin[k];
    g.periodic[k] = f.periodic[k];
  }
  const std::size_t n = g.size();
  if (n > (std::size_t{1} << 40)) throw Error(ErrorContext{"", "voxels", std::to_string(s.voxels), ""}, "grid too large");
  g.phase.assign(n, 0);
  if (s.composite) g.fibre_fraction.assign(n, 0.0f);

  const int a = f.axis, b = (a + 1) % 3, c = (a + 2) % 3;
  const long na = static_cast<long>(g.cells[a]), nb = static_cast<long>(g.cells[b]), nc = static_cast<long>(g.cells[c]);
  // Voxel strides along the fibre axis and across it.
  const std::size_t stride[3] = {1, g.cells[0], g.cells[0] * g.cells[1]};
  const long nz = static_cast<long>(g.cells[2]);

  // Threads own slabs of z planes: every voxel is written by one thread, in fibre order, so the
  // result does not depend on the thread count.
  if (s.threads > 0) omp_set_num_threads(s.threads);
#pragma omp parallel
  {
    const int nt = omp_get_num_threads(), tid = omp_get_thread_num();
    const long z0 = nz * tid / nt, z1 = nz * (tid + 1) / nt;
    struct AxialCell {
      long index;      // grid index along the fibre axis
      bool centre_in;  // the voxel centre lies within the fibre's length
      float weight;    // share of the voxel's length covered by the fibre
    };
    std::vector<AxialCell> axial;
    for (std::size_t fi = 0; fi < f.size(); ++fi) {
      const double* p = &f.centre[3 * fi];
      const double L = f.length[fi], r = f.radius[fi];
      const double ha = g.spacing[a], hb = g.spacing[b], hc = g.spacing[c];
      // Along the axis: voxels with their centre inside (phase) or overlapping (fraction).
      const Span centres = centres_within(p[a] - L / 2, p[a] + L / 2, g.origin[a], ha);
      const Span overlaps = cells_overlapping(p[a] - L / 2, p[a] + L / 2, g.origin[a], ha);
      axial.clear();
      for (long i = overlaps.first; i <= overlaps.last; ++i) {
        const long wa = wrap_index(i, na, f.periodic[a]);
        if (wa < 0) continue;
        if (a == 2 && (wa < z0 || wa >= z1)) continue;  // another thread's z planes
        const double x0 = g.origin[a] + static_cast<double>(i) * ha;
        const double w = interval_overlap(p[a] - L / 2, p[a] + L / 2, x0, x0 + ha) / ha;
        axial.push_back({wa, i >= centres.first && i <= centres.last, static_cast<float>(w)});
      }
      // Across the axis: voxels overlapping the disk's bounding square.
      const Span bo = cells_overlapping(p[b] - r, p[b] + r, g.origin[b], hb);
      const Span co = cells_overlapping(p[c] - r, p[c] + r, g.origin[c], hc);
      for (long jb = bo.first; jb <= bo.last; ++jb) {
        const long wb = wrap_index(jb, nb, f.periodic[b]);
        if (wb < 0 || (b == 2 && (wb < z0 || wb >= z1))) continue;
        const double yb0 = g.origin[b] + static_cast<double>(jb) * hb;
        for (long jc = co.first; jc <= co.last; ++jc) {
          const long wc = wrap_index(jc, nc, f.periodic[c]);
          if (wc < 0 || (c == 2 && (wc < z0 || wc >= z1))) continue;
          const double yc0 = g.origin[c] + static_cast<double>(jc) * hc;
          const double db = yb0 + 0.5 * hb - p[b], dc = yc0 + 0.5 * hc - p[c];
          const bool centre_in = db * db + dc * dc <= r * r;
          const double area =
              s.composite ? disk_rectangle_area(r, yb0 - p[b], yb0 + hb - p[b], yc0 - p[c], yc0 + hc - p[c]) / (hb * hc)
                          : 0.0;
          if (!centre_in && area <= 0) continue;
          const std::size_t base = static_cast<std::size_t>(wb) * stride[b] + static_cast<std::size_t>(wc) * stride[c];
          for (const AxialCell& ac : axial) {
            const std::size_t v = base + static_cast<std::size_t>(ac.index) * stride[a];
            if (centre_in && ac.centre_in) g.phase[v] = 1;
            if (s.composite) g.fibre_fraction[v] += static_cast<float>(area) * ac.weight;
          }
        }
      }
    }
  }
  if (s.composite)
    for (auto& x : g.fibre_fraction) x = std::min(x, 1.0f);
  return g;
}

void write_grid(const std::string& path, const Grid& g, const GridFileInfo& info) {
  io::OutputFile out(path);
  io::File& file = out.file();
  io::write_header(file, "grid", {info.tool, info.command_line, info.config_yaml, ""});
  file.set_attribute("volume_fraction", g.phase_fraction());
  file.set_attribute("volume_fraction_exact", info.volume_fraction_exact);
  if (!g.fibre_fraction.empty()) file.set_attribute("volume_fraction_composite", g.fraction_mean());
  io::Group grid = file.create_group("grid");
  const io::Shape shape{g.cells[2], g.cells[1], g.cells[0]};
  grid.write("phase", g.phase, shape, "1");
  if (!g.fibre_fraction.empty()) grid.write("fibre_fraction", g.fibre_fraction, shape, "1");
  grid.set_attribute("spacing", std::vector<double>(g.spacing.begin(), g.spacing.end()));
  grid.set_attribute("origin", std::vector<double>(g.origin.begin(), g.origin.end()));
  grid.set_attribute("periodic", std::vector<double>{double(g.periodic[0]), double(g.periodic[1]), double(g.periodic[2])});
  out.commit();
  io::XdmfGrid x;
  x.cells_zyx = {g.cells[2], g.cells[1], g.cells[0]};
  x.origin_xyz = g.origin;
  x.spacing_xyz = g.spacing;
  x.arrays.push_back({"phase", "/grid/phase", "UChar", 1, 1, "Cell"});
  if (!g.fibre_fraction.empty()) x.arrays.push_back({"fibre_fraction", "/grid/fibre_fraction", "Float", 4, 1, "Cell"});
  io::write_xdmf(io::xdmf_companion(path), path, x);
}

namespace {
io::Shape phase_shape(const io::Group& grid, const std::string& path) {
  const auto info = grid.info("phase");
  if (info.shape.size() != 3)
    throw Error(ErrorContext{path, "/grid/phase", io::shape_text(info.shape), "[nz, ny, nx]"}, "not a 3-d grid");
  return info.shape;
}
}  // namespace

std::array<std::size_t, 3> grid_cells(const std::string& path) {
  io::File file = io::open_kind(path, "grid");
  const io::Shape shape = phase_shape(file.group("grid"), path);
  return {shape[2], shape[1], shape[0]};
}

namespace {
// The planes from z_first (all of them without `wanted`) of the grid file `path`.
Grid read_grid_from(const std::string& path, long z_first, std::optional<std::size_t> wanted) {
  io::File file = io::open_kind(path, "grid");
  io::Group grid = file.group("grid");
  const io::Shape shape = phase_shape(grid, path);
  const std::size_t planes = wanted.value_or(shape[0]);
  Grid g;
  g.cells = {shape[2], shape[1], shape[0]};
  if (planes > shape[0])
    throw Error(ErrorContext{path, "/grid/phase", std::to_string(planes) + " planes", "at most nz = " + std::to_string(shape[0])},
                "more planes asked for than the grid has");
  const long nz = static_cast<long>(shape[0]);
  g.z_first = static_cast<std::size_t>(((z_first % nz) + nz) % nz);
  // The planes as runs of consecutive ones (a halo wraps around the ends).
  auto read_planes = [&](const std::string& name, auto element) {
    using T = decltype(element);
    const std::string units = grid.units(name);
    if (units != "1") throw Error(ErrorContext{path, "/grid/" + name, units, "'1'"}, "wrong units");
    if (grid.info(name).shape != shape)
      throw Error(ErrorContext{path, "/grid/" + name, io::shape_text(grid.info(name).shape), io::shape_text(shape)},
                  "not the shape of /grid/phase");
    std::vector<T> out;
    out.reserve(planes * shape[1] * shape[2]);
    for (std::size_t done = 0; done < planes;) {
      const std::size_t z = (g.z_first + done) % shape[0];
      const std::size_t run = std::min(planes - done, shape[0] - z);
      const std::vector<T> part = grid.read_rows<T>(name, z, run);
      out.insert(out.end(), part.begin(), part.end());
      done += run;
    }
    return out;
  };
  g.phase = read_planes("phase", std::uint8_t{});
  for (auto p : g.phase)
    if (p > 1) throw Error(ErrorContext{path, "/grid/phase", std::to_string(p), "0 (matrix) or 1 (fibre)"}, "unknown phase");
  if (grid.exists("fibre_fraction")) {
    g.fibre_fraction = read_planes("fibre_fraction", float{});
    for (float x : g.fibre_fraction)
      if (!(x >= 0.0f && x <= 1.0f))
        throw Error(ErrorContext{path, "/grid/fibre_fraction", std::to_string(x), "[0, 1]"}, "not a volume fraction");
  }
  const auto spacing = grid.attribute_numbers("spacing");
  const auto origin = grid.attribute_numbers("origin");
  if (spacing.size() != 3 || origin.size() != 3)
    throw Error(ErrorContext{path, "/grid@spacing", "", "3 values"}, "spacing and origin need 3 values");
  for (int k = 0; k < 3; ++k) {
    g.spacing[k] = spacing[k];
    g.origin[k] = origin[k];
    if (!(spacing[k] > 0))
      throw Error(ErrorContext{path, "/grid@spacing", std::to_string(spacing[k]), "(0, inf) m"}, "spacing not positive");
  }
  if (grid.has_attribute("periodic")) {
    const auto per = grid.attribute_numbers("periodic");
    for (int k = 0; k < 3 && k < static_cast<int>(per.size()); ++k) g.periodic[k] = per[k] != 0;
  }
  return g;
}
}  // namespace

Grid read_grid(const std::string& path) { return read_grid_from(path, 0, std::nullopt); }

Grid read_grid_planes(const std::string& path, long z_first, std::size_t planes) {
  return read_grid_from(path, z_first, planes);
}

CostEstimate voxelise_cost(const Config& config, const InputSizes&) {
  const double n = cost_number(config, "voxels", 128);
  CostEstimate e;
  e.seconds = 3e-9 * n * n * n + 2e-8 * n * n * n;
  e.bytes = n * n * n * (config.has("composite") && config.string("composite") == "true" ? 5.0 : 1.0);
  return e;
}

}  // namespace sfrc::micro
