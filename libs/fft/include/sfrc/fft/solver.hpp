#pragma once
// FFT homogenisation of linear elasticity on a periodic voxel grid (paper sec. 3.4).
// Schemes (all with the reference medium C0 = c0 I, see green.hpp):
// - eyre-milton (default; Eyre & Milton 1999, Eur. Phys. J. AP 6:41): iterate on
//   q = (C + C0) eps: tau = Y q with Y = (C - c0)(C + c0)^-1, q_hat = tau_hat - 2 P tau_hat
//   (xi != 0), q_hat(0) = tau_hat(0) + 2 c0 E. c0 = sqrt(l_min l_max) over the stiffness
//   eigenvalues, rate (sqrt k - 1)/(sqrt k + 1), k = l_max / l_min.
// - basic (Moulinec & Suquet 1998): eps_hat = -P ((C - c0) eps)_hat / c0, c0 = (l_min + l_max)/2,
//   rate (k - 1)/(k + 1).
// - cg (Zeman et al. 2010, J. Comput. Phys. 229:8065): conjugate gradients on P C eps = 0 over
//   compatible fields; no reference medium; 4 fields.
// The change of the EM iterate measures exactly the incompatibility of eps and the
// disequilibrium of sigma: q_k+1 - q_k = -2 c0 (I - P) eps_hat - 2 P sigma_hat (orthogonal parts).
#include <array>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "sfrc/core/elasticity.hpp"
#include "sfrc/fft/engine.hpp"
#include "sfrc/fft/green.hpp"
#include "sfrc/fft/material_grid.hpp"
#include "sfrc/fft/split_transforms.hpp"

namespace sfrc::fft {

enum class Scheme { eyre_milton, basic, conjugate_gradient };

struct SolverSettings {
  Scheme scheme = Scheme::eyre_milton;
  GreenOperator green = GreenOperator::continuous;
  double tolerance = 1e-6;      // relative, on the scheme's residual (see residual_name())
  int max_iterations = 1000;
  bool single_field = false;    // EM and basic: one field; stop on the change of the mean stress
  int threads = 1;
  Planning planning = Planning::estimate;
  std::string wisdom_file;
  double reference = 0.0;       // c0 in Pa; 0: the scheme's optimum
  // EM and basic: each iteration as two fused sweeps (x-y planes: inverse transforms, pointwise
  // map, forward transforms; z lines: transforms and projection; split_transforms.hpp) instead
  // of 3-d transforms plus separate passes. Same iterates up to rounding.
  bool fused_passes = true;
  std::size_t lines_per_block = 0;  // of the fused line sweep; 0: the default (>= 32)
  // Several processes (parallel::MpiSession::processes(), count > 1): the grid is distributed over them
  // in FFTW-MPI z slabs, every process holding the whole material grid. The fused sweeps need
  // whole z lines: a distributed solve uses the 3-d transforms instead.
  const parallel::Processes* processes = nullptr;
};

// A macroscopic load: strain E (Mandel), with some components stress-controlled instead
// (mixed loading; the mean strain is updated each iteration, E += (Sigma - sigma_mean)/c0).
struct LoadCase {
  std::string name;
  std::array<double, 6> strain{};
  std::array<bool, 6> stress_controlled{};
  std::array<double, 6> stress{};
};

struct SolveResult {
  std::string name;
  std::array<double, 6> mean_strain{}, mean_stress{};  // Mandel
  int iterations = 0;
  bool converged = false;
  std::vector<double> residuals;
  double equilibrium = 0.0;  // RMS of div sigma in Fourier space over |mean sigma| at the end
  double seconds = 0.0;
};

class Homogeniser {
 public:
  Homogeniser(const MaterialGrid& grid, const SolverSettings& settings);
  ~Homogeniser();
  SolveResult solve(const LoadCase& load);

  double reference_stiffness() const { return c0_; }
  double contrast() const { return range_[1] / range_[0]; }
  double theoretical_rate() const;
  std::size_t bytes() const;  // fields, maps and plans' data
  std::string residual_name() const;
  // Local fields of the last solve (Mandel, padded layout) when two or more fields are kept.
  bool has_fields() const;
  // The fields are this process's slab: construct them with slab().
  void local_fields(TensorField& strain, TensorField& stress);
  const GridShape& slab() const { return slab_; }

 private:
  SolveResult solve_polarisation(const LoadCase& load);  // EM and basic
  SolveResult solve_cg(const LoadCase& load);
  const MaterialGrid& grid_;
  SolverSettings settings_;
  const parallel::Processes* processes_;
  GridShape slab_;  // this process's planes of the grid (all of them on one process)
  std::array<double, 2> range_{};
  double c0_ = 0.0;
  Projector projector_;
  std::vector<TensorField> fields_;
  std::unique_ptr<FftEngine> engine_;
  std::unique_ptr<SplitTransforms> split_;  // fused passes (EM and basic)
  std::unique_ptr<PointwiseMap> map_;  // Y (EM), C - c0 (basic), C (CG)
  std::array<double, 6> last_E_{};
};

// Which load cases make the effective stiffness.
enum class LoadSet { all, normal, uniaxial };

struct Homogenisation {
  Mat6 C{};  // Voigt; NaN where the load set does not determine it
  std::array<double, 6> compliance_column{};  // uniaxial: column `axis` of the compliance (Voigt)
  std::vector<SolveResult> cases;
  int axis = 0;  // for LoadSet::uniaxial
  LoadSet set = LoadSet::all;
  double seconds = 0.0;
  std::size_t bytes = 0;
  double c0 = 0.0, contrast = 0.0;
};

// Six unit strains (all), three normal ones (normal: C's normal block and normal-shear
// coupling), or one uniaxial stress along `axis` (E and the two Poisson ratios of that axis).
Homogenisation homogenise(const MaterialGrid& grid, const SolverSettings& settings, LoadSet set, int axis = 0);

// The engineering constants a load set determines, named as in files of kind effective:
// all nine (all); E11 E22 E33 nu12 nu13 nu23 (normal); E_aa, nu_ab, nu_ac of the axis (uniaxial).
std::vector<std::pair<std::string, double>> named_constants(const Homogenisation& h);

}  // namespace sfrc::fft
