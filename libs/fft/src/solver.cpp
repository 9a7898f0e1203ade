#include "sfrc/fft/solver.hpp"

#include <omp.h>

#include <chrono>
#include <cmath>
#include <limits>

#include "sfrc/core/error.hpp"
#include "sfrc/core/log.hpp"
#include "sfrc/core/progress.hpp"

namespace sfrc::fft {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

double norm6(const std::array<double, 6>& a) {
  double s = 0;
  for (double x : a) s += x * x;
  return std::sqrt(s);
}

// Sum over voxels of f(a_p, b_p) per z plane, then over the whole grid's planes in order
// (independent of the threads and of the processes).
template <class F>
double reduce(const TensorField& a, const TensorField& b, const parallel::Processes& processes, F f) {
  const auto& s = a.shape();
  const std::size_t nx = s.n[0], ny = s.n[1], local_nz = s.local_nz(), px = s.padded_x();
  std::vector<double> plane(s.n[2], 0.0);
#pragma omp parallel for schedule(static)
  for (std::size_t k = 0; k < local_nz; ++k) {
    double sum = 0;
    for (int c = 0; c < 6; ++c) {
      const double* x = a.component(c);
      const double* y = b.component(c);
      for (std::size_t j = 0; j < ny; ++j) {
        const std::size_t row = (k * ny + j) * px;
        for (std::size_t i = 0; i < nx; ++i) sum += f(x[row + i], y[row + i]);
      }
    }
    plane[s.z_begin + k] = sum;
  }
  processes.sum(plane.data(), plane.size());
  double total = 0;
  for (double p : plane) total += p;
  return total;
}

// y <- y + alpha x (all voxels and components, padding included: it stays zero).
void axpy(double alpha, const TensorField& x, TensorField& y) {
  const std::size_t n = x.doubles();
  const double* xp = x.component(0);
  double* yp = y.component(0);
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < n; ++i) yp[i] += alpha * xp[i];
}

void set_mean(TensorField& spectrum, const std::array<double, 6>& mean) {
  if (!spectrum.shape().holds_zero_frequency()) return;
  for (int c = 0; c < 6; ++c) spectrum.spectrum(c)[0] = mean[c];
}

const parallel::Processes& processes_of(const SolverSettings& s) {
  return s.processes && s.processes->count() > 1 ? *s.processes : parallel::one_process();
}

void check_finite(double r, const std::string& what) {
  if (!std::isfinite(r))
    throw Error(ErrorContext{"", "scheme", what, "a convergent scheme for this contrast (try scheme: cg)"},
                "the iteration diverged (a non-finite residual); nothing was written");
}

}  // namespace

Homogeniser::Homogeniser(const MaterialGrid& grid, const SolverSettings& s)
    : grid_(grid), settings_(s), processes_(&processes_of(s)),
      slab_(processes_->count() > 1 ? mpi_slab(grid.shape) : grid.shape), range_(stiffness_eigenvalue_range(grid, *processes_)),
      projector_(slab_, grid.spacing, s.green, *processes_) {
  // The pointwise and Fourier passes use as many OpenMP threads as FFTW (docs/benchmarks.md:
  // two threads give 1.8x on a quiet 2-core machine, nothing when a core is taken).
  omp_set_num_threads(std::max(1, s.threads));
  if (grid.phase.size() % (grid.shape.n[0] * grid.shape.n[1]) != 0 || grid.planes() > grid.shape.n[2] ||
      (!grid.fibre_fraction.empty() && grid.fibre_fraction.size() != grid.phase.size()))
    throw Error("material grid: the phase array does not match the grid size");
  const double lo = range_[0], hi = range_[1];
  if (!(hi > 0)) throw Error(ErrorContext{"", "materials", "", "at least one phase with stiffness"}, "every phase has zero stiffness");
  switch (s.scheme) {
    case Scheme::eyre_milton:
      // With pores the range starts at the smallest nonzero eigenvalue; the pore voxels then
      // have |Y| = 1 and the rate tends to 1 (CG is the better choice there).
      c0_ = s.reference > 0 ? s.reference : std::sqrt(lo * hi);
      map_ = std::make_unique<PointwiseMap>(grid, [c0 = c0_](double c) { return (c - c0) / (c + c0); }, slab_, *processes_);
      break;
    case Scheme::basic:
      c0_ = s.reference > 0 ? s.reference : 0.5 * (lo + hi);
      map_ = std::make_unique<PointwiseMap>(grid, [c0 = c0_](double c) { return c - c0; }, slab_, *processes_);
      break;
    case Scheme::conjugate_gradient:
      c0_ = 0.0;
      map_ = std::make_unique<PointwiseMap>(grid, [](double c) { return c; }, slab_, *processes_);
      break;
  }
  const int count = s.scheme == Scheme::conjugate_gradient ? 4 : (s.single_field ? 1 : 2);
  for (int i = 0; i < count; ++i) fields_.emplace_back(slab_);
  const bool distributed = processes_->count() > 1;
  engine_ = distributed ? make_fftw_mpi_engine(slab_, fields_[0], s.planning, s.threads, s.wisdom_file)
                        : make_fftw_engine(grid.shape, fields_[0], s.planning, s.threads, s.wisdom_file);
  if (s.fused_passes && s.scheme != Scheme::conjugate_gradient && !distributed)
    split_ = std::make_unique<SplitTransforms>(grid.shape, s.planning, s.threads, s.wisdom_file, s.lines_per_block);
}

Homogeniser::~Homogeniser() = default;

double Homogeniser::theoretical_rate() const {
  const double k = range_[1] / std::max(range_[0], 1e-300);
  switch (settings_.scheme) {
    case Scheme::eyre_milton: return (std::sqrt(k) - 1) / (std::sqrt(k) + 1);
    case Scheme::basic: return (k - 1) / (k + 1);
    case Scheme::conjugate_gradient: return (std::sqrt(k) - 1) / (std::sqrt(k) + 1);
  }
  return 1.0;
}

std::size_t Homogeniser::bytes() const {
  std::size_t b = map_->bytes() + grid_.phase.size() + grid_.fibre_fraction.size() * sizeof(float);
  for (const auto& f : fields_) b += f.bytes();
  if (split_) b += split_->bytes();
  return b;
}

std::string Homogeniser::residual_name() const {
  if (settings_.scheme == Scheme::conjugate_gradient) return "|r| / |b| (CG residual: equilibrium)";
  if (settings_.single_field) return "relative change of the mean stress";
  return "relative change of the iterate (incompatibility + disequilibrium)";
}

bool Homogeniser::has_fields() const { return fields_.size() >= 2; }

SolveResult Homogeniser::solve(const LoadCase& load) {
  const auto t0 = std::chrono::steady_clock::now();
  SolveResult r = settings_.scheme == Scheme::conjugate_gradient ? solve_cg(load) : solve_polarisation(load);
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (!r.converged)
    spdlog::warn("{}: not converged after {} iterations (residual {:.3g}, tolerance {:.3g})", load.name, r.iterations,
                 r.residuals.empty() ? kNaN : r.residuals.back(), settings_.tolerance);
  return r;
}

SolveResult Homogeniser::solve_polarisation(const LoadCase& load) {
  const bool em = settings_.scheme == Scheme::eyre_milton;
  const double c0 = c0_, N = static_cast<double>(grid_.shape.voxels());
  SolveResult res;
  res.name = load.name;
  std::array<double, 6> E = load.strain;
  bool mixed = false;
  for (int c = 0; c < 6; ++c)
    if (load.stress_controlled[c]) {
      mixed = true;
      E[c] = load.stress[c] / c0;  // first guess
    }
  TensorField& A = fields_[0];
  // Start from the uniform strain E: eps = E (basic) or q = (C + c0) E (EM, so that a
  // homogeneous grid is solved by the first iteration).
  A.fill(E);
  if (em) PointwiseMap(grid_, [c0](double c) { return c + c0; }, slab_, *processes_).apply(A, A, nullptr, nullptr);
  const double rate = theoretical_rate();
  const int predicted = rate < 1 ? static_cast<int>(std::ceil(std::log(settings_.tolerance) / std::log(rate))) : 0;
  Progress progress("FFT " + load.name, std::min(settings_.max_iterations, std::max(predicted, 1)));
  std::array<double, 6> previous_stress{};
  // Two fields: A holds the iterate x_k, B the previous one. The pointwise pass of iteration k
  // writes M x_k into B and, on the way, measures |x_k - x_k-1| (the residual of step k - 1).
  // A converged state is detected one pass late, with M x_k already in B for the final stress.
  bool converged = false;
  // Fused passes: a field between the sweeps holds x-y spectra (SplitTransforms); per field, 0
  // when it is in real space, else the factor its inverse plane transform needs (1 after a line
  // sweep, whose 1/N scaling covers it; 1/(nx ny) fresh from a plane sweep).
  std::array<double, 2> xy_spectral{0.0, 0.0};
  const double plane_scale = 1.0 / double(grid_.shape.n[0] * grid_.shape.n[1]);
  std::vector<PointwiseMap::PlaneSums> plane_sums(split_ ? grid_.shape.n[2] : 0);
  std::vector<std::vector<double>> scratch(split_ ? static_cast<std::size_t>(split_->threads()) : 0);
  for (auto& v : scratch) v.resize(map_->scratch_doubles());
  for (int it = 1; it <= settings_.max_iterations + 1; ++it) {
    TensorField& X = fields_[0];
    TensorField& T = settings_.single_field ? fields_[0] : fields_[1];
    const bool compare = !settings_.single_field && it > 1;
    std::array<double, 6> mean_x{}, mean_t{};
    double change2 = 0, norm2 = 0;
    if (split_) {
      // Sweep 1 (planes): x_k in real space, T <- F_xy(M x_k), the means and |x_k - x_k-1| on the way.
      using Input = SplitTransforms::Input;
      const Input input = xy_spectral[0] == 0.0 ? Input::real : settings_.single_field ? Input::spectral : Input::spectral_keep_real;
      const std::size_t plane = grid_.shape.n[1] * grid_.shape.padded_x();
      std::fill(plane_sums.begin(), plane_sums.end(), PointwiseMap::PlaneSums{});
      split_->plane_pass(X, input, &T, [&](std::size_t k, int thread, const double* const in[6], double* const out[6]) {
        const double* prev[6];
        for (int c = 0; c < 6; ++c) prev[c] = T.component(c) + k * plane;  // x_k-1, real
        map_->apply_plane(k, in, out, compare ? prev : nullptr, plane_sums[k], scratch[thread].data());
      });
      xy_spectral[0] = settings_.single_field ? plane_scale : 0.0;
      xy_spectral[settings_.single_field ? 0 : 1] = plane_scale;
      const PointwiseMap::PlaneSums total = PointwiseMap::total(plane_sums);
      for (int c = 0; c < 6; ++c) {
        mean_x[c] = total[c] / N;
        mean_t[c] = total[6 + c] / N;
      }
      change2 = total[12];
      norm2 = total[13];
    } else if (settings_.single_field || it == 1) {
      map_->apply(X, T, &mean_x, &mean_t);
    } else {
      map_->apply_and_compare(X, T, &mean_x, &mean_t, change2, norm2);
    }
    // EM: sigma = (q + tau)/2, eps = (q - tau)/(2 c0). Basic: sigma = tau + c0 eps.
    std::array<double, 6> sigma{}, eps{};
    for (int c = 0; c < 6; ++c) {
      sigma[c] = em ? 0.5 * (mean_x[c] + mean_t[c]) : mean_t[c] + c0 * mean_x[c];
      eps[c] = em ? (mean_x[c] - mean_t[c]) / (2 * c0) : mean_x[c];
    }
    double stress_error = 0;
    std::array<double, 6> miss{};
    if (mixed) {
      for (int c = 0; c < 6; ++c)
        if (load.stress_controlled[c]) miss[c] = load.stress[c] - sigma[c];
      stress_error = norm6(miss) / std::max(norm6(load.stress), 1e-300);
    }
    if (it > 1) {
      double residual;
      if (settings_.single_field) {
        std::array<double, 6> d{};
        for (int c = 0; c < 6; ++c) d[c] = sigma[c] - previous_stress[c];
        residual = norm6(d) / std::max(norm6(sigma), 1e-300);
      } else {
        residual = norm2 > 0 ? std::sqrt(change2 / norm2) : (change2 > 0 ? 1.0 : 0.0);
      }
      residual = std::max(residual, stress_error);
      check_finite(residual, load.name);
      res.residuals.push_back(residual);
      res.iterations = it - 1;
      res.mean_stress = sigma;
      res.mean_strain = eps;
      progress.update(it - 1, fmt::format("residual {:.2e}", residual));
      if (residual < settings_.tolerance) {
        converged = true;
        break;
      }
      if (it > settings_.max_iterations) break;
    }
    previous_stress = sigma;
    if (mixed)
      for (int c = 0; c < 6; ++c)
        if (load.stress_controlled[c]) E[c] += miss[c] / c0;
    // EM (Eyre & Milton 1999): q_hat = tau_hat - 2 P tau_hat, q_hat(0) = tau_hat(0) + 2 c0 E.
    // Basic (Moulinec & Suquet 1998): eps_hat = -P tau_hat / c0, eps_hat(0) = E.
    const double a = em ? 1.0 : 0.0, b = em ? -2.0 : -1.0 / c0;
    std::array<double, 6> mean_new{};
    for (int c = 0; c < 6; ++c) mean_new[c] = em ? mean_t[c] + 2 * c0 * E[c] : E[c];
    if (split_) {
      // Sweep 2 (z lines): F_z, the projection, the new mean, inverse F_z.
      split_->line_pass(T, [&](std::size_t ky, std::size_t kx0, std::size_t count, std::complex<double>* const block[6]) {
        projector_.combine_block(ky, kx0, count, block, 1.0 / N, a, b);
        if (ky == 0 && kx0 == 0)
          for (int c = 0; c < 6; ++c) block[c][0] = mean_new[c];
      });
      xy_spectral[settings_.single_field ? 0 : 1] = 1.0;
    } else {
      engine_->forward(T);
      projector_.combine(T, 1.0 / N, a, b);
      set_mean(T, mean_new);
      engine_->backward(T);
    }
    if (!settings_.single_field) {
      std::swap(fields_[0], fields_[1]);
      std::swap(xy_spectral[0], xy_spectral[1]);
    }
  }
  // Both fields back in real space.
  for (std::size_t f = 0; f < fields_.size() && f < 2; ++f)
    if (xy_spectral[f] != 0.0) split_->inverse_planes(fields_[f], xy_spectral[f]);
  res.converged = converged;
  progress.finish(fmt::format("{} iterations, residual {:.2e}", res.iterations,
                              res.residuals.empty() ? 0.0 : res.residuals.back()));
  last_E_ = E;
  // Equilibrium of the final stress field: fields_[1] holds M x for x = fields_[0].
  if (!settings_.single_field) {
    TensorField& X = fields_[0];
    TensorField& S = fields_[1];
    axpy(em ? 1.0 : c0, X, S);  // EM: q + tau = 2 sigma; basic: tau + c0 eps = sigma
    engine_->forward(S);
    res.equilibrium = projector_.equilibrium_residual(S);
    // Restore M x in S, so that local_fields() finds the state as it was.
    engine_->backward(S);
    const double inv = 1.0 / N;
    double* sp = S.component(0);
    const double* xp = X.component(0);
    const std::size_t total = X.doubles();
    for (std::size_t i = 0; i < total; ++i) sp[i] = sp[i] * inv - (em ? 1.0 : c0) * xp[i];
  } else {
    res.equilibrium = kNaN;  // one field: not measured (it would cost the iterate)
  }
  return res;
}

SolveResult Homogeniser::solve_cg(const LoadCase& load) {
  for (int c = 0; c < 6; ++c)
    if (load.stress_controlled[c])
      throw Error(ErrorContext{"", "load", "uniaxial", "all or normal with scheme cg"},
                  "the conjugate-gradient scheme takes strain loading only");
  const double N = static_cast<double>(grid_.shape.voxels());
  SolveResult res;
  res.name = load.name;
  TensorField& x = fields_[0];
  TensorField& r = fields_[1];
  TensorField& p = fields_[2];
  TensorField& Ap = fields_[3];
  const std::array<double, 6> zero{};
  // Project a field onto compatible zero-mean fields: y <- P y.
  auto project = [&](TensorField& y) {
    engine_->forward(y);
    projector_.combine(y, 1.0 / N, 0.0, 1.0);
    set_mean(y, zero);
    engine_->backward(y);
  };
  // b = -P C E
  r.fill(load.strain);
  map_->apply(r, r, nullptr, nullptr);
  project(r);
  const std::size_t n = r.doubles();
  {
    double* rp = r.component(0);
#pragma omp parallel for schedule(static)
    for (std::size_t i = 0; i < n; ++i) rp[i] = -rp[i];
  }
  x.fill(zero);
  std::copy(r.component(0), r.component(0) + n, p.component(0));
  double rr = reduce(r, r, *processes_, [](double a, double) { return a * a; });
  const double bnorm = std::sqrt(rr);
  const double rate = theoretical_rate();
  const int predicted = rate < 1 ? static_cast<int>(std::ceil(std::log(settings_.tolerance) / std::log(rate))) : 0;
  Progress progress("FFT " + load.name, std::min(settings_.max_iterations, std::max(predicted, 1)));
  double residual = bnorm > 0 ? 1.0 : 0.0;
  if (!(bnorm > 1e-300 * std::max(1.0, norm6(load.strain)) * std::max(range_[1], 1.0))) {
    res.converged = true;
    residual = 0.0;
  }
  for (int it = 1; !res.converged && it <= settings_.max_iterations; ++it) {
    map_->apply(p, Ap, nullptr, nullptr);
    project(Ap);
    const double pAp = reduce(p, Ap, *processes_, [](double a, double b) { return a * b; });
    check_finite(pAp, load.name);
    if (!(pAp > 0)) {
      residual = std::sqrt(rr) / bnorm;
      break;  // p in the null space (pores): nothing more to gain
    }
    const double alpha = rr / pAp;
    axpy(alpha, p, x);
    axpy(-alpha, Ap, r);
    const double rr_new = reduce(r, r, *processes_, [](double a, double) { return a * a; });
    residual = std::sqrt(rr_new) / bnorm;
    check_finite(residual, load.name);
    res.residuals.push_back(residual);
    res.iterations = it;
    progress.update(it, fmt::format("residual {:.2e}", residual));
    if (residual < settings_.tolerance) {
      res.converged = true;
      break;
    }
    const double beta = rr_new / rr;
    rr = rr_new;
    // p <- r + beta p
    double* pp = p.component(0);
    const double* rp = r.component(0);
#pragma omp parallel for schedule(static)
    for (std::size_t i = 0; i < n; ++i) pp[i] = rp[i] + beta * pp[i];
  }
  progress.finish(fmt::format("{} iterations, residual {:.2e}", res.iterations, residual));
  if (res.residuals.empty()) res.residuals.push_back(residual);
  // eps = E + x; sigma = C eps
  TensorField& eps = r;
  eps.fill(load.strain);
  axpy(1.0, x, eps);
  std::array<double, 6> me{}, ms{};
  map_->apply(eps, Ap, &me, &ms);
  res.mean_strain = me;
  res.mean_stress = ms;
  engine_->forward(Ap);
  res.equilibrium = projector_.equilibrium_residual(Ap);
  last_E_ = load.strain;
  return res;
}

void Homogeniser::local_fields(TensorField& strain, TensorField& stress) {
  // Recompute from the state of the last solve.
  const std::size_t n = fields_[0].doubles();
  if (settings_.scheme == Scheme::conjugate_gradient) {
    strain.fill(last_E_);
    axpy(1.0, fields_[0], strain);
    map_->apply(strain, stress, nullptr, nullptr);
    return;
  }
  if (!has_fields()) throw Error("local fields need two fields: set memory: two-fields");
  const bool em = settings_.scheme == Scheme::eyre_milton;
  const double* tau = fields_[1].component(0);  // M x of the final state
  std::copy(tau, tau + n, stress.component(0));
  const double* x = fields_[0].component(0);
  double* s = stress.component(0);
  double* e = strain.component(0);
  for (std::size_t i = 0; i < n; ++i) {
    if (em) {
      e[i] = (x[i] - s[i]) / (2 * c0_);
      s[i] = 0.5 * (x[i] + s[i]);
    } else {
      e[i] = x[i];
      s[i] = s[i] + c0_ * x[i];
    }
  }
}

Homogenisation homogenise(const MaterialGrid& grid, const SolverSettings& settings, LoadSet set, int axis) {
  const auto t0 = std::chrono::steady_clock::now();
  Homogeniser h(grid, settings);
  Homogenisation out;
  out.set = set;
  out.axis = axis;
  out.c0 = h.reference_stiffness();
  out.contrast = h.contrast();
  static const char* names[6] = {"xx", "yy", "zz", "yz", "xz", "xy"};
  Mat6 Cm{};
  for (auto& row : Cm) row.fill(kNaN);
  out.C = Cm;  // NaN where the load set does not determine it
  if (set == LoadSet::uniaxial) {
    LoadCase load;
    load.name = std::string("uniaxial ") + "xyz"[axis];
    load.stress_controlled.fill(true);
    load.stress[axis] = 1e-3 * std::max(out.c0, 1.0);  // small, scale-free
    const SolveResult r = h.solve(load);
    // Column `axis` of the compliance, Voigt (engineering shear strains): eps_i / Sigma.
    for (int i = 0; i < 6; ++i) out.compliance_column[i] = r.mean_strain[i] * (i < 3 ? 1.0 : std::sqrt(2.0)) / load.stress[axis];
    out.cases.push_back(r);
  } else {
    const int cases = set == LoadSet::all ? 6 : 3;
    for (int j = 0; j < cases; ++j) {
      LoadCase load;
      load.name = names[j];
      load.strain[j] = 1e-3;  // Mandel unit strain, scaled
      const SolveResult r = h.solve(load);
      for (int i = 0; i < 6; ++i) {
        Cm[i][j] = r.mean_stress[i] / 1e-3;
        if (set == LoadSet::normal) Cm[j][i] = Cm[i][j];  // symmetry fills the coupling rows
      }
      out.cases.push_back(r);
    }
    if (set == LoadSet::all)  // symmetrise (the exact operator is symmetric; rounding is not)
      for (int i = 0; i < 6; ++i)
        for (int j = i + 1; j < 6; ++j) Cm[i][j] = Cm[j][i] = 0.5 * (Cm[i][j] + Cm[j][i]);
    out.C = mandel_to_voigt(Cm);
  }
  out.bytes = h.bytes();
  out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return out;
}

std::vector<std::pair<std::string, double>> named_constants(const Homogenisation& h) {
  std::vector<std::pair<std::string, double>> out;
  if (h.set == LoadSet::all) {
    const EngineeringConstants e = engineering_constants(h.C);
    out = {{"E11", e.E11}, {"E22", e.E22}, {"E33", e.E33}, {"nu12", e.nu12}, {"nu13", e.nu13},
           {"nu23", e.nu23}, {"G12", e.G12}, {"G13", e.G13}, {"G23", e.G23}};
  } else if (h.set == LoadSet::normal) {
    // Invert the 3x3 normal block (normal-shear coupling is neglected here; it is ~1e-3 of C11).
    Mat6 c6 = identity6();
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) c6[i][j] = h.C[i][j];
    const Mat6 s = inverse6(c6);
    out = {{"E11", 1 / s[0][0]}, {"E22", 1 / s[1][1]}, {"E33", 1 / s[2][2]},
           {"nu12", -s[0][1] / s[0][0]}, {"nu13", -s[0][2] / s[0][0]}, {"nu23", -s[1][2] / s[1][1]}};
  } else {
    const int a = h.axis, b = (a + 1) % 3, c = (a + 2) % 3;
    const auto& S = h.compliance_column;
    const std::string ia = std::to_string(a + 1), ib = std::to_string(b + 1), ic = std::to_string(c + 1);
    out = {{"E" + ia + ia, 1 / S[a]}, {"nu" + ia + ib, -S[b] / S[a]}, {"nu" + ia + ic, -S[c] / S[a]}};
  }
  return out;
}

}  // namespace sfrc::fft
