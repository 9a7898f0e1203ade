#include "sfrc/dem/model/build.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <numeric>

#include "sfrc/core/error.hpp"
#include "sfrc/geom/spatial_order.hpp"
#include "sfrc/io/schema.hpp"
#include "sfrc/pack/packing_file.hpp"

namespace sfrc::dem {

Specimen read_specimen(const std::string& path) {
  const std::string kind = io::file_kind(path);
  Specimen s;
  s.source = path;
  pack::Packing p;
  if (kind == "model") {
    pack::Model m = pack::read_model(path);
    p = std::move(m.packing);
    s.phase = std::move(m.phase);
    s.kind = std::move(m.kind);
    s.interface_normal = std::move(m.interface_normal);
    s.interface_area = m.interface_area;
    s.has_phases = true;
  } else if (kind == "packing") {
    p = pack::read_packing(path);
    s.phase.assign(p.size(), 0);
    s.kind.assign(p.bonds(), 0);
  } else {
    throw Error(ErrorContext{path, "@kind", kind, "packing or model"}, "wrong kind of input file: the specimen is a "
                                                                        "'packing' (sfrc-pack) or 'model' (sfrc-phases) file");
  }
  s.box.origin = p.box.origin;
  s.box.size = p.box.size;
  s.box.periodic = p.box.periodic;
  s.box.compacity = p.compacity();
  s.position = std::move(p.position);
  s.radius = std::move(p.radius);
  s.pairs = std::move(p.pairs);
  return s;
}

namespace {
// The particles of the largest bonded cluster (union-find over the bonds that are kept).
std::vector<std::uint8_t> largest_cluster(std::size_t n, const std::vector<std::uint32_t>& pairs,
                                          const std::vector<std::uint8_t>& keep_bond, std::size_t* clusters) {
  std::vector<std::uint32_t> parent(n);
  std::iota(parent.begin(), parent.end(), 0u);
  auto find = [&](std::uint32_t x) {
    while (parent[x] != x) x = parent[x] = parent[parent[x]];
    return x;
  };
  for (std::size_t b = 0; b < keep_bond.size(); ++b)
    if (keep_bond[b]) {
      const std::uint32_t a = find(pairs[2 * b]), c = find(pairs[2 * b + 1]);
      if (a != c) parent[std::max(a, c)] = std::min(a, c);
    }
  std::vector<std::size_t> size(n, 0);
  for (std::size_t i = 0; i < n; ++i) ++size[find(static_cast<std::uint32_t>(i))];
  std::size_t best = 0;
  for (std::size_t i = 0; i < n; ++i)
    if (size[i] > size[best]) best = i;
  *clusters = 0;
  for (std::size_t i = 0; i < n; ++i)
    if (size[i] > 0 && i != best) ++*clusters;
  std::vector<std::uint8_t> in(n, 0);
  for (std::size_t i = 0; i < n; ++i) in[i] = find(static_cast<std::uint32_t>(i)) == best;
  return in;
}
}  // namespace

Model build_model(const Specimen& sp, const std::vector<BeamLaw>& laws, const std::array<double, 2>& densities,
                  const BuildOptions& o, BuildReport* report) {
  const std::size_t n_in = sp.radius.size();
  BuildReport r;
  // Bonds across a periodic face, then the particles outside the largest cluster.
  const std::size_t nb = sp.pairs.size() / 2;
  std::vector<std::uint8_t> keep_bond(nb, 1);
  for (std::size_t b = 0; b < nb; ++b) {
    const std::uint32_t a = sp.pairs[2 * b], c = sp.pairs[2 * b + 1];
    for (int d = 0; d < 3; ++d)
      if (sp.box.periodic[d] && std::fabs(sp.position[3 * c + d] - sp.position[3 * a + d]) > 0.5 * sp.box.size[d])
        keep_bond[b] = 0;
    r.dropped_periodic += keep_bond[b] == 0;
  }
  const std::vector<std::uint8_t> keep = n_in > 1 ? largest_cluster(n_in, sp.pairs, keep_bond, &r.dropped_clusters)
                                                  : std::vector<std::uint8_t>(n_in, 1);
  std::vector<std::uint32_t> kept;  // input index of each kept particle
  std::vector<std::int64_t> new_index(n_in, -1);
  for (std::size_t i = 0; i < n_in; ++i)
    if (keep[i]) {
      new_index[i] = static_cast<std::int64_t>(kept.size());
      kept.push_back(static_cast<std::uint32_t>(i));
    }
  const std::size_t n = kept.size();
  r.dropped_particles = n_in - n;
  r.particles = n;
  r.compacity = sp.box.compacity;
  r.density_scale = o.mass_from_compacity && sp.box.compacity > 0 ? 1.0 / sp.box.compacity : 1.0;
  Model m;
  Particles& p = m.particles;
  p.resize(n);
  for (std::size_t k = 0; k < n; ++k) {
    const std::size_t i = kept[k];
    const double R = sp.radius[i];
    const double rho = densities[sp.phase[i] ? 1 : 0] > 0 ? densities[sp.phase[i] ? 1 : 0] : 1.0;
    const double mass = rho * r.density_scale * 4.0 / 3.0 * std::numbers::pi * R * R * R;
    for (int d = 0; d < 3; ++d) p.x[3 * k + d] = p.x0[3 * k + d] = sp.position[3 * i + d];
    p.radius[k] = R;
    p.mass[k] = mass;
    p.inertia[k] = 0.4 * mass * R * R;
    p.phase[k] = sp.phase[i];
    p.id[k] = static_cast<std::uint32_t>(i);
  }
  std::vector<std::uint32_t> rank(n);  // kept index -> solver index
  std::iota(rank.begin(), rank.end(), 0u);
  if (o.sort && n > 1) {
    const std::vector<std::uint32_t> order = geom::hilbert_order(p.x.data(), n);
    p.permute(order);
    for (std::size_t k = 0; k < n; ++k) rank[order[k]] = static_cast<std::uint32_t>(k);
  }
  // Bonds: drop those across a periodic face, renumber, order (i < j), sort by (i, j).
  struct B {
    std::uint32_t i, j;
    std::uint8_t kind;
    std::uint32_t source;  // index in the specimen
  };
  std::vector<B> bonds;
  bonds.reserve(nb);
  for (std::size_t b = 0; b < nb; ++b) {
    const std::uint32_t a = sp.pairs[2 * b], c = sp.pairs[2 * b + 1];
    if (!keep_bond[b] || !keep[a]) continue;
    std::uint32_t i = rank[new_index[a]], j = rank[new_index[c]];
    if (i > j) std::swap(i, j);
    bonds.push_back({i, j, sp.kind.empty() ? std::uint8_t{0} : sp.kind[b], static_cast<std::uint32_t>(b)});
  }
  std::sort(bonds.begin(), bonds.end(), [](const B& x, const B& y) { return x.i != y.i ? x.i < y.i : x.j < y.j; });
  // Bonds per particle, of all and of those a predicate picks.
  auto bonds_per_particle = [&](auto&& picked) {
    std::vector<std::uint32_t> count(n, 0);
    for (const B& b : bonds)
      if (picked(b)) {
        ++count[b.i];
        ++count[b.j];
      }
    return count;
  };
  const std::vector<std::uint32_t> all =
      o.split_axis >= 0 || o.split_kind >= 0 ? bonds_per_particle([](const B&) { return true; }) : std::vector<std::uint32_t>{};
  // Side of the split plane per particle; a particle all of whose bonds would cross the plane
  // (it sits on it) joins the other side, or it would hang on interface links only.
  std::vector<std::uint8_t> below(n, 0);
  if (o.split_axis >= 0) {
    for (std::size_t k = 0; k < n; ++k) below[k] = p.x[3 * k + o.split_axis] < o.split_at;
    const auto same = bonds_per_particle([&](const B& b) { return below[b.i] == below[b.j]; });
    for (std::size_t k = 0; k < n; ++k)
      if (all[k] > 0 && same[k] == 0) below[k] = !below[k];
  }
  // A particle all of whose bonds are of the split kind (a glass particle among matrix ones)
  // keeps them as beams: held by links alone, it would turn freely about a lone link's axis.
  std::vector<std::uint8_t> keeps_beams(n, 0);
  if (o.split_kind >= 0) {
    const auto split = bonds_per_particle([&](const B& b) { return b.kind == o.split_kind; });
    for (std::size_t k = 0; k < n; ++k) keeps_beams[k] = all[k] > 0 && split[k] == all[k];
  }
  std::vector<std::uint32_t> pairs;
  std::vector<std::uint8_t> kind;
  pairs.reserve(2 * bonds.size());
  kind.reserve(bonds.size());
  for (const B& b : bonds) {
    const bool across_plane = o.split_axis >= 0 && below[b.i] != below[b.j];
    const bool of_split_kind = o.split_kind >= 0 && b.kind == o.split_kind && !keeps_beams[b.i] && !keeps_beams[b.j];
    if (across_plane || of_split_kind) {
      const bool i_first = !across_plane || below[b.i];  // across the plane, the particle below first
      r.split_pairs.insert(r.split_pairs.end(), {i_first ? b.i : b.j, i_first ? b.j : b.i});
      r.split_kind.push_back(b.kind);
      r.split_source.push_back(b.source);
      continue;
    }
    pairs.insert(pairs.end(), {b.i, b.j});
    kind.push_back(b.kind);
    if (b.kind < 3) ++r.bonds_by_kind[b.kind];
  }
  r.bonds = kind.size();
  m.bonds.push_back(std::make_unique<BeamBonds>(p, std::move(pairs), std::move(kind), laws));
  r.bytes = n * Particles::bytes_per_particle() + m.bonds.back()->bytes();
  if (report) *report = r;
  return m;
}

}  // namespace sfrc::dem
