#include "sfrc/dem/bonds/interface_physics.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "sfrc/core/elasticity.hpp"
#include "sfrc/core/error.hpp"
#include "sfrc/core/log.hpp"
#include "sfrc/dem/bonds/interface_links.hpp"
#include "sfrc/dem/model/particles.hpp"

namespace sfrc::dem {
namespace {

const std::vector<std::string> kAxes{"x", "y", "z"};

// The normal of each link the build split off (surface: fibres): the fibre surface's outward
// normal that the model file records per interface bond, turned so that the link's first
// particle lies on its negative side (inside the fibre when it is the glass one).
std::vector<double> link_normals(const PhysicsBuild& build, const Particles& p) {
  const Specimen& s = build.specimen;
  const BuildReport& br = build.report;
  std::size_t interface_bonds = 0;
  for (auto k : s.kind) interface_bonds += k == BondKind::interface_beam;
  if (s.interface_normal.size() != 3 * interface_bonds)
    throw Error(ErrorContext{s.source, "/bonds/interface_normal",
                             s.interface_normal.empty() ? "missing" : std::to_string(s.interface_normal.size() / 3) + " rows",
                             std::to_string(interface_bonds) + " rows, one per interface bond (sfrc-phases)"},
                "interface_links.surface: fibres needs the fibre surface's normal at each interface bond: run "
                "sfrc-phases again");
  // Rank of each split bond among the specimen's interface bonds (both in specimen order).
  const std::size_t m = br.split_source.size();
  std::vector<std::uint32_t> order(m);
  for (std::size_t b = 0; b < m; ++b) order[b] = static_cast<std::uint32_t>(b);
  std::sort(order.begin(), order.end(), [&](auto x, auto y) { return br.split_source[x] < br.split_source[y]; });
  std::vector<double> out(3 * m);
  std::size_t rank = 0, next = 0;
  for (std::size_t bond = 0; bond < s.kind.size() && next < m; ++bond) {
    if (s.kind[bond] != BondKind::interface_beam) continue;
    while (next < m && br.split_source[order[next]] == bond) {
      const std::size_t b = order[next++];
      const double sign = p.phase[br.split_pairs[2 * b]] ? 1.0 : -1.0;  // outward from the glass particle
      for (int a = 0; a < 3; ++a) out[3 * b + a] = sign * s.interface_normal[3 * rank + a];
    }
    ++rank;
  }
  return out;
}

class InterfaceLinksPhysics final : public BondPhysics {
 public:
  void read(const Config& scene) override;
  // The beams leave to the links the bonds that cross the plane at `at` of the specimen's extent
  // (particle surfaces) along `axis`, or the fibre/matrix bonds.
  void configure_build(const Specimen& specimen, BuildOptions& options) const override;
  // The links from the bonds the build split off: link area, stiffnesses, the pre-crack, and a
  // report of how the law behaves at this size.
  Json add_bonds(const PhysicsBuild& build, Model& model) const override;
  const InterfaceSpec& spec() const { return spec_; }

 private:
  InterfaceSpec spec_;
};

SFRC_REGISTER(BondPhysicsRegistry, "interface_links",
              []() -> std::unique_ptr<BondPhysics> { return std::make_unique<InterfaceLinksPhysics>(); });

void InterfaceLinksPhysics::read(const Config& c) {
  const Config i = c.section("interface_links");
  InterfaceSpec& f = spec_;
  f.surface = i.choice("surface", "plane", {"plane", "fibres"}) == "fibres" ? InterfaceSpec::Surface::fibres
                                                                           : InterfaceSpec::Surface::plane;
  if (f.surface == InterfaceSpec::Surface::fibres) {
    for (const char* key : {"axis", "at", "precrack"})
      if (i.has(key))
        i.fail(key, std::string("'") + key + "' places a plane; the fibres' surface has its own normals",
               "no '" + std::string(key) + "' with surface: fibres");
  } else {
    f.axis = axis_index(i.choice("axis", "z", kAxes));
    f.at = i.number("at", 0.5, Range::open(0.0, 1.0));
  }
  f.normal_strength = i.quantity("normal_strength", dim::pressure, Range::positive());
  f.shear_strength = i.quantity("shear_strength", dim::pressure, Range::positive());
  f.G_Ic = i.quantity("G_Ic", dim::energy_per_area, Range::positive());
  f.G_IIc = i.quantity("G_IIc", dim::energy_per_area, Range::positive());
  const std::string law = i.choice("law", "power", {"power", "benzeggagh-kenane"});
  f.benzeggagh_kenane = law == "benzeggagh-kenane";
  f.alpha = i.number("alpha", 1.0, Range::closed(0.5, 10.0));
  f.eta_bk = i.number("eta_bk", 1.45, Range::closed(0.1, 10.0));
  const std::string stiffness = i.has("stiffness") ? i.string("stiffness") : "auto";
  if (stiffness == "auto") {
    f.stiffness = InterfaceSpec::Stiffness::automatic;
  } else if (stiffness == "beam") {
    f.stiffness = InterfaceSpec::Stiffness::beam;
  } else {
    f.stiffness = InterfaceSpec::Stiffness::per_area;
    if (stiffness.find_first_of("0123456789") == std::string::npos)
      i.fail("stiffness", "unknown interface stiffness '" + stiffness + "'", "auto, beam, or a stiffness per area (N/m^3)");
    f.stiffness_per_area = i.quantity("stiffness", Dimension{1, -2, -2}, Range::positive());
  }
  f.shear_ratio = i.number("shear_ratio", 1.0, Range::open(0.0, 1e6));
  f.tributary_area = i.choice("area", "tributary", {"tributary", "beam"}) == "tributary";
  if (const auto pc = i.optional_section("precrack")) {
    f.precrack_axis = axis_index(pc->choice("axis", "x", kAxes));
    f.precrack_length = pc->quantity("length", dim::length, Range::non_negative());
  }
  f.contact = i.boolean("contact", true);
  f.contact_smoothing = i.number("contact_smoothing", 0.0, Range::closed(0.0, 100.0));
  const std::string normals = i.choice("normals", "auto", {"auto", "follow", "fixed"});
  f.normals_follow = normals == "follow" || (normals == "auto" && f.surface == InterfaceSpec::Surface::fibres);
}

void InterfaceLinksPhysics::configure_build(const Specimen& specimen, BuildOptions& options) const {
  if (spec_.surface == InterfaceSpec::Surface::fibres) {
    if (!specimen.has_phases)
      throw Error(ErrorContext{specimen.source, "@kind", "packing", "a model file (sfrc-phases)"},
                  "interface_links.surface: fibres needs the fibre/matrix bonds of a phase model");
    options.split_kind = BondKind::interface_beam;
    return;
  }
  const int a = spec_.axis;
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (std::size_t i = 0; i < specimen.radius.size(); ++i) {
    lo = std::min(lo, specimen.position[3 * i + a] - specimen.radius[i]);
    hi = std::max(hi, specimen.position[3 * i + a] + specimen.radius[i]);
  }
  options.split_axis = a;
  options.split_at = lo + spec_.at * (hi - lo);
}

Json InterfaceLinksPhysics::add_bonds(const PhysicsBuild& build, Model& model) const {
  const InterfaceSpec& f = spec_;
  const std::vector<BeamLaw>& laws = build.laws;
  const BuildReport& br = build.report;
  const Particles& p = model.particles;
  const Extent ext = extent(p);
  const std::size_t m = br.split_kind.size();
  const bool fibres = f.surface == InterfaceSpec::Surface::fibres;
  if (m == 0 && fibres)
    throw Error(ErrorContext{build.specimen.source, "/bonds/kind", "no bond of kind 2", "a model with fibre/matrix bonds"},
                "interface_links.surface: fibres, but the model has no fibre/matrix bond (no fibre, or fibres "
                "thinner than the particles)");
  if (m == 0)
    throw Error(ErrorContext{build.source, "interface_links.at", std::to_string(f.at), "a plane that bonds cross"},
                "no bond crosses the interface plane");
  // Link area A (eqs. 12, 16): the interface's share per link, or the mean beam cross-section.
  double interface_area = 1;
  if (fibres) {
    interface_area = build.specimen.interface_area;
    if (!(interface_area > 0) && f.tributary_area)
      throw Error(ErrorContext{build.specimen.source, "@interface_area", "missing", "a model file of this sfrc-phases"},
                  "interface_links.area: tributary needs the fibres' surface area: run sfrc-phases again (or area: beam)");
  } else {
    for (int a = 0; a < 3; ++a)
      if (a != f.axis) interface_area *= ext.hi[a] - ext.lo[a];
  }
  const std::vector<double> normals = fibres ? link_normals(build, p) : std::vector<double>{};
  double beam_area = 0;
  for (std::size_t b = 0; b < m; ++b) {
    const std::uint32_t i = br.split_pairs[2 * b], j = br.split_pairs[2 * b + 1];
    const double a = beam_radius(laws[br.split_kind[b]], p.radius[i], p.radius[j]);
    beam_area += std::numbers::pi * a * a / static_cast<double>(m);
  }
  const double area = f.tributary_area ? interface_area / static_cast<double>(m) : beam_area;
  InterfaceLaw law;
  CohesiveParameters& c = law.cohesive;
  c.area = area;
  c.N = f.normal_strength * area;
  c.S = f.shear_strength * area;
  c.GIc = f.G_Ic;
  c.GIIc = f.G_IIc;
  c.alpha = f.alpha;
  c.benzeggagh_kenane = f.benzeggagh_kenane;
  c.eta_bk = f.eta_bk;
  law.contact = f.contact;
  law.contact_smoothing = f.contact_smoothing;
  law.normals_follow = f.normals_follow;
  std::vector<std::uint32_t> pairs;
  std::vector<double> kn, ks;
  std::vector<std::uint8_t> broken;
  std::vector<double> link_normal;  // surface: fibres
  std::size_t precrack = 0, brittle_I = 0, brittle_II = 0;
  double excess_I = 0;  // largest onset energy / (A G_Ic) among brittle links
  for (std::size_t b = 0; b < m; ++b) {
    const std::uint32_t i = br.split_pairs[2 * b], j = br.split_pairs[2 * b + 1];
    const double x = 0.5 * (p.x0[3 * i + f.precrack_axis] + p.x0[3 * j + f.precrack_axis]) - ext.lo[f.precrack_axis];
    const bool cracked = !fibres && x < f.precrack_length;
    precrack += cracked;
    if (cracked && !f.contact) continue;
    if (fibres) link_normal.insert(link_normal.end(), &normals[3 * b], &normals[3 * b + 3]);
    double k_n = 0, k_s = 0;
    if (f.stiffness == InterfaceSpec::Stiffness::automatic) {
      k_n = 4 * f.normal_strength * f.normal_strength / (2 * f.G_Ic) * area;
      k_s = 4 * f.shear_strength * f.shear_strength / (2 * f.G_IIc) * area;
    } else if (f.stiffness == InterfaceSpec::Stiffness::per_area) {
      k_n = f.stiffness_per_area * area;
      k_s = f.shear_ratio * k_n;
    } else {  // the beam this link replaces: E A / L and 12 E I / L^3
      const double L0 = norm(load3(&p.x0[3 * j]) - load3(&p.x0[3 * i]));
      const BeamStiffness k = beam_stiffness(laws[br.split_kind[b]], p.radius[i], p.radius[j], L0);
      k_n = k.kn;
      k_s = 12.0 * k.kb / (L0 * L0);
    }
    // Brittle: the failure opening of eq. 12 (16) below the onset opening of eq. 11 (15).
    if (2 * area * c.GIc / c.N < c.N / k_n) {
      ++brittle_I;
      excess_I = std::max(excess_I, c.N * c.N / (2 * k_n) / (area * c.GIc));
    }
    if (2 * area * c.GIIc / c.S < c.S / k_s) ++brittle_II;
    pairs.insert(pairs.end(), {i, j});
    kn.push_back(k_n);
    ks.push_back(k_s);
    broken.push_back(cracked ? 1 : 0);
  }
  const std::size_t made = kn.size();
  double kn_mean = 0;
  for (double k : kn) kn_mean += k / static_cast<double>(std::max<std::size_t>(made, 1));
  if (fibres) {
    model.bonds.push_back(
        std::make_unique<InterfaceLinks>(std::move(pairs), std::move(kn), std::move(ks), std::move(link_normal), law, broken));
    spdlog::info("interface links: {} on the fibres' surface ({:.4g} mm^2), area A = {:.4g} mm^2 ({}; mean beam section "
                 "{:.4g} mm^2), mean K_n = {:.4g} N/m",
                 m, interface_area * 1e6, area * 1e6, f.tributary_area ? "tributary" : "beam", beam_area * 1e6, kn_mean);
  } else {
    V3 normal{0, 0, 0};
    (&normal.x)[f.axis] = 1;
    model.bonds.push_back(std::make_unique<InterfaceLinks>(std::move(pairs), std::move(kn), std::move(ks), normal, law, broken));
    spdlog::info("interface links: {} across the plane ({} in the pre-crack, {}), area A = {:.4g} mm^2 ({}; mean beam "
                 "section {:.4g} mm^2), mean K_n = {:.4g} N/m",
                 m, precrack, f.contact ? "kept as contact" : "deleted", area * 1e6, f.tributary_area ? "tributary" : "beam",
                 beam_area * 1e6, kn_mean);
  }
  if (brittle_I || brittle_II) {
    // With the beams' stiffness E A / L0 on area A (area: beam) a link is brittle in mode I
    // when 2 G_Ic E / sigma_max^2 < L0: shorter bonds (smaller particles) would not be.
    std::string size_hint;
    if (brittle_I > 0 && f.stiffness == InterfaceSpec::Stiffness::beam && !f.tributary_area) {
      double modulus = 0;
      for (std::size_t b = 0; b < m; ++b) modulus += laws[br.split_kind[b]].E / static_cast<double>(m);
      const double bond = 2 * f.G_Ic * modulus / (f.normal_strength * f.normal_strength);
      size_hint = fmt::format(", or bonds shorter than {:.3g} um (2 G_Ic E_mu / sigma_max^2; mean diameter here {:.3g} um)",
                              1e6 * bond, 2e6 * ext.mean_radius);
    }
    spdlog::warn("{} links brittle in mode I and {} in mode II (failure opening below onset: they dissipate their onset "
                 "energy, up to {:.3g} x A G_Ic): raise interface_links.stiffness above sigma^2 / (2 G_c) per unit area{}",
                 brittle_I, brittle_II, excess_I, size_hint);
  }
  Json j = Json::object();
  j["links"] = static_cast<std::uint64_t>(m);
  j["surface"] = fibres ? "fibres" : "plane";
  j["normals"] = f.normals_follow ? "follow" : "fixed";
  j["interface_area"] = interface_area;
  j["precrack_links"] = static_cast<std::uint64_t>(precrack);
  j["area"] = area;
  j["beam_area"] = beam_area;
  j["mean_normal_stiffness"] = kn_mean;
  j["brittle_mode_I"] = static_cast<std::uint64_t>(brittle_I);
  j["brittle_mode_II"] = static_cast<std::uint64_t>(brittle_II);
  return j;
}

}  // namespace

const InterfaceSpec* interface_spec(const PhysicsList& physics) {
  const auto* links = dynamic_cast<const InterfaceLinksPhysics*>(physics.find("interface_links"));
  return links ? &links->spec() : nullptr;
}

}  // namespace sfrc::dem
