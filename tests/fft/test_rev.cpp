// The PA6/GF30 REV (SR 1.5, SF 18, Vf 15.7 %) at small resolutions: composite voxels converge
// to the 500^3 value of the same microstructure, E11 from above and nu12 from below.
#include <gtest/gtest.h>

#include <array>

#include "sfrc/core/progress.hpp"
#include "sfrc/fft/solver.hpp"
#include "sfrc/meanfield/models.hpp"
#include "sfrc/micro/generator.hpp"
#include "sfrc/micro/voxelise.hpp"

using namespace sfrc;

namespace {
fft::MaterialGrid rev_grid(std::size_t n, bool composite, std::uint64_t seed = 1) {
  micro::GeneratorSettings gs;
  gs.lengths.values = {180e-6};
  gs.seed = seed;
  const auto fibres = micro::generate_fibres(gs);
  micro::VoxeliseSettings vs;
  vs.voxels = n;
  vs.composite = composite;
  micro::Grid g = micro::voxelise(fibres, vs);
  fft::MaterialGrid m;
  m.shape.n = g.cells;
  m.spacing = g.spacing;
  m.phase = g.phase;
  m.fibre_fraction = g.fibre_fraction;
  m.phases = {{2.03e9, 0.33}, {72.5e9, 0.22}};
  return m;
}
}  // namespace

// Seed 1 at 500^3 (18.5 voxels per fibre diameter, centre-sampled, uniaxial stress along the
// fibres): E11 = 9.303 GPa, nu12 = 0.314 (docs/validation.md, "PA6/GF30 REV: E11 and nu12
// against resolution"); the paper's FFT at 500^3 gives 9.381 GPa and 0.313.
constexpr double kConvergedE11 = 9.303e9, kConvergedNu12 = 0.314;

// Composite voxels at 48^3 and 64^3 (1.8 and 2.4 voxels per fibre diameter): E11 falls towards
// the 500^3 value from above and nu12 rises towards it from below; at 64^3 E11 lies within 4 %
// above it (the composite voxels' discretisation error there, docs/validation.md). Catches a
// regression to centre sampling (nu12 0.316 above the converged value at both) and Voigt mixing
// in composite voxels (E11 10.4 GPa at 64^3, 12 % high).
TEST(FftRev, Pa6Gf30CompositeVoxelsConvergeToThe500CubedValue) {
  Progress::set_mode(Progress::Mode::silent);
  fft::SolverSettings s;
  s.tolerance = 1e-5;
  s.threads = 2;
  std::array<double, 2> E{}, nu{};
  for (int k = 0; k < 2; ++k) {
    const auto h = fft::homogenise(rev_grid(k == 0 ? 48 : 64, true), s, fft::LoadSet::uniaxial, 0);
    for (const auto& r : h.cases) EXPECT_TRUE(r.converged);
    const auto named = fft::named_constants(h);
    E[k] = named[0].second;
    nu[k] = named[1].second;
  }
  EXPECT_GT(E[0], E[1]);
  EXPECT_GT(E[1], kConvergedE11);
  EXPECT_LT(E[1], 1.04 * kConvergedE11);
  EXPECT_LT(nu[0], nu[1]);
  EXPECT_LT(nu[1], kConvergedNu12);
  const meanfield::Composite c{{2.03e9, 0.33}, {72.5e9, 0.22}, 0.157, 18.0, 0.0};
  EXPECT_LT(E[1], engineering_constants(meanfield::voigt(c)).E11);
  EXPECT_GT(E[1], engineering_constants(meanfield::reuss(c)).E11);
}
