#include "sfrc/fft/settings.hpp"

#include <algorithm>

#include "sfrc/core/error.hpp"
#include "sfrc/core/materials.hpp"
#include "sfrc/fft/engine.hpp"

namespace sfrc::fft {

FftSettings read_fft_settings(const Config& c) {
  FftSettings s;
  const Material m = read_material(c, "matrix");
  const Material f = read_material(c, "fibre");
  s.phases = {m.elastic, f.elastic};
  s.phase_names = {m.name, f.name};
  s.solver.scheme = kSchemeNames.value(c.choice("scheme", "eyre-milton", kSchemeNames.names()));
  s.solver.green = kGreenOperatorNames.value(c.choice("green_operator", "continuous", kGreenOperatorNames.names()));
  s.solver.tolerance = c.number("tolerance", 1e-6, Range::open(0.0, 1.0));
  s.solver.max_iterations = static_cast<int>(c.integer("max_iterations", 1000, Range::closed(1, 1e7)));
  s.solver.single_field = c.choice("memory", "two-fields", {"two-fields", "one-field"}) == "one-field";
  if (s.solver.single_field && s.solver.scheme == Scheme::conjugate_gradient)
    c.fail("memory", "the conjugate-gradient scheme needs four fields", "two-fields with scheme cg");
  // Fused sweeps (split_transforms.hpp) are ~20 % faster per iteration (docs/benchmarks.md);
  // `separate` keeps the 3-d transforms with separate passes, for comparison.
  s.solver.fused_passes = c.choice("passes", "fused", {"fused", "separate"}) == "fused";
  s.solver.threads = static_cast<int>(c.integer("threads", 1, Range::closed(1, 256)));
  // FFTW_MEASURE plans are up to 6x faster at 256^3 (docs/benchmarks.md); their cost (~1 s at
  // 128^3, ~4 s at 256^3) is paid once per grid size: the wisdom is kept in a file.
  s.solver.planning = c.choice("planning", "measure", {"estimate", "measure"}) == "measure" ? Planning::measure
                                                                                           : Planning::estimate;
  if (s.solver.planning == Planning::measure) s.solver.wisdom_file = default_wisdom_file();
  s.solver.reference = c.quantity("reference_stiffness", "0 Pa", dim::pressure, Range::non_negative());
  s.load = kLoadSetNames.value(c.choice("load", "all", kLoadSetNames.names()));
  s.axis = axis_index(c.choice("axis", "x", {"x", "y", "z"}));
  if (s.load == LoadSet::uniaxial && s.solver.scheme == Scheme::conjugate_gradient)
    c.fail("load", "the conjugate-gradient scheme takes strain loading only", "all or normal with scheme cg");
  s.composite = c.choice("composite", "auto", {"auto", "none", "laminate", "voigt", "reuss"});
  s.write_fields = c.boolean("fields", false);
  if (s.write_fields && s.solver.single_field) c.fail("fields", "local fields need memory: two-fields");
  return s;
}

MaterialGrid material_grid(const std::array<std::size_t, 3>& cells, const std::array<double, 3>& spacing,
                           std::vector<std::uint8_t> phase, std::vector<float> fraction, const FftSettings& s,
                           std::size_t z_first) {
  MaterialGrid g;
  g.shape.n = cells;
  g.spacing = spacing;
  g.phase = std::move(phase);
  g.z_first = z_first;
  g.phases = s.phases;
  const std::string rule = s.composite == "auto" ? (fraction.empty() ? "none" : "laminate") : s.composite;
  if (rule != "none") {
    if (fraction.empty())
      throw Error(ErrorContext{"", "composite", rule, "none (this grid has no /grid/fibre_fraction)"},
                  "composite voxels need a grid with fibre fractions (sfrc-voxelise composite: true)");
    g.fibre_fraction = std::move(fraction);
    g.rule = rule == "laminate" ? CompositeRule::laminate : rule == "voigt" ? CompositeRule::voigt : CompositeRule::reuss;
  }
  return g;
}

std::pair<long, std::size_t> planes_to_read(const std::array<std::size_t, 3>& cells, const parallel::Processes& processes) {
  if (processes.count() <= 1) return {0, cells[2]};
  GridShape shape;
  shape.n = cells;
  const GridShape slab = mpi_slab(shape);
  const std::size_t halo = std::min<std::size_t>(1, cells[2] - slab.local_nz());  // none when the slab is the grid
  const std::size_t count = std::min(cells[2], slab.local_nz() + 2 * halo);
  return {static_cast<long>(slab.z_begin) - static_cast<long>(halo), count};
}

}  // namespace sfrc::fft
