#include "sfrc/pack/phases.hpp"

#include <omp.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <numbers>
#include <sstream>

#include "sfrc/core/error.hpp"
#include "space.hpp"

namespace sfrc::pack {
namespace {

std::string box_text(const std::array<double, 3>& origin, const std::array<double, 3>& size) {
  std::ostringstream s;
  s.precision(6);
  s << "size " << size[0] << " x " << size[1] << " x " << size[2] << " m at (" << origin[0] << ", " << origin[1]
    << ", " << origin[2] << ")";
  return s.str();
}

// One fibre image: an aligned cylinder.
struct Cylinder {
  double c[3];
  double half_length, radius;
};

}  // namespace

micro::FibreSet map_fibres(const micro::FibreSet& f, const Box& box, const PhaseSettings& s, double* scale_out) {
  const double edge = std::max({box.size[0], box.size[1], box.size[2]});
  const double tol = s.tolerance * edge;
  double scale = 1.0;
  if (s.mapping == BoxMapping::same) {
    bool ok = true;
    for (int k = 0; k < 3; ++k)
      ok = ok && std::abs(f.box_size[k] - box.size[k]) <= tol && std::abs(f.box_origin[k] - box.origin[k]) <= tol;
    if (!ok)
      throw Error(ErrorContext{s.fibres_name, "/box", "fibres " + box_text(f.box_origin, f.box_size),
                               "the box of " + s.packing_name + ": " + box_text(box.origin, box.size) +
                                   " (or box_mapping: scale)"},
                  "the fibre box and the packing box differ");
  } else {
    scale = box.size[0] / f.box_size[0];
    bool ok = true;
    for (int k = 0; k < 3; ++k) ok = ok && std::abs(f.box_size[k] * scale - box.size[k]) <= tol;
    if (!ok)
      throw Error(ErrorContext{s.fibres_name, "/box/size", "fibres " + box_text(f.box_origin, f.box_size),
                               "a box of the same shape as " + s.packing_name + ": " + box_text(box.origin, box.size)},
                  "box_mapping scale needs boxes of the same shape (one scaling factor for every edge)");
  }
  micro::FibreSet out = f;
  for (int k = 0; k < 3; ++k) {
    out.box_origin[k] = box.origin[k];
    out.box_size[k] = box.size[k];
  }
  for (std::size_t i = 0; i < f.size(); ++i) {
    for (int k = 0; k < 3; ++k) out.centre[3 * i + k] = box.origin[k] + scale * (f.centre[3 * i + k] - f.box_origin[k]);
    out.length[i] = scale * f.length[i];
    out.radius[i] = scale * f.radius[i];
  }
  if (scale_out) *scale_out = scale;
  return out;
}

namespace {

// Every image of every fibre whose bounding box reaches the fibre box (images across periodic
// faces only).
std::vector<Cylinder> fibre_images(const micro::FibreSet& f) {
  const int a = f.axis;
  const auto& O = f.box_origin;
  const auto& B = f.box_size;
  std::vector<Cylinder> cyl;
  for (std::size_t i = 0; i < f.size(); ++i) {
    const double* c = &f.centre[3 * i];
    double ext[3];
    for (int k = 0; k < 3; ++k) ext[k] = k == a ? 0.5 * f.length[i] : f.radius[i];
    int lo[3], hi[3];
    for (int k = 0; k < 3; ++k) {
      lo[k] = hi[k] = 0;
      if (!f.periodic[k]) continue;
      lo[k] = static_cast<int>(std::floor((O[k] - (c[k] + ext[k])) / B[k])) - 1;
      hi[k] = static_cast<int>(std::ceil((O[k] + B[k] - (c[k] - ext[k])) / B[k])) + 1;
    }
    for (int sx = lo[0]; sx <= hi[0]; ++sx)
      for (int sy = lo[1]; sy <= hi[1]; ++sy)
        for (int sz = lo[2]; sz <= hi[2]; ++sz) {
          const int shift[3] = {sx, sy, sz};
          Cylinder y{{0, 0, 0}, 0.5 * f.length[i], f.radius[i]};
          bool reaches = true;
          for (int k = 0; k < 3; ++k) {
            y.c[k] = c[k] + shift[k] * B[k];
            reaches = reaches && y.c[k] + ext[k] >= O[k] && y.c[k] - ext[k] <= O[k] + B[k];
          }
          if (reaches) cyl.push_back(y);
        }
  }
  return cyl;
}

// The phase of each point and, in `holder` (when given), the index in `cyl` of the first image
// that holds it (-1 for matrix points). A cell list over the box holds every image reaching
// each cell.
std::vector<std::uint8_t> classify_points(const double* xyz, std::size_t n, const micro::FibreSet& f,
                                          const std::vector<Cylinder>& cyl, int threads,
                                          std::vector<std::int32_t>* holder) {
  threads = detail::thread_count(threads);
  std::vector<std::uint8_t> phase(n, 0);
  if (holder) holder->assign(n, -1);
  if (n == 0 || f.size() == 0) return phase;
  const int a = f.axis;
  const auto& O = f.box_origin;
  const auto& B = f.box_size;
  double r_max = 0, l_max = 0;
  for (std::size_t i = 0; i < f.size(); ++i) {
    r_max = std::max(r_max, f.radius[i]);
    l_max = std::max(l_max, f.length[i]);
  }
  // Cells: about a fibre diameter across the axis, a quarter fibre length along it.
  int nc[3];
  double h[3];
  std::size_t cells = 1;
  for (int k = 0; k < 3; ++k) {
    const double want = k == a ? std::max(0.25 * l_max, 2 * r_max) : 2 * r_max;
    nc[k] = std::clamp(static_cast<int>(B[k] / want), 1, 1024);
  }
  while (static_cast<double>(nc[0]) * nc[1] * nc[2] > 8e6) {  // at most 32 MiB of cell starts
    int& big = nc[0] >= nc[1] && nc[0] >= nc[2] ? nc[0] : nc[1] >= nc[2] ? nc[1] : nc[2];
    big = std::max(1, big / 2);
  }
  for (int k = 0; k < 3; ++k) {
    h[k] = B[k] / nc[k];
    cells *= static_cast<std::size_t>(nc[k]);
  }
  auto cell_coord = [&](double x, int k) {
    return std::clamp(static_cast<int>(std::floor((x - O[k]) / h[k])), 0, nc[k] - 1);
  };
  std::vector<std::uint32_t> start(cells + 1, 0), items;
  for (int pass = 0; pass < 2; ++pass) {
    std::vector<std::uint32_t> fill;
    if (pass == 1) {
      for (std::size_t c = 0; c < cells; ++c) start[c + 1] += start[c];
      items.resize(start[cells]);
      fill.assign(start.begin(), start.end() - 1);
    }
    for (std::size_t q = 0; q < cyl.size(); ++q) {
      int lo[3], hi[3];
      for (int k = 0; k < 3; ++k) {
        const double ext = k == a ? cyl[q].half_length : cyl[q].radius;
        lo[k] = cell_coord(cyl[q].c[k] - ext, k);
        hi[k] = cell_coord(cyl[q].c[k] + ext, k);
      }
      for (int z = lo[2]; z <= hi[2]; ++z)
        for (int y = lo[1]; y <= hi[1]; ++y)
          for (int x = lo[0]; x <= hi[0]; ++x) {
            const std::size_t cell = (static_cast<std::size_t>(z) * nc[1] + y) * nc[0] + x;
            if (pass == 0) ++start[cell + 1];
            else items[fill[cell]++] = static_cast<std::uint32_t>(q);
          }
    }
  }
  const int b = (a + 1) % 3, c = (a + 2) % 3;
#pragma omp parallel for schedule(static) num_threads(threads)
  for (long i = 0; i < static_cast<long>(n); ++i) {
    const double* p = &xyz[3 * static_cast<std::size_t>(i)];
    bool in_box = true;
    for (int k = 0; k < 3; ++k) in_box = in_box && p[k] >= O[k] - h[k] && p[k] <= O[k] + B[k] + h[k];
    if (!in_box) continue;  // no fibre image is listed out there
    const std::size_t cell =
        (static_cast<std::size_t>(cell_coord(p[2], 2)) * nc[1] + cell_coord(p[1], 1)) * nc[0] + cell_coord(p[0], 0);
    for (std::uint32_t s = start[cell]; s < start[cell + 1]; ++s) {
      const Cylinder& y = cyl[items[s]];
      const double db = p[b] - y.c[b], dc = p[c] - y.c[c];
      if (db * db + dc * dc <= y.radius * y.radius && std::abs(p[a] - y.c[a]) <= y.half_length) {
        phase[static_cast<std::size_t>(i)] = 1;
        if (holder) (*holder)[static_cast<std::size_t>(i)] = static_cast<std::int32_t>(items[s]);
        break;
      }
    }
  }
  return phase;
}

// The unit normal of the fibre surface at each interface bond (kind 2), pointing out of the fibre
// image `cyl[holder[g]]` that holds its glass particle g. With the bond's midpoint M (across
// periodic faces of the packing), t = M_a - c_a along the axis and r = M - c without its axial
// part: an end cap (sign(t) e_a) when M lies beyond the cap by more than it lies outside the
// mantle, |t| - h > |r| - R; otherwise radial, r / |r|.
std::vector<double> interface_normals(const Packing& p, const std::vector<std::uint8_t>& phase,
                                      const std::vector<std::uint8_t>& kind, const std::vector<Cylinder>& cyl,
                                      const std::vector<std::int32_t>& holder, int a) {
  const int b = (a + 1) % 3, c = (a + 2) % 3;
  const detail::Space space(p.box.size, p.box.periodic);
  std::vector<double> normal;
  for (std::size_t k = 0; k < kind.size(); ++k) {
    if (kind[k] != 2) continue;
    const std::uint32_t i = p.pairs[2 * k], j = p.pairs[2 * k + 1];
    const std::uint32_t g = phase[i] ? i : j, o = phase[i] ? j : i;
    const Cylinder& y = cyl[static_cast<std::size_t>(holder[g])];
    double d[3], m[3];
    for (int q = 0; q < 3; ++q) {
      d[q] = space.image(p.position[3 * o + q] - p.position[3 * g + q], q);
      m[q] = p.position[3 * g + q] + 0.5 * d[q];
    }
    const double t = m[a] - y.c[a], rb = m[b] - y.c[b], rc = m[c] - y.c[c];
    const double rr = std::hypot(rb, rc);
    double n[3] = {0, 0, 0};
    if (std::abs(t) > y.half_length && std::abs(t) - y.half_length > rr - y.radius) {
      n[a] = t > 0 ? 1.0 : -1.0;
    } else if (rr > 1e-12 * y.radius) {
      n[b] = rb / rr;
      n[c] = rc / rr;
    } else {  // midpoint on the axis: the bond's own radial direction, glass to matrix
      const double dr = std::hypot(d[b], d[c]);
      if (dr > 0) {
        n[b] = d[b] / dr;
        n[c] = d[c] / dr;
      } else {
        n[b] = 1.0;  // a bond along the axis inside the fibre's length: no direction is better
      }
    }
    normal.insert(normal.end(), n, n + 3);
  }
  return normal;
}

// The fibre surface inside the box: for each image whose axis lies inside the box across the
// axis (half-open along periodic directions, so that one image of each fibre counts), the
// mantle 2 pi R times the length of [c - h, c + h] within the box along the axis, plus pi R^2
// for each end cap strictly inside the box (farther than 1e-9 of the edge from its faces).
// Neglected: the clipping of the cross-section by the side faces (a fibre that sticks out
// sideways counts whole, one whose axis lies outside counts nothing).
double fibre_surface(const micro::FibreSet& f, const std::vector<Cylinder>& cyl) {
  const int a = f.axis;
  const auto& O = f.box_origin;
  const auto& B = f.box_size;
  const double lo = O[a], hi = O[a] + B[a], tol = 1e-9 * B[a];
  double area = 0;
  for (const Cylinder& y : cyl) {
    bool inside = true;
    for (int k = 0; k < 3; ++k)
      if (k != a) inside = inside && y.c[k] >= O[k] && (f.periodic[k] ? y.c[k] < O[k] + B[k] : y.c[k] <= O[k] + B[k]);
    if (!inside) continue;
    const double e0 = y.c[a] - y.half_length, e1 = y.c[a] + y.half_length;
    area += 2 * std::numbers::pi * y.radius * micro::interval_overlap(e0, e1, lo, hi);
    for (const double e : {e0, e1})
      if (e > lo + tol && e < hi - tol) area += std::numbers::pi * y.radius * y.radius;
  }
  return area;
}

}  // namespace

std::vector<std::uint8_t> point_phases(const double* xyz, std::size_t n, const micro::FibreSet& f, int threads) {
  return classify_points(xyz, n, f, fibre_images(f), threads, nullptr);
}

std::vector<std::uint8_t> bond_kinds(const std::vector<std::uint32_t>& pairs, const std::vector<std::uint8_t>& phase) {
  std::vector<std::uint8_t> kind(pairs.size() / 2);
  for (std::size_t k = 0; k < kind.size(); ++k) {
    const std::uint8_t x = phase[pairs[2 * k]], y = phase[pairs[2 * k + 1]];
    kind[k] = x != y ? 2 : x;
  }
  return kind;
}

Model assign_phases(const Packing& p, const micro::FibreSet& fibres, const PhaseSettings& s, PhaseReport* report) {
  PhaseReport rep;
  const micro::FibreSet f = map_fibres(fibres, p.box, s, &rep.scale);
  const auto t0 = std::chrono::steady_clock::now();
  Model m;
  m.packing = p;
  const std::vector<Cylinder> cyl = fibre_images(f);
  std::vector<std::int32_t> holder;
  m.phase = classify_points(p.position.data(), p.size(), f, cyl, s.threads, &holder);
  m.kind = bond_kinds(p.pairs, m.phase);
  m.interface_normal = interface_normals(p, m.phase, m.kind, cyl, holder, f.axis);
  m.interface_area = fibre_surface(f, cyl);
  rep.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  double v_glass = 0, v_all = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const double v = p.radius[i] * p.radius[i] * p.radius[i];
    v_all += v;
    if (m.phase[i]) {
      v_glass += v;
      ++rep.glass;
    }
  }
  rep.matrix = p.size() - rep.glass;
  for (auto k : m.kind) (k == 0 ? rep.bonds_matrix : k == 1 ? rep.bonds_fibre : rep.bonds_interface)++;
  rep.volume_fraction = v_all > 0 ? v_glass / v_all : 0.0;
  rep.number_fraction = p.size() ? static_cast<double>(rep.glass) / static_cast<double>(p.size()) : 0.0;
  rep.fibre_volume_fraction = f.volume_fraction();
  if (report) *report = rep;
  return m;
}

CostEstimate phases_cost(const Config&, const InputSizes& inputs) {
  return {0.2 + 2e-6 * inputs.particles, 120.0 * inputs.particles};
}

}  // namespace sfrc::pack
