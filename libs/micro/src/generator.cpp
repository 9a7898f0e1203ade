#include "sfrc/micro/generator.hpp"

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <numbers>
#include <numeric>
#include <sstream>

#include "sfrc/core/elasticity.hpp"
#include "sfrc/core/error.hpp"
#include "sfrc/core/log.hpp"
#include "sfrc/core/progress.hpp"
#include "sfrc/core/rng.hpp"
#include "sfrc/io/h5.hpp"

namespace sfrc::micro {

// ---- length distributions ------------------------------------------------------------------

double LengthDistribution::mean() const {
  switch (kind) {
    case Kind::constant: return values.at(0);
    case Kind::table: {
      double s = 0, w = 0;
      for (std::size_t i = 0; i < values.size(); ++i) {
        s += values[i] * weights[i];
        w += weights[i];
      }
      return s / w;
    }
    case Kind::histogram: {
      double s = 0, w = 0;
      for (std::size_t i = 0; i < weights.size(); ++i) {
        s += 0.5 * (values[i] + values[i + 1]) * weights[i];
        w += weights[i];
      }
      return s / w;
    }
  }
  return 0;
}

double LengthDistribution::max() const { return *std::max_element(values.begin(), values.end()); }

double LengthDistribution::sample(Rng& rng) const {
  if (kind == Kind::constant) return values[0];
  const double total = std::accumulate(weights.begin(), weights.end(), 0.0);
  double u = rng.uniform() * total;
  std::size_t i = 0;
  while (i + 1 < weights.size() && u >= weights[i]) u -= weights[i++];
  if (kind == Kind::table) return values[i];
  return rng.uniform(values[i], values[i + 1]);
}

// ---- settings --------------------------------------------------------------------------------

namespace {
constexpr double kHexagonalLimit = 0.9068996821171089;  // pi / (2 sqrt 3): densest aligned cylinders

std::array<double, 3> read_vector3(const Config& c, const std::string& key) {
  const auto v = c.quantities(key, dim::length, Range::any());
  if (v.size() != 3) c.fail(key, "expected three lengths [x, y, z]");
  return {v[0], v[1], v[2]};
}
}  // namespace

namespace {

// One fibre along `axis`, centred in a box of its own (not periodic).
GeneratorSettings read_single_settings(const Config& c) {
  GeneratorSettings s;
  s.layout = GeneratorSettings::Layout::single;
  for (const char* key : {"shape_factor", "length_distribution", "volume_fraction", "scale_ratio", "min_gap", "seed",
                          "rsa_attempts", "relaxation_sweeps", "subvolume"})
    if (c.has(key))
      c.fail(key, std::string("'") + key + "' means nothing for layout: single (one fibre centred in box_size)",
             "box_size, fibre_diameter, fibre_length, axis (or layout: random)");
  const auto box = c.quantities("box_size", dim::length, Range::positive());
  if (box.size() != 3) c.fail("box_size", "expected three lengths [x, y, z]");
  s.box_size = {box[0], box[1], box[2]};
  s.axis = axis_index(c.choice("axis", "x", {"x", "y", "z"}));
  const int a = s.axis, b = (a + 1) % 3, cc = (a + 2) % 3;
  s.fibre_diameter = c.quantity("fibre_diameter", "10 um", dim::length, Range::positive());
  const double section = std::min(s.box_size[b], s.box_size[cc]);
  if (!(s.fibre_diameter < section)) {
    std::ostringstream m;
    m << "the fibre is not thinner than the box's cross-section (" << section << " m, the smaller of the edges across "
      << "the axis)";
    c.fail("fibre_diameter", m.str(), Range::open(0, section).text("m"));
  }
  const double length = c.has("fibre_length")
                            ? c.quantity("fibre_length", dim::length, Range::open_closed(0, s.box_size[a]))
                            : s.box_size[a];
  s.lengths.values = {length};
  s.volume_fraction = std::numbers::pi / 4 * s.fibre_diameter * s.fibre_diameter * length /
                      (s.box_size[0] * s.box_size[1] * s.box_size[2]);
  return s;
}

}  // namespace

GeneratorSettings read_generator_settings(const Config& c) {
  // Read only when given: configurations of random sets stay as they were (no default written).
  if (c.has("layout") && c.choice("layout", {"random", "single"}) == "single") return read_single_settings(c);
  if (c.has("box_size"))
    c.fail("box_size", "only for layout: single (the box of a random set is scale_ratio x the mean fibre length)",
           "layout: single");
  GeneratorSettings s;
  s.fibre_diameter = c.quantity("fibre_diameter", "10 um", dim::length, Range::positive());
  const int given = c.has("shape_factor") + c.has("fibre_length") + c.has("length_distribution");
  if (given > 1) c.fail("shape_factor", "give only one of shape_factor, fibre_length, length_distribution");
  if (c.has("length_distribution")) {
    const Config d = c.section("length_distribution");
    if (d.has("lengths")) {
      s.lengths.kind = LengthDistribution::Kind::table;
      s.lengths.values = d.quantities("lengths", dim::length, Range::positive());
      s.lengths.weights = d.quantities("weights", dim::none, Range::non_negative());
      if (s.lengths.weights.size() != s.lengths.values.size())
        d.fail("weights", "needs one weight per length (" + std::to_string(s.lengths.values.size()) + ")");
    } else {
      s.lengths.kind = LengthDistribution::Kind::histogram;
      s.lengths.values = d.quantities("bin_edges", dim::length, Range::positive());
      s.lengths.weights = d.quantities("counts", dim::none, Range::non_negative());
      if (s.lengths.values.size() < 2 || s.lengths.weights.size() + 1 != s.lengths.values.size())
        d.fail("counts", "needs one count per bin (bin_edges has one more entry than counts)");
      for (std::size_t i = 1; i < s.lengths.values.size(); ++i)
        if (!(s.lengths.values[i] > s.lengths.values[i - 1])) d.fail("bin_edges", "must increase");
    }
    if (std::accumulate(s.lengths.weights.begin(), s.lengths.weights.end(), 0.0) <= 0)
      d.fail(d.has("weights") ? "weights" : "counts", "all weights are zero");
  } else if (c.has("fibre_length")) {
    s.lengths.values = {c.quantity("fibre_length", dim::length, Range::positive())};
  } else {
    s.lengths.values = {c.number("shape_factor", 18.0, Range::positive()) * s.fibre_diameter};
  }
  s.volume_fraction = c.number("volume_fraction", 0.157, Range::closed_open(0.0, kHexagonalLimit));
  s.scale_ratio = c.number("scale_ratio", 1.5, Range::positive());
  s.axis = axis_index(c.choice("axis", "x", {"x", "y", "z"}));
  s.min_gap = c.quantity("min_gap", "0 m", dim::length, Range::non_negative());
  s.seed = static_cast<std::uint64_t>(c.integer("seed", 1, Range::closed(0, static_cast<double>(io::kLargestSeed))));
  s.rsa_attempts = static_cast<int>(c.integer("rsa_attempts", 1000, Range::closed(1, 1e9)));
  s.relaxation_sweeps = static_cast<int>(c.integer("relaxation_sweeps", 4000, Range::closed(0, 1e9)));
  if (const auto sub = c.optional_section("subvolume")) {
    s.subvolume_origin = read_vector3(*sub, "origin");
    s.subvolume_size = read_vector3(*sub, "size");
    for (int k = 0; k < 3; ++k)
      if (!((*s.subvolume_size)[k] > 0)) sub->fail("size", "every edge must be positive", "(0, box edge]");
  }
  // The box must hold the longest fibre without it touching its own periodic image.
  const double box = s.scale_ratio * s.lengths.mean();
  if (s.lengths.max() + s.min_gap > box * (1 + 1e-12)) {
    std::ostringstream m;
    m << "the box edge (scale_ratio x mean length = " << box * 1e6 << " um) is shorter than the longest fibre ("
      << s.lengths.max() * 1e6 << " um) plus min_gap: a fibre would overlap its own periodic image";
    c.fail("scale_ratio", m.str(),
           "[" + std::to_string((s.lengths.max() + s.min_gap) / s.lengths.mean()) + ", inf)");
  }
  if (box < 2 * (s.fibre_diameter + s.min_gap))
    c.fail("scale_ratio", "the box is narrower than two fibre diameters");
  // The box volume and a fibre's must be numbers (not 0 or infinite in double precision), and the
  // fibres the box holds at the target fraction must fit this machine's memory (~200 B each with
  // the packing's cell lists) before anything is allocated.
  const double box_volume = box * box * box;
  const double fibre_volume = std::numbers::pi / 4 * s.fibre_diameter * s.fibre_diameter * s.lengths.mean();
  if (!(std::isfinite(box_volume) && box_volume > 0 && std::isfinite(fibre_volume) && fibre_volume > 0))
    c.fail("fibre_diameter", "the box or a fibre has no volume in double precision at this size", "(1e-90, 1e90) m");
  const double fibres = s.volume_fraction * box_volume / fibre_volume;
  constexpr double kBytesPerFibre = 200;
  const double memory = static_cast<double>(sysconf(_SC_PHYS_PAGES)) * static_cast<double>(sysconf(_SC_PAGE_SIZE));
  if (fibres * kBytesPerFibre > 0.5 * memory) {
    std::ostringstream m;
    m << "about " << fibres << " fibres (volume_fraction x box / fibre volume, box = (scale_ratio x length)^3) need "
      << fibres * kBytesPerFibre / 1e9 << " GB, more than half of this machine's " << memory / 1e9 << " GB";
    c.fail(c.has("shape_factor") ? "shape_factor" : "scale_ratio", m.str(),
           "at most " + std::to_string(static_cast<long long>(0.5 * memory / kBytesPerFibre)) + " fibres");
  }
  return s;
}

// ---- the packing engine ----------------------------------------------------------------------

namespace {

// Aligned cylinders in a periodic box with a cell list (linked cells: head/next arrays).
class AlignedPacking {
 public:
  AlignedPacking(const std::array<double, 3>& box, int axis, double gap, double r_max, double l_max)
      : box_(box), axis_(axis), b_((axis + 1) % 3), c_((axis + 2) % 3), gap_(gap) {
    for (int k = 0; k < 3; ++k) {
      const double reach = k == axis ? l_max + gap : 2 * r_max + gap;
      cells_[k] = std::max(1, static_cast<int>(std::floor(box[k] / reach)));
      cell_size_[k] = box[k] / cells_[k];
    }
    head_.assign(static_cast<std::size_t>(cells_[0]) * cells_[1] * cells_[2], -1);
  }

  std::vector<double> x;  // [n][3]
  std::vector<double> L, r;

  std::size_t size() const { return L.size(); }
  void push(const std::array<double, 3>& p, double len, double rad) {
    x.insert(x.end(), p.begin(), p.end());
    L.push_back(len);
    r.push_back(rad);
    next_.push_back(-1);
  }
  void pop() {
    x.resize(x.size() - 3);
    L.pop_back();
    r.pop_back();
    next_.pop_back();
  }

  double wrap(double v, int k) const {
    v = std::fmod(v, box_[k]);
    return v < 0 ? v + box_[k] : v;
  }
  double min_image(double d, int k) const { return d - box_[k] * std::round(d / box_[k]); }

  void clear_cells() { std::fill(head_.begin(), head_.end(), -1); }
  void insert(std::size_t i) {
    const std::size_t cell = cell_of(&x[3 * i]);
    next_[i] = head_[cell];
    head_[cell] = static_cast<int>(i);
  }
  void rebuild(std::size_t count) {
    clear_cells();
    for (std::size_t i = 0; i < count; ++i) insert(i);
  }

  // Calls f(j) for every fibre in the cells around p (each cell once).
  template <class F>
  void for_neighbours(const double* p, F&& f) const {
    int idx[3][3], count[3];
    for (int k = 0; k < 3; ++k) {
      const int c = std::min(cells_[k] - 1, static_cast<int>(p[k] / cell_size_[k]));
      count[k] = 0;
      for (int d = -1; d <= 1; ++d) {
        const int v = ((c + d) % cells_[k] + cells_[k]) % cells_[k];
        bool seen = false;
        for (int m = 0; m < count[k]; ++m) seen |= idx[k][m] == v;
        if (!seen) idx[k][count[k]++] = v;
      }
    }
    for (int a = 0; a < count[0]; ++a)
      for (int b = 0; b < count[1]; ++b)
        for (int c = 0; c < count[2]; ++c) {
          const std::size_t cell = (static_cast<std::size_t>(idx[2][c]) * cells_[1] + idx[1][b]) * cells_[0] + idx[0][a];
          for (int j = head_[cell]; j >= 0; j = next_[j]) f(static_cast<std::size_t>(j));
        }
  }

  struct Contact {
    double distance;  // surface distance over periodic images (negative: overlap)
    double transverse_push;  // transverse separation still needed to reach the gap
    double tb, tc;           // transverse offset p - q (minimum image)
  };

  Contact contact(const double* p, double Lp, double rp, std::size_t j) const {
    const double* q = &x[3 * j];
    Contact ct{};
    ct.tb = min_image(p[b_] - q[b_], b_);
    ct.tc = min_image(p[c_] - q[c_], c_);
    const double t = std::hypot(ct.tb, ct.tc) - (rp + r[j]);
    const double half = 0.5 * (Lp + L[j]);
    const double d0 = min_image(p[axis_] - q[axis_], axis_);
    const int K = 1 + static_cast<int>(std::ceil((half + gap_) / box_[axis_]));
    double best = std::numeric_limits<double>::infinity(), best_a = 0;
    for (int k = -K; k <= K; ++k) {
      const double d = d0 + k * box_[axis_];
      const double a = std::abs(d) - half;
      const double dist = aligned_cylinder_distance(a, t);
      if (dist < best) {
        best = dist;
        best_a = a;
      }
    }
    ct.distance = best;
    // The transverse gap that makes the distance equal to `gap`, the axial gap held.
    const double transverse_target = best_a > 0 ? std::sqrt(std::max(0.0, gap_ * gap_ - best_a * best_a)) : gap_;
    ct.transverse_push = transverse_target - t;
    return ct;
  }

  bool overlaps_any(const double* p, double Lp, double rp, std::size_t skip) const {
    bool hit = false;
    for_neighbours(p, [&](std::size_t j) {
      if (!hit && j != skip && contact(p, Lp, rp, j).distance < gap_) hit = true;
    });
    return hit;
  }

  double gap() const { return gap_; }
  int axis() const { return axis_; }
  int b() const { return b_; }
  int c() const { return c_; }
  const std::array<double, 3>& box() const { return box_; }

 private:
  std::size_t cell_of(const double* p) const {
    std::size_t cell = 0;
    for (int k = 2; k >= 0; --k) {
      const int ck = std::min(cells_[k] - 1, std::max(0, static_cast<int>(p[k] / cell_size_[k])));
      cell = cell * cells_[k] + ck;
    }
    return cell;
  }
  std::array<double, 3> box_;
  int axis_, b_, c_;
  double gap_;
  int cells_[3];
  double cell_size_[3];
  std::vector<int> head_, next_;
};

// One Gauss-Seidel sweep of overlap removal over the active fibres of [0, count): every
// overlapping pair is pushed apart across the fibre axis at once (pushes along the axis make
// crowded columns oscillate). Fibres that moved are active in the next sweep; a sweep that
// finds no overlap proves the whole set free of overlaps, since only moved fibres can have
// acquired one. Returns the overlapping pairs found.
std::size_t relaxation_sweep(AlignedPacking& pk, std::size_t count, std::vector<char>& active,
                             std::vector<char>& next_active, Rng& rng, double margin) {
  pk.rebuild(count);
  std::fill(next_active.begin(), next_active.begin() + count, 0);
  std::size_t overlapping = 0;
  const int b = pk.b(), c = pk.c();
  for (std::size_t i = 0; i < count; ++i) {
    if (!active[i]) continue;
    double* p = &pk.x[3 * i];
    pk.for_neighbours(p, [&](std::size_t j) {
      if (j == i || j >= count) return;
      const auto ct = pk.contact(p, pk.L[i], pk.r[i], j);
      if (ct.distance >= pk.gap()) return;
      ++overlapping;
      next_active[i] = next_active[j] = 1;
      double* q = &pk.x[3 * j];
      double rho = std::hypot(ct.tb, ct.tc), ub = ct.tb, uc = ct.tc;
      if (rho < 1e-12 * pk.r[i]) {  // coincident axes: any direction
        const double phi = rng.uniform(0, 2 * M_PI);
        ub = std::cos(phi);
        uc = std::sin(phi);
        rho = 1;
      }
      const double h = 0.5 * (ct.transverse_push + margin) / rho;
      p[b] = pk.wrap(p[b] + h * ub, b);
      p[c] = pk.wrap(p[c] + h * uc, c);
      q[b] = pk.wrap(q[b] - h * ub, b);
      q[c] = pk.wrap(q[c] - h * uc, c);
    });
  }
  std::swap(active, next_active);
  return overlapping;
}

std::array<double, 3> random_point(Rng& rng, const std::array<double, 3>& box) {
  return {rng.uniform(0, box[0]), rng.uniform(0, box[1]), rng.uniform(0, box[2])};
}

}  // namespace

FibreSet generate_fibres(const GeneratorSettings& s, GeneratorReport* report) {
  const auto start = std::chrono::steady_clock::now();
  if (s.layout == GeneratorSettings::Layout::single) {
    FibreSet f;
    f.box_size = s.box_size;
    f.periodic = {false, false, false};
    f.axis = s.axis;
    f.seed = 0;
    f.add({0.5 * s.box_size[0], 0.5 * s.box_size[1], 0.5 * s.box_size[2]}, s.lengths.values.at(0), 0.5 * s.fibre_diameter);
    f.volume_fraction_target = f.volume_fraction();
    if (report) {
      *report = {};
      report->fibres = 1;
      report->seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    }
    return f;
  }
  Rng rng(s.seed);
  const double r = 0.5 * s.fibre_diameter;
  const double edge = s.scale_ratio * s.lengths.mean();
  const std::array<double, 3> box{edge, edge, edge};
  const double target_volume = s.volume_fraction * edge * edge * edge;

  // Lengths until the target volume is reached; the last one is cut to meet it exactly.
  std::vector<double> lengths;
  double volume = 0;
  const double area = M_PI * r * r;
  while (volume < target_volume * (1 - 1e-15)) {
    double len = s.lengths.sample(rng);
    if (volume + area * len > target_volume) len = (target_volume - volume) / area;
    lengths.push_back(len);
    volume += area * len;
  }
  std::stable_sort(lengths.begin(), lengths.end(), std::greater<>());  // long fibres first

  AlignedPacking pk(box, s.axis, s.min_gap, r, s.lengths.max());
  GeneratorReport rep;
  rep.fibres = lengths.size();
  Progress progress("placing fibres", static_cast<double>(lengths.size()));
  const double margin = 1e-9 * edge;

  // 1. Random sequential addition.
  std::size_t placed = 0;
  for (; placed < lengths.size(); ++placed) {
    bool ok = false;
    for (int attempt = 0; attempt < s.rsa_attempts && !ok; ++attempt) {
      const auto p = random_point(rng, box);
      if (!pk.overlaps_any(p.data(), lengths[placed], r, std::numeric_limits<std::size_t>::max())) {
        pk.push(p, lengths[placed], r);
        pk.insert(placed);
        ok = true;
      }
    }
    if (!ok) break;
    progress.update(static_cast<double>(placed + 1));
  }
  rep.placed_by_rsa = placed;

  // 2. Past jamming: add the rest in batches at their least-overlapping trial position and relax.
  if (placed < lengths.size()) {
    rep.rsa_jamming_fraction = [&] {
      double v = 0;
      for (std::size_t i = 0; i < placed; ++i) v += area * lengths[i];
      return v / (edge * edge * edge);
    }();
    spdlog::debug("random sequential addition jammed at Vf = {:.4f} ({} fibres); relaxing the remaining {}",
                  rep.rsa_jamming_fraction, placed, lengths.size() - placed);
    const std::size_t batch = std::max<std::size_t>(1, lengths.size() / 50);
    double relaxed_volume = rep.rsa_jamming_fraction;
    while (placed < lengths.size()) {
      const std::size_t end = std::min(lengths.size(), placed + batch);
      for (std::size_t i = placed; i < end; ++i) {
        pk.rebuild(i);
        std::array<double, 3> best{};
        double best_overlap = std::numeric_limits<double>::infinity();
        for (int trial = 0; trial < 32; ++trial) {
          const auto p = random_point(rng, box);
          double overlap = 0;
          pk.for_neighbours(p.data(), [&](std::size_t j) {
            const double d = pk.contact(p.data(), lengths[i], r, j).distance;
            if (d < s.min_gap) overlap += s.min_gap - d;
          });
          if (overlap < best_overlap) {
            best_overlap = overlap;
            best = p;
          }
        }
        pk.push(best, lengths[i], r);
      }
      std::vector<char> active(end, 0), next_active(end, 0);
      std::fill(active.begin() + static_cast<long>(placed), active.end(), 1);
      int sweep = 0;
      std::size_t overlapping = 1;
      for (; sweep < s.relaxation_sweeps && overlapping > 0; ++sweep)
        overlapping = relaxation_sweep(pk, end, active, next_active, rng, margin);
      rep.relaxation_sweeps += sweep;
      if (overlapping > 0) {
        std::ostringstream m;
        m << "cannot reach the fibre volume fraction: random sequential addition jammed at "
          << rep.rsa_jamming_fraction << " and relaxation reached " << relaxed_volume << " (" << placed
          << " of " << lengths.size() << " fibres) before " << s.relaxation_sweeps
          << " sweeps left overlaps; lower volume_fraction or raise relaxation_sweeps";
        throw Error(ErrorContext{"", "volume_fraction", std::to_string(s.volume_fraction),
                                 "[0, " + std::to_string(relaxed_volume) + "] with these settings"},
                    m.str());
      }
      placed = end;
      double v = 0;
      for (std::size_t i = 0; i < placed; ++i) v += area * lengths[i];
      relaxed_volume = v / (edge * edge * edge);
      progress.update(static_cast<double>(placed));
    }
    rep.placed_by_relaxation = lengths.size() - rep.placed_by_rsa;
  }
  progress.finish();

  FibreSet f;
  f.box_size = box;
  f.axis = s.axis;
  f.volume_fraction_target = s.volume_fraction;
  f.seed = s.seed;
  for (std::size_t i = 0; i < pk.size(); ++i) f.add({pk.x[3 * i], pk.x[3 * i + 1], pk.x[3 * i + 2]}, pk.L[i], pk.r[i]);
  rep.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (report) *report = rep;
  if (s.subvolume_origin) return cut_subvolume(f, *s.subvolume_origin, *s.subvolume_size);
  return f;
}

FibreSet cut_subvolume(const FibreSet& in, const std::array<double, 3>& origin, const std::array<double, 3>& size) {
  FibreSet out;
  out.box_origin = origin;
  out.box_size = size;
  out.periodic = {false, false, false};
  out.axis = in.axis;
  out.volume_fraction_target = in.volume_fraction_target;
  out.seed = in.seed;
  const int a = in.axis, b = (a + 1) % 3, c = (a + 2) % 3;
  for (int k = 0; k < 3; ++k)
    if (size[k] > in.box_size[k] * (1 + 1e-12))
      throw Error(ErrorContext{"", "subvolume.size", std::to_string(size[k]),
                               "(0, " + std::to_string(in.box_size[k]) + "] m"},
                  "the sub-volume is larger than the periodic box");
  for (std::size_t i = 0; i < in.size(); ++i) {
    const double* p = &in.centre[3 * i];
    const double L = in.length[i], rad = in.radius[i];
    // Images of the fibre that can touch the sub-volume.
    for (int sa = -2; sa <= 2; ++sa)
      for (int sb = -1; sb <= 1; ++sb)
        for (int sc = -1; sc <= 1; ++sc) {
          std::array<double, 3> q{p[0], p[1], p[2]};
          q[a] += sa * in.box_size[a];
          q[b] += sb * in.box_size[b];
          q[c] += sc * in.box_size[c];
          const double lo = std::max(q[a] - L / 2, origin[a]), hi = std::min(q[a] + L / 2, origin[a] + size[a]);
          if (hi <= lo) continue;
          // The disk must reach into the rectangle: far from it, disk_rectangle_area's four
          // quadrants cancel only to rounding (~1e-27 m^2), which would keep the image.
          const double gb = std::max({origin[b] - q[b], q[b] - origin[b] - size[b], 0.0});
          const double gc = std::max({origin[c] - q[c], q[c] - origin[c] - size[c], 0.0});
          if (gb * gb + gc * gc >= rad * rad) continue;
          const double area = disk_rectangle_area(rad, origin[b] - q[b], origin[b] + size[b] - q[b], origin[c] - q[c],
                                                  origin[c] + size[c] - q[c]);
          if (area <= 0) continue;
          q[a] = 0.5 * (lo + hi);
          out.add(q, hi - lo, rad);
        }
  }
  return out;
}

double minimum_surface_distance(const FibreSet& f) {
  double best = std::numeric_limits<double>::infinity();
  const int a = f.axis, b = (a + 1) % 3, c = (a + 2) % 3;
  auto image = [&](double d, int k) { return f.periodic[k] ? d - f.box_size[k] * std::round(d / f.box_size[k]) : d; };
  for (std::size_t i = 0; i < f.size(); ++i)
    for (std::size_t j = i + 1; j < f.size(); ++j) {
      const double* p = &f.centre[3 * i];
      const double* q = &f.centre[3 * j];
      const double t = std::hypot(image(p[b] - q[b], b), image(p[c] - q[c], c)) - f.radius[i] - f.radius[j];
      const double d0 = image(p[a] - q[a], a);
      const int K = f.periodic[a] ? 3 : 0;
      for (int k = -K; k <= K; ++k) {
        const double ax = std::abs(d0 + k * f.box_size[a]) - 0.5 * (f.length[i] + f.length[j]);
        best = std::min(best, aligned_cylinder_distance(ax, t));
      }
    }
  return best;
}

CostEstimate fibres_cost(const Config&, const InputSizes&) {
  return {0.1, 1e7};
}

}  // namespace sfrc::micro
