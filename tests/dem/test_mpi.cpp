// The DEM's PETSc solves on several processes, run by ctest under mpiexec -n 2: every process
// holds the model and runs the same conjugate gradients; the rows of PETSc's matrix and its
// multigrid V-cycle are distributed. The distributed solves must give what the factor gives on
// one process, and the quasi-static path on top of them the path of one process.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "delamination_util.hpp"
#include "dem_run_util.hpp"
#include "dem_test_util.hpp"
#include "sfrc/dem/solvers/linear_static.hpp"
#include "sfrc/parallel/processes.hpp"

using namespace sfrc;
using namespace sfrc::dem;
using namespace sfrc::dem::test;

namespace {

const parallel::MpiSession* g_mpi = nullptr;

const BeamLaw kLaw{10e9, 0.5, 0.3};
constexpr double kR = 0.5e-3;

// Every process waits for the others (a sum over them is a collective step).
void barrier() {
  double token = 0;
  g_mpi->processes().sum(&token, 1);
}

}  // namespace

TEST(DemMpi, RunsOnSeveralProcesses) {
  ASSERT_TRUE(g_mpi->active()) << "run under mpiexec -n 2 (ctest does)";
  EXPECT_GE(g_mpi->size(), 2);
}

// A block pulled at one face, with a point force and moment inside, in a configuration away
// from the reference one: the distributed GAMG's solution is the factor's.
TEST(DemMpi, DistributedGamgSolvesThePulledBlockAsTheFactor) {
  const Model m = turned_block(kR, kLaw);
  const LinearSolution direct = solve_pulled_block(m, kR, LinearSettings::Method::direct);
  const LinearSolution gamg = solve_pulled_block(m, kR, LinearSettings::Method::petsc);
  EXPECT_LT(max_difference(gamg.u, direct.u), 1e-6 * max_abs(direct.u));
  EXPECT_LT(max_difference(gamg.theta, direct.theta), 1e-6 * max_abs(direct.theta));
  EXPECT_LT(max_difference(gamg.reactions, direct.reactions), 1e-6 * max_abs(direct.reactions));
}

// A clamped chain with a tip load: the cantilever of beam theory, P L^3 / (3 E I).
TEST(DemMpi, DistributedGamgGivesTheCantileverOfBeamTheory) {
  const std::size_t n = 21;
  const Model m = chain(n, kR, kLaw);
  const Boundary b = clamped_first_particle();
  const double P = 1e-3, L = 2 * kR * static_cast<double>(n - 1), a = kLaw.r * kR;
  const double I = M_PI * a * a * a * a / 4;
  std::vector<double> loads(6 * n, 0.0);
  loads[6 * (n - 1) + uy] = P;
  LinearSettings s;
  s.method = LinearSettings::Method::petsc;
  s.tolerance = 1e-12;
  s.balance_tolerance = 1e-9;
  const LinearSolution sol = solve_linear(m, b, b.displacements(1.0), loads, s);
  const double want = P * L * L * L / (3 * kLaw.E * I);
  EXPECT_NEAR(sol.u[3 * (n - 1) + 1], want, 1e-7 * want);
}

// The quasi-static DCB to the first growth of its crack, the kept K0 preconditioned by the
// distributed GAMG: the path of the updated matrix with the factor on one process (force,
// crack length and dissipated energy at the end, as the one-process test asks).
TEST(DemMpi, QuasiStaticDcbOnTwoProcessesFollowsTheOneProcessPath) {
  if (g_mpi->rank() == 0) qs_specimen();  // made once, then read by every process
  barrier();
  const std::string settings = "{control: dissipation, increments: 10, max_iterations: 60, matrix: ";
  const std::string rank = std::to_string(g_mpi->rank());
  const std::string alone = temp_path("dcb_mpi_updated_" + rank + ".h5");
  const std::string spread = temp_path("dcb_mpi_petsc_" + rank + ".h5");
  run(short_scene("solver: quasi-static\nlinear: {solver: direct}\nquasi_static: " + settings + "updated}"),
      {qs_specimen()}, alone);
  run(short_scene("solver: quasi-static\nlinear: {solver: petsc}\nquasi_static: " + settings + "preconditioned}"),
      {qs_specimen()}, spread);
  const DcbRun a = read_dcb(alone), b = read_dcb(spread);
  ASSERT_GT(a.a.back(), a.a0 + 0.5e-3);  // the crack has grown by a link or two
  EXPECT_NEAR(b.d.back(), a.d.back(), 1e-12);
  EXPECT_NEAR(b.F.back(), a.F.back(), 1e-3 * a.F.back());
  EXPECT_NEAR(b.a.back(), a.a.back(), 1e-9);
  EXPECT_NEAR(b.diss.back(), a.diss.back(), 1e-3 * a.diss.back());
}

int main(int argc, char** argv) {
  ::testing::InitGoogleTest(&argc, argv);
  parallel::MpiSession mpi(argc, argv);
  g_mpi = &mpi;
  return RUN_ALL_TESTS();
}
