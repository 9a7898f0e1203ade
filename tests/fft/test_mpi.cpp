// sfrc-fft's schemes distributed over MPI processes (FFTW-MPI z slabs), run by ctest under
// mpiexec with 2 and 3 processes: every process solves the same grid distributed and alone, and
// the two must agree. Odd grid sizes make uneven slabs; composite voxels, all three schemes and
// mixed (stress) loading go through every distributed reduction.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "fft_test_grids.hpp"
#include "sfrc/fft/output.hpp"
#include "sfrc/parallel/processes.hpp"
#include "sfrc/fft/solver.hpp"

using namespace sfrc;
using namespace sfrc::fft;
using namespace sfrc::fft::testing;

namespace {

const parallel::MpiSession* g_mpi = nullptr;

// The largest entry difference over the largest entry (the tensors have NaN nowhere here).
double relative_difference(const Mat6& a, const Mat6& b) {
  double diff = 0, scale = 0;
  for (int i = 0; i < 6; ++i)
    for (int j = 0; j < 6; ++j) {
      diff = std::max(diff, std::abs(a[i][j] - b[i][j]));
      scale = std::max(scale, std::abs(b[i][j]));
    }
  return diff / scale;
}

MaterialGrid composite_grid() {
  MaterialGrid g = random_grid(11, 10, 13, 23);
  g.fibre_fraction.assign(g.shape.voxels(), 0.0f);
  for (std::size_t v = 0; v < g.phase.size(); ++v)
    g.fibre_fraction[v] = g.phase[v] ? 1.0f - 0.3f * float(v % 3 == 0) : 0.2f * float(v % 5 == 0);
  return g;
}

SolverSettings settings(Scheme scheme, bool distributed) {
  SolverSettings s;
  s.scheme = scheme;
  s.tolerance = 1e-12;
  s.max_iterations = 2000;
  if (distributed) s.processes = &g_mpi->processes();
  return s;
}

}  // namespace

TEST(FftMpi, RunsOnSeveralProcesses) {
  // The tests below compare a distributed solve with a single-process one: on one process they
  // would compare a solve with itself.
  ASSERT_TRUE(g_mpi->active()) << "run under mpiexec -n 2 (ctest does)";
  EXPECT_GE(g_mpi->size(), 2);
}

TEST(FftMpi, SlabsCoverTheGridOnce) {
  const GridShape shape{{11, 10, 13}};
  const GridShape slab = mpi_slab(shape);
  std::vector<double> owner(shape.n[2], 0.0);
  for (std::size_t k = 0; k < slab.local_nz(); ++k) owner[slab.z_begin + k] += 1.0;
  g_mpi->processes().sum(owner.data(), owner.size());
  for (std::size_t k = 0; k < shape.n[2]; ++k) EXPECT_EQ(owner[k], 1.0) << "plane " << k;
}

TEST(FftMpi, DistributedSchemesGiveTheSingleProcessTensor) {
  const MaterialGrid odd = random_grid(15, 14, 13, 17);
  const MaterialGrid composite = composite_grid();
  for (const MaterialGrid* g : {&odd, &composite})
    for (Scheme scheme : {Scheme::eyre_milton, Scheme::basic, Scheme::conjugate_gradient}) {
      const Homogenisation alone = homogenise(*g, settings(scheme, false), LoadSet::all);
      const Homogenisation spread = homogenise(*g, settings(scheme, true), LoadSet::all);
      EXPECT_LT(relative_difference(spread.C, alone.C), 1e-10)
          << "scheme " << int(scheme) << ", grid " << g->shape.n[0] << " x " << g->shape.n[1] << " x " << g->shape.n[2];
      for (std::size_t c = 0; c < alone.cases.size(); ++c) {
        EXPECT_NEAR(spread.cases[c].iterations, alone.cases[c].iterations, 1) << alone.cases[c].name;
        EXPECT_NEAR(spread.cases[c].equilibrium, alone.cases[c].equilibrium, 1e-6 * alone.cases[c].equilibrium + 1e-14);
      }
    }
}

// The rotated scheme's discrete Green operator (Willot 2015), whose z factors each process takes
// from its global planes; an even grid, so that its Nyquist planes are in play.
TEST(FftMpi, DistributedWillotOperatorGivesTheSingleProcessTensor) {
  const MaterialGrid g = random_grid(12, 10, 14, 29);
  SolverSettings a = settings(Scheme::eyre_milton, false), b = settings(Scheme::eyre_milton, true);
  a.green = b.green = GreenOperator::willot;
  EXPECT_LT(relative_difference(homogenise(g, b, LoadSet::all).C, homogenise(g, a, LoadSet::all).C), 1e-10);
}

TEST(FftMpi, DistributedStressLoadingGivesTheSingleProcessCompliance) {
  const MaterialGrid g = composite_grid();
  for (bool single_field : {false, true}) {
    SolverSettings a = settings(Scheme::eyre_milton, false), b = settings(Scheme::eyre_milton, true);
    a.single_field = b.single_field = single_field;
    const Homogenisation alone = homogenise(g, a, LoadSet::uniaxial, 2);
    const Homogenisation spread = homogenise(g, b, LoadSet::uniaxial, 2);
    for (int i = 0; i < 6; ++i)
      EXPECT_NEAR(spread.compliance_column[i], alone.compliance_column[i], 1e-10 * std::abs(alone.compliance_column[2]))
          << "component " << i << (single_field ? ", one field" : ", two fields");
  }
}

TEST(FftMpi, EachProcessHoldsItsShareOfTheFields) {
  const MaterialGrid g = random_grid(16, 16, 32, 5);
  Homogeniser alone(g, settings(Scheme::eyre_milton, false));
  Homogeniser spread(g, settings(Scheme::eyre_milton, true));
  // The fields are distributed; the phase array (1 byte per voxel) is on every process.
  const double ranks = g_mpi->size();
  const double phases = static_cast<double>(g.phase.size());
  const double share = (static_cast<double>(alone.bytes()) - phases) / ranks + phases;
  EXPECT_LT(static_cast<double>(spread.bytes()), 1.1 * share);
  EXPECT_LT(static_cast<double>(spread.bytes()), 0.6 * static_cast<double>(alone.bytes()));
}

TEST(FftMpi, GatheredLocalFieldsAreTheSingleProcessFields) {
  const MaterialGrid g = composite_grid();
  FftSettings alone, spread;
  alone.solver = settings(Scheme::eyre_milton, false);
  spread.solver = settings(Scheme::eyre_milton, true);
  const LocalFields a = solve_local_fields(g, alone);
  const LocalFields b = solve_local_fields(g, spread);
  if (g_mpi->rank() != 0) {
    EXPECT_TRUE(b.stress.empty());  // only process 0 holds the whole field
    return;
  }
  ASSERT_EQ(b.stress.size(), a.stress.size());
  ASSERT_EQ(b.strain.size(), a.strain.size());
  double stress_scale = 0, strain_scale = 0, stress_diff = 0, strain_diff = 0;
  for (std::size_t i = 0; i < a.stress.size(); ++i) {
    stress_scale = std::max(stress_scale, double(std::abs(a.stress[i])));
    strain_scale = std::max(strain_scale, double(std::abs(a.strain[i])));
    stress_diff = std::max(stress_diff, double(std::abs(a.stress[i] - b.stress[i])));
    strain_diff = std::max(strain_diff, double(std::abs(a.strain[i] - b.strain[i])));
  }
  EXPECT_LT(stress_diff, 1e-6 * stress_scale);  // float32 fields
  EXPECT_LT(strain_diff, 1e-6 * strain_scale);
}

int main(int argc, char** argv) {
  ::testing::InitGoogleTest(&argc, argv);
  parallel::MpiSession mpi(argc, argv);
  g_mpi = &mpi;
  return RUN_ALL_TESTS();
}
