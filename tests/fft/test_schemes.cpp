#include <gtest/gtest.h>

#include <cmath>

#include "fft_test_grids.hpp"
#include "sfrc/core/error.hpp"
#include "sfrc/core/progress.hpp"
#include "sfrc/fft/solver.hpp"
#include "sfrc/meanfield/models.hpp"

using namespace sfrc;
using namespace sfrc::fft;
using namespace sfrc::fft::testing;

namespace {
SolverSettings settings(Scheme scheme, GreenOperator green = GreenOperator::continuous, double tol = 1e-8) {
  Progress::set_mode(Progress::Mode::silent);
  SolverSettings s;
  s.scheme = scheme;
  s.green = green;
  s.tolerance = tol;
  s.max_iterations = 5000;
  return s;
}
void expect_close(const Mat6& a, const Mat6& b, double rel, const std::string& what) {
  double scale = 0;
  for (const auto& r : b)
    for (double x : r) scale = std::max(scale, std::abs(x));
  for (int i = 0; i < 6; ++i)
    for (int j = 0; j < 6; ++j) EXPECT_NEAR(a[i][j], b[i][j], rel * scale) << what << " C" << i + 1 << j + 1;
}
// Bulk-type modulus C_iijj / 9 of an effective stiffness (Voigt notation).
double bulk_modulus(const Mat6& C) {
  double k = 0;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) k += C[i][j];
  return k / 9;
}
// Hashin & Shtrikman's (1963) bulk modulus bound with phase r as reference (the upper bound when
// it is the stiffer phase): K_r + f_o / (1/(K_o - K_r) + 3 f_r/(3 K_r + 4 G_r)). With a
// hydrostatic trial polarisation the bound does not depend on the phases' arrangement, so it
// holds for C_iijj / 9 of any geometry, anisotropic ones included.
double hs_bulk(const Isotropic& r, double f_r, const Isotropic& o) {
  return r.bulk() + (1 - f_r) / (1 / (o.bulk() - r.bulk()) + 3 * f_r / (3 * r.bulk() + 4 * r.mu()));
}
double phase_fraction(const MaterialGrid& g) {
  double f = 0;
  for (auto p : g.phase) f += p;
  return f / static_cast<double>(g.phase.size());
}
const Scheme kSchemes[] = {Scheme::eyre_milton, Scheme::basic, Scheme::conjugate_gradient};
const char* name(Scheme s) { return s == Scheme::eyre_milton ? "EM" : s == Scheme::basic ? "basic" : "CG"; }
}  // namespace

TEST(FftSchemes, HomogeneousGridIsExactAtTheFirstIteration) {
  for (Scheme s : kSchemes) {
    const MaterialGrid g = uniform_grid(8, 1);
    const Homogenisation h = homogenise(g, settings(s), LoadSet::all);
    expect_close(h.C, isotropic_stiffness(kFibre), 1e-12, name(s));
    for (const auto& c : h.cases) EXPECT_LE(c.iterations, 1) << name(s);
  }
}

// Exact for a laminate: the discrete operator on any grid, the continuous one on odd grids. On
// even grids the continuous symbol has no Nyquist mode (it is zeroed, see green.hpp), which a
// step profile needs: 0.7 % off in C11 at 16 voxels (checked below, docs/validation.md).
TEST(FftSchemes, LaminateMatchesItsExactStiffness) {
  for (Scheme s : kSchemes) {
    for (GreenOperator op : {GreenOperator::continuous, GreenOperator::willot}) {
      const std::size_t n = op == GreenOperator::willot ? 16 : 15;
      const MaterialGrid g = layered_grid(n, 4, 5);
      const Homogenisation h = homogenise(g, settings(s, op, 1e-10), LoadSet::all);
      const Mat6 exact = mandel_to_voigt(laminate_stiffness(kMatrix, kFibre, 5.0 / double(n), {1, 0, 0}));
      expect_close(h.C, exact, 1e-6, std::string(name(s)) + (op == GreenOperator::willot ? " willot" : " continuous"));
    }
  }
  const Mat6 even = homogenise(layered_grid(16, 4, 5), settings(Scheme::eyre_milton), LoadSet::all).C;
  const Mat6 exact = mandel_to_voigt(laminate_stiffness(kMatrix, kFibre, 5.0 / 16.0, {1, 0, 0}));
  EXPECT_GT(std::abs(even[0][0] - exact[0][0]) / exact[0][0], 1e-3);
  EXPECT_LT(std::abs(even[0][0] - exact[0][0]) / exact[0][0], 2e-2);
}

// Interfaces inside voxels: the laminate rule for composite voxels reproduces the exact
// laminate, Voigt and Reuss mixing do not.
TEST(FftSchemes, CompositeLaminateVoxelsAreExactForFlatInterfaces) {
  MaterialGrid g = layered_grid(13, 4, 4);
  g.fibre_fraction.assign(g.shape.voxels(), 0.0f);
  for (std::size_t v = 0; v < g.phase.size(); ++v) {
    const std::size_t i = v % 13;
    g.fibre_fraction[v] = i < 3 ? 1.0f : i == 3 ? 0.7f : i == 12 ? 0.3f : 0.0f;  // [-0.3, 3.7]: 4.0 voxels
    g.phase[v] = g.fibre_fraction[v] >= 0.5f ? 1 : 0;
  }
  const Mat6 exact = mandel_to_voigt(laminate_stiffness(kMatrix, kFibre, 4.0 / 13.0, {1, 0, 0}));
  g.rule = CompositeRule::laminate;
  expect_close(homogenise(g, settings(Scheme::eyre_milton, GreenOperator::continuous, 1e-10), LoadSet::all).C, exact, 1e-6,
               "laminate rule");
  g.rule = CompositeRule::voigt;
  const Mat6 voigt = homogenise(g, settings(Scheme::eyre_milton), LoadSet::all).C;
  EXPECT_GT(std::abs(voigt[0][0] - exact[0][0]) / exact[0][0], 1e-3);
}

// A dilute sphere against Mori-Tanaka (exact to first order in the volume fraction).
TEST(FftSchemes, DiluteSphereAgreesWithMoriTanaka) {
  const MaterialGrid g = sphere_grid(32, 5.0);
  double f = 0;
  for (auto p : g.phase) f += p;
  f /= static_cast<double>(g.phase.size());
  const Homogenisation h = homogenise(g, settings(Scheme::conjugate_gradient, GreenOperator::willot, 1e-7), LoadSet::all);
  const auto e = engineering_constants(h.C);
  const auto mt = engineering_constants(meanfield::mori_tanaka({kMatrix, kFibre, f, 1.0, 0.0}));
  EXPECT_NEAR(e.E11, mt.E11, 0.01 * mt.E11) << "f = " << f;
  EXPECT_NEAR(e.nu12, mt.nu12, 0.005);
  EXPECT_NEAR(e.G12, mt.G12, 0.01 * mt.G12);
  EXPECT_NEAR(e.E11, e.E33, 1e-3 * e.E11);  // cubic symmetry of the cell
}

TEST(FftSchemes, AllSchemesAgreeAndTheStiffnessIsSymmetricPositive) {
  for (GreenOperator op : {GreenOperator::continuous, GreenOperator::willot}) {
    MaterialGrid g = random_grid(12, 10, 14, 7);
    g.phases[1] = Isotropic{10 * kMatrix.E, 0.2};  // contrast 10: the basic scheme stays quick
    const Mat6 ref = homogenise(g, settings(Scheme::conjugate_gradient, op, 1e-10), LoadSet::all).C;
    EXPECT_GT(min_eigenvalue(ref), 0);
    for (Scheme s : {Scheme::eyre_milton, Scheme::basic})
      expect_close(homogenise(g, settings(s, op, 1e-10), LoadSet::all).C, ref, 1e-6, name(s));
    // Raw (unsymmetrised) stiffness from six strain cases.
    Homogeniser solver(g, settings(Scheme::eyre_milton, op, 1e-10));
    Mat6 C{};
    for (int j = 0; j < 6; ++j) {
      LoadCase load;
      load.strain[j] = 1e-3;
      const auto r = solver.solve(load);
      for (int i = 0; i < 6; ++i) C[i][j] = r.mean_stress[i] / 1e-3;
      EXPECT_LT(r.equilibrium, 1e-6);
    }
    EXPECT_LT(asymmetry(C), 1e-7);
  }
}

TEST(FftSchemes, UniaxialStressGivesTheSameModulusAndPoissonRatio) {
  const MaterialGrid g = random_grid(12, 12, 12, 3);
  const Homogenisation full = homogenise(g, settings(Scheme::eyre_milton, GreenOperator::continuous, 1e-9), LoadSet::all);
  const auto e = engineering_constants(full.C);
  const Homogenisation uni = homogenise(g, settings(Scheme::eyre_milton, GreenOperator::continuous, 1e-9), LoadSet::uniaxial, 0);
  const auto named = named_constants(uni);
  ASSERT_EQ(named[0].first, "E11");
  EXPECT_NEAR(named[0].second, e.E11, 1e-5 * e.E11);
  EXPECT_NEAR(named[1].second, e.nu12, 1e-5);
  EXPECT_NEAR(named[2].second, e.nu13, 1e-5);
  const Homogenisation normal = homogenise(g, settings(Scheme::basic, GreenOperator::continuous, 1e-9), LoadSet::normal);
  EXPECT_NEAR(named_constants(normal)[0].second, e.E11, 2e-3 * e.E11);  // normal-shear coupling neglected
}

TEST(FftSchemes, OneFieldModeAgreesWithTwoFields) {
  const MaterialGrid g = random_grid(10, 10, 10, 11);
  SolverSettings two = settings(Scheme::eyre_milton, GreenOperator::continuous, 1e-10), one = two;
  one.single_field = true;
  const Mat6 a = homogenise(g, two, LoadSet::normal).C, b = homogenise(g, one, LoadSet::normal).C;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) EXPECT_NEAR(a[i][j], b[i][j], 1e-6 * a[0][0]);
}

// Eyre-Milton's iterations grow like the square root of the contrast, the basic scheme's like
// the contrast (the rates of Eyre & Milton 1999 and Moulinec & Suquet 1998).
TEST(FftSchemes, IterationsScaleWithContrastAsPredicted) {
  auto iterations = [](Scheme s, double contrast) {
    MaterialGrid g = random_grid(10, 10, 10, 5);
    g.phases = {kMatrix, Isotropic{kMatrix.E * contrast, kMatrix.nu}};
    return homogenise(g, settings(s, GreenOperator::continuous, 1e-6), LoadSet::uniaxial, 0).cases[0].iterations;
  };
  const int em10 = iterations(Scheme::eyre_milton, 10), em1000 = iterations(Scheme::eyre_milton, 1000);
  const int b10 = iterations(Scheme::basic, 10), b100 = iterations(Scheme::basic, 100);
  EXPECT_GT(em1000, 3 * em10);
  EXPECT_LT(em1000, 30 * em10);
  EXPECT_GT(b100, 4 * b10);
  EXPECT_LT(em10, b10);
}

TEST(FftSchemes, ExtremeContrastsStayFinite) {
  for (double contrast : {1e4, 1e-4}) {
    MaterialGrid g = random_grid(10, 10, 10, 9);
    g.phases = {kMatrix, Isotropic{kMatrix.E * contrast, kMatrix.nu}};
    const Homogenisation h = homogenise(g, settings(Scheme::eyre_milton, GreenOperator::continuous, 1e-6), LoadSet::all);
    for (const auto& c : h.cases) EXPECT_TRUE(c.converged) << contrast;
    EXPECT_GT(min_eigenvalue(h.C), 0) << contrast;
    // Within the Voigt and Reuss bounds of the two phases.
    const double f = phase_fraction(g);
    const meanfield::Composite c{g.phases[0], g.phases[1], f, 1.0, 0.0};
    EXPECT_GE(min_eigenvalue(add6(meanfield::voigt(c), h.C, -1.0)), -1e-6 * h.C[0][0]);
    EXPECT_GE(min_eigenvalue(add6(h.C, meanfield::reuss(c), -1.0)), -1e-6 * h.C[0][0]);
    // Within the Hashin-Shtrikman bulk bounds, which here close in on the result far more than
    // Voigt's and Reuss's (the lower one at 1e4, the upper one at 1e-4): catches a scheme that
    // stops short or mixes the phases' stiffnesses too stiff or too soft.
    const bool stiff_fibre = contrast > 1;
    const Isotropic& hard = stiff_fibre ? g.phases[1] : g.phases[0];
    const Isotropic& soft = stiff_fibre ? g.phases[0] : g.phases[1];
    const double f_hard = stiff_fibre ? f : 1 - f;
    const double K = bulk_modulus(h.C);
    EXPECT_LE(K, hs_bulk(hard, f_hard, soft) * (1 + 1e-6)) << contrast;
    EXPECT_GE(K, hs_bulk(soft, 1 - f_hard, hard) * (1 - 1e-6)) << contrast;
  }
}

// Pores (zero stiffness) and a nearly rigid phase: CG with the discrete operator converges to
// near Mori-Tanaka and within the Hashin-Shtrikman bulk bounds; nothing is NaN.
TEST(FftSchemes, PoresAndRigidInclusions) {
  MaterialGrid pores = sphere_grid(16, 4.0);
  pores.phases = {kMatrix, Isotropic{0.0, 0.3}};
  const double f = phase_fraction(pores);
  const Homogenisation hp = homogenise(pores, settings(Scheme::conjugate_gradient, GreenOperator::willot, 1e-6), LoadSet::all);
  for (const auto& c : hp.cases) EXPECT_TRUE(c.converged);
  const auto ep = engineering_constants(hp.C);
  const auto mt_pores = engineering_constants(meanfield::mori_tanaka({kMatrix, Isotropic{0.0, 0.3}, f, 1.0, 0.0}));
  MaterialGrid rigid = sphere_grid(16, 4.0);
  rigid.phases = {kMatrix, Isotropic{kMatrix.E * 1e8, 0.3}};
  const Homogenisation hr = homogenise(rigid, settings(Scheme::conjugate_gradient, GreenOperator::willot, 1e-6), LoadSet::all);
  for (const auto& c : hr.cases) EXPECT_TRUE(c.converged);
  const auto er = engineering_constants(hr.C);
  const auto mt_rigid = engineering_constants(meanfield::mori_tanaka({kMatrix, rigid.phases[1], f, 1.0, 0.0}));
  // E11 within 5 % of Mori-Tanaka for spheres at the grid's fraction (0.87 and 1.15 E_m at
  // 6.8 %; the cubic array and the voxel staircase differ from its isotropic dilute picture by
  // a few per cent), and the bulk modulus within Hashin-Shtrikman's (any geometry). Catches pores
  // or a rigid phase that the scheme does not see, or sees as a modest change of stiffness.
  EXPECT_NEAR(ep.E11, mt_pores.E11, 0.05 * mt_pores.E11);
  EXPECT_NEAR(er.E11, mt_rigid.E11, 0.05 * mt_rigid.E11);
  EXPECT_LE(bulk_modulus(hp.C), hs_bulk(kMatrix, 1 - f, pores.phases[1]) * (1 + 1e-6));
  EXPECT_GE(bulk_modulus(hr.C), hs_bulk(kMatrix, 1 - f, rigid.phases[1]) * (1 - 1e-6));
  EXPECT_TRUE(std::isfinite(er.E11));
  // Eyre-Milton on pores does not contract (|Y| = 1 in the pores): it stops unconverged, finite.
  SolverSettings em = settings(Scheme::eyre_milton, GreenOperator::continuous, 1e-12);
  em.max_iterations = 50;
  const Homogenisation he = homogenise(pores, em, LoadSet::uniaxial, 0);
  EXPECT_TRUE(std::isfinite(he.cases[0].residuals.back()));
}

TEST(FftSchemes, SingleVoxelAndOddGrids) {
  const Homogenisation one = homogenise(uniform_grid(1, 1), settings(Scheme::eyre_milton), LoadSet::all);
  expect_close(one.C, isotropic_stiffness(kFibre), 1e-12, "N = 1");
  // The same layered material on an odd and an even grid (layer fraction 5/15 = 6/18... = 1/3).
  const Mat6 odd = homogenise(layered_grid(15, 3, 5), settings(Scheme::eyre_milton), LoadSet::all).C;
  const Mat6 even = homogenise(layered_grid(18, 4, 6), settings(Scheme::eyre_milton), LoadSet::all).C;
  expect_close(odd, even, 1e-6, "odd vs even");
}

TEST(FftSchemes, TwoThreadsGiveTheSameAnswer) {
  const MaterialGrid g = random_grid(12, 12, 12, 13);
  SolverSettings a = settings(Scheme::eyre_milton, GreenOperator::continuous, 1e-9), b = a;
  b.threads = 2;
  expect_close(homogenise(g, a, LoadSet::all).C, homogenise(g, b, LoadSet::all).C, 1e-9, "threads");
}

TEST(FftSchemes, CgRejectsStressLoading) {
  const MaterialGrid g = random_grid(8, 8, 8, 1);
  EXPECT_THROW(homogenise(g, settings(Scheme::conjugate_gradient), LoadSet::uniaxial, 0), Error);
}

// The fused sweeps (x-y planes, then z lines; split_transforms.hpp) compute the same iterates
// as the 3-d transforms with separate passes: the same residual history to rounding, for each
// polarisation scheme, one and two fields, strain and mixed loading, odd and composite grids.
TEST(FftSchemes, FusedPassesGiveTheSameIteratesAsSeparatePasses) {
  MaterialGrid odd = random_grid(11, 9, 13, 17);
  MaterialGrid composite = random_grid(12, 10, 8, 19);
  composite.fibre_fraction.assign(composite.shape.voxels(), 0.0f);
  for (std::size_t v = 0; v < composite.phase.size(); ++v)
    composite.fibre_fraction[v] = composite.phase[v] ? 1.0f - 0.3f * float(v % 3 == 0) : 0.2f * float(v % 5 == 0);
  struct Case {
    Scheme scheme;
    bool single;
  };
  for (const MaterialGrid* g : {&odd, &composite})
    for (Case c : {Case{Scheme::eyre_milton, false}, Case{Scheme::eyre_milton, true}, Case{Scheme::basic, false}})
      for (bool uniaxial : {false, true}) {
        SolverSettings fused = settings(c.scheme, GreenOperator::continuous, 1e-9), separate = fused;
        fused.single_field = separate.single_field = c.single;
        separate.fused_passes = false;
        fused.lines_per_block = 4;  // 6 or 7 x frequencies: full blocks and a remainder
        LoadCase load;
        if (uniaxial) {
          load.stress_controlled.fill(true);
          load.stress[1] = 1e6;
        } else {
          load.strain[3] = 1e-3;
        }
        Homogeniser hf(*g, fused), hs(*g, separate);
        const SolveResult rf = hf.solve(load), rs = hs.solve(load);
        const std::string what = std::string(name(c.scheme)) + (c.single ? " one field" : " two fields") +
                                 (uniaxial ? " uniaxial" : " shear") + (g == &odd ? " odd" : " composite");
        ASSERT_TRUE(rf.converged) << what;
        EXPECT_EQ(rf.iterations, rs.iterations) << what;
        for (std::size_t i = 0; i < std::min<std::size_t>(rf.residuals.size(), 30); ++i)
          EXPECT_NEAR(rf.residuals[i], rs.residuals[i], 1e-9 * rs.residuals[0]) << what << " iteration " << i + 1;
        double scale = 0;
        for (int k = 0; k < 6; ++k) scale = std::max(scale, std::abs(rs.mean_stress[k]));
        for (int k = 0; k < 6; ++k) {
          EXPECT_NEAR(rf.mean_stress[k], rs.mean_stress[k], 1e-10 * scale) << what;
          EXPECT_NEAR(rf.mean_strain[k], rs.mean_strain[k], 1e-10 * std::abs(rs.mean_strain[uniaxial ? 1 : 3])) << what;
        }
        if (c.single) continue;
        EXPECT_NEAR(rf.equilibrium, rs.equilibrium, 1e-6 + 1e-3 * rs.equilibrium) << what;
        // The local fields left for local_fields() are the same too.
        TensorField ef(g->shape), sf(g->shape), es(g->shape), ss(g->shape);
        hf.local_fields(ef, sf);
        hs.local_fields(es, ss);
        double diff = 0, norm = 0;
        for (int k = 0; k < 6; ++k)
          for (std::size_t i = 0; i < g->shape.padded_size(); ++i) {
            diff = std::max(diff, std::abs(sf.component(k)[i] - ss.component(k)[i]));
            norm = std::max(norm, std::abs(ss.component(k)[i]));
          }
        EXPECT_LT(diff, 1e-8 * norm) << what;
      }
}

// Each thread runs whole planes and line blocks with its own single-threaded plans, and the
// sums are taken per plane in a fixed order: the fused sweeps give the same bits on 1 or 2 threads.
TEST(FftSchemes, FusedPassesAreBitIdenticalOnOneAndTwoThreads) {
  const MaterialGrid g = random_grid(12, 14, 10, 23);
  SolverSettings a = settings(Scheme::eyre_milton, GreenOperator::continuous, 1e-9), b = a;
  b.threads = 2;
  LoadCase load;
  load.strain[0] = 1e-3;
  Homogeniser ha(g, a), hb(g, b);
  const SolveResult ra = ha.solve(load), rb = hb.solve(load);
  ASSERT_EQ(ra.residuals.size(), rb.residuals.size());
  for (std::size_t i = 0; i < ra.residuals.size(); ++i) EXPECT_EQ(ra.residuals[i], rb.residuals[i]) << i;
  for (int k = 0; k < 6; ++k) EXPECT_EQ(ra.mean_stress[k], rb.mean_stress[k]);
}
