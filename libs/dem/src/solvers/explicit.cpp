#include "sfrc/dem/solvers/explicit.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "sfrc/core/rng.hpp"
#include "sfrc/dem/bonds/bond_gather.hpp"
#include "sfrc/dem/model/state.hpp"
#include "sfrc/io/h5.hpp"

namespace sfrc::dem {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// Below this many particles a parallel loop costs more than it saves.
constexpr std::size_t kParallelParticles = 2048;

std::string seconds_text(double s) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.6g s", s);
  return buf;
}

// Largest eigenvalue of the symmetric tridiagonal matrix (a, b) by bisection on Sturm counts.
double tridiagonal_max_eigenvalue(const std::vector<double>& a, const std::vector<double>& b) {
  const std::size_t k = a.size();
  double lo = kInf, hi = -kInf;
  for (std::size_t i = 0; i < k; ++i) {
    const double r = (i > 0 ? std::fabs(b[i - 1]) : 0.0) + (i + 1 < k ? std::fabs(b[i]) : 0.0);
    lo = std::min(lo, a[i] - r);
    hi = std::max(hi, a[i] + r);
  }
  // count(x): eigenvalues below x.
  auto count = [&](double x) {
    int c = 0;
    double d = 1.0;
    for (std::size_t i = 0; i < k; ++i) {
      const double bb = i > 0 ? b[i - 1] * b[i - 1] : 0.0;
      d = a[i] - x - (i > 0 ? bb / d : 0.0);
      if (d == 0.0) d = 1e-300;
      if (d < 0) ++c;
    }
    return c;
  };
  for (int it = 0; it < 200 && hi - lo > 1e-14 * std::fabs(hi); ++it) {
    const double mid = 0.5 * (lo + hi);
    if (count(mid) >= static_cast<int>(k)) hi = mid;
    else lo = mid;
  }
  return hi;
}

// Lanczos estimate of the largest eigenvalue of M^-1/2 K M^-1/2 on the free DOFs.
double lanczos_lambda_max(const Model& model, const std::vector<std::uint8_t>& mask, int max_iterations,
                          int* iterations) {
  const Particles& p = model.particles;
  const std::size_t n = p.size(), n3 = 3 * n;
  std::vector<double> ism(n), isi(n);
  for (std::size_t i = 0; i < n; ++i) {
    ism[i] = 1.0 / std::sqrt(p.mass[i]);
    isi[i] = 1.0 / std::sqrt(p.inertia[i]);
  }
  auto zero_fixed = [&](std::vector<double>& t, std::vector<double>& r) {
    for (std::size_t i = 0; i < n; ++i)
      if (mask[i])
        for (int d = 0; d < 3; ++d) {
          if (mask[i] & (1u << d)) t[3 * i + d] = 0;
          if (mask[i] & (1u << (d + 3))) r[3 * i + d] = 0;
        }
  };
  std::vector<double> qt(n3), qr(n3), pt(n3, 0.0), pr(n3, 0.0), ut(n3), ur(n3), ft(n3), fr(n3);
  Rng rng(20120213);  // fixed: the estimate is deterministic
  for (std::size_t k = 0; k < n3; ++k) {
    qt[k] = rng.uniform(-1, 1);
    qr[k] = rng.uniform(-1, 1);
  }
  zero_fixed(qt, qr);
  auto dot6 = [&](const std::vector<double>& a1, const std::vector<double>& a2, const std::vector<double>& b1,
                  const std::vector<double>& b2) {
    double s = 0;
    for (std::size_t k = 0; k < n3; ++k) s += a1[k] * b1[k] + a2[k] * b2[k];
    return s;
  };
  double nq = std::sqrt(dot6(qt, qr, qt, qr));
  if (!(nq > 0)) {
    *iterations = 0;
    return 0.0;
  }
  for (std::size_t k = 0; k < n3; ++k) {
    qt[k] /= nq;
    qr[k] /= nq;
  }
  std::vector<double> alpha, beta;
  double previous = -1, estimate = 0, beta_prev = 0;
  int stable = 0, it = 0;
  for (it = 0; it < max_iterations; ++it) {
    for (std::size_t i = 0; i < n; ++i)
      for (int d = 0; d < 3; ++d) {
        ut[3 * i + d] = qt[3 * i + d] * ism[i];
        ur[3 * i + d] = qr[3 * i + d] * isi[i];
      }
    std::fill(ft.begin(), ft.end(), 0.0);
    std::fill(fr.begin(), fr.end(), 0.0);
    model.stiffness_product(ut.data(), ur.data(), -1.0, ft.data(), fr.data());  // +K u
    for (std::size_t i = 0; i < n; ++i)
      for (int d = 0; d < 3; ++d) {
        ft[3 * i + d] *= ism[i];
        fr[3 * i + d] *= isi[i];
      }
    zero_fixed(ft, fr);
    for (std::size_t k = 0; k < n3; ++k) {
      ft[k] -= beta_prev * pt[k];
      fr[k] -= beta_prev * pr[k];
    }
    const double a = dot6(ft, fr, qt, qr);
    for (std::size_t k = 0; k < n3; ++k) {
      ft[k] -= a * qt[k];
      fr[k] -= a * qr[k];
    }
    const double b = std::sqrt(dot6(ft, fr, ft, fr));
    alpha.push_back(a);
    estimate = tridiagonal_max_eigenvalue(alpha, beta);
    if (previous > 0 && std::fabs(estimate - previous) <= 1e-9 * estimate) {
      if (++stable >= 3) break;
    } else {
      stable = 0;
    }
    previous = estimate;
    if (!(b > 1e-12 * std::max(estimate, 1e-300))) break;  // invariant subspace: exact
    beta.push_back(b);
    beta_prev = b;
    pt.swap(qt);
    pr.swap(qr);
    for (std::size_t k = 0; k < n3; ++k) {
      qt[k] = ft[k] / b;
      qr[k] = fr[k] / b;
    }
  }
  *iterations = it + 1;
  return std::max(estimate, 0.0);
}

}  // namespace

double damped_stability_limit(double omega, double xi) {
  if (!(omega > 0)) return kInf;
  return (2.0 / omega) * (std::sqrt(1.0 + xi * xi) - xi);
}

ExplicitSolver::ExplicitSolver(Model& model, Boundary boundary, const ExplicitSettings& s)
    : model_(model), boundary_(std::move(boundary)), settings_(s) {
  boundary_.finalise();
  const Particles& p = model_.particles;
  const std::size_t n = p.size();
  for (const auto& c : boundary_.constraints)
    if (c.particle >= n) throw Error("boundary condition on a particle that does not exist");
  const auto mask = boundary_.masks(n);
  for (const auto& l : boundary_.loads)
    if (l.particle >= n || (mask[l.particle] & (1u << l.dof)))
      throw Error(ErrorContext{"", "loads", std::to_string(l.particle), "a free degree of freedom"},
                  "a load on a prescribed or missing degree of freedom");
  Stability& st = stability_;
  if (s.mass_scaling > 0 && n > 1) {
    // Raise the critical step of the stiffest-per-mass particles to the quantile (three passes:
    // the bound of a particle also depends on its neighbours' masses).
    Particles& pm = model_.particles;
    double before = 0;
    for (double m : pm.mass) before += m;
    std::vector<std::uint8_t> scaled(n, 0);
    for (int pass = 0; pass < 3; ++pass) {
      const std::vector<double> dt = model_.critical_time_steps();
      std::vector<double> sorted = dt;
      const std::size_t q = std::min(n - 1, static_cast<std::size_t>(s.mass_scaling * static_cast<double>(n)));
      std::nth_element(sorted.begin(), sorted.begin() + static_cast<std::ptrdiff_t>(q), sorted.end());
      const double target = sorted[q];
      if (!std::isfinite(target)) break;
      for (std::size_t i = 0; i < n; ++i)
        if (dt[i] < target) {
          const double f = (target / dt[i]) * (target / dt[i]);
          pm.mass[i] *= f;
          pm.inertia[i] *= f;
          scaled[i] = 1;
        }
    }
    double after = 0;
    for (double m : pm.mass) after += m;
    st.added_mass = (after - before) / before;
    for (auto c : scaled) st.scaled_particles += c;
  }
  inv_m_.resize(n);
  inv_i_.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    if (!(p.mass[i] > 0) || !(p.inertia[i] > 0))
      throw Error(ErrorContext{"", "particles/mass", std::to_string(p.mass[i]), "(0, inf) kg"},
                  "particle " + std::to_string(i) + " has no positive mass or inertia");
    inv_m_[i] = 1.0 / p.mass[i];
    inv_i_[i] = 1.0 / p.inertia[i];
  }

  // Time step: eq. 9 (with the summed stiffness of each particle), eq. 10, and the stability
  // limit with damping (Belytschko).
  st.dt_critical = model_.critical_time_step();
  st.omega_bound = std::isfinite(st.dt_critical) ? 2.0 / st.dt_critical : 0.0;
  st.beta_K = std::isfinite(st.dt_critical) ? s.beta * st.dt_critical / 2.0 : 0.0;
  st.omega_max = std::sqrt(lanczos_lambda_max(model_, mask, s.lanczos_iterations, &st.lanczos_iterations));
  st.xi_max = (st.omega_max > 0 ? s.alpha / (2 * st.omega_max) : 0.0) + st.beta_K * st.omega_max / 2;
  st.dt_limit = damped_stability_limit(st.omega_max, st.xi_max);
  if (s.alpha > 0) st.dt_limit = std::min(st.dt_limit, 2.0 / s.alpha);
  const std::string& sec = s.field_prefix;
  if (s.time_step > 0) {
    st.dt = s.time_step;
  } else {
    if (!std::isfinite(st.dt_critical))
      throw Error(ErrorContext{"", sec + ".time_step", "0", "(0, inf) s"},
                  "no bonds: there is no critical time step (eq. 9); give the time step");
    st.dt = s.Ct * st.dt_critical / std::max(s.beta, 1.0);  // eqs. 9-10
  }
  if (!(st.dt <= st.dt_limit) && !s.allow_unstable) {
    const bool given = s.time_step > 0;
    throw Error(ErrorContext{"", given ? sec + ".time_step" : sec + ".Ct",
                             given ? seconds_text(st.dt) : std::to_string(s.Ct),
                             given ? "(0, " + seconds_text(st.dt_limit) + "]"
                                   : "(0, " + std::to_string(st.dt_limit / st.dt_critical * std::max(s.beta, 1.0)) + "]"},
                "time step " + seconds_text(st.dt) + " above the stability limit " + seconds_text(st.dt_limit) +
                    " (highest frequency " + std::to_string(st.omega_max) + " rad/s, damping ratio there " +
                    std::to_string(st.xi_max) + ")");
  }
  damping_ = s.alpha > 0 || st.beta_K > 0 || s.local_damping > 0;
  if (st.beta_K > 0 && s.stiffness_damping == StiffnessDamping::force_rate && !model_.elastic())
    throw Error(ErrorContext{"", sec + ".stiffness_damping", "rate", "auto or product with damage, breaking or contact"},
                "the force rate is the stiffness product only for elastic bonds");
  st.force_rate_damping = st.beta_K > 0 && s.stiffness_damping != StiffnessDamping::product && model_.elastic();

  f_.assign(3 * n, 0.0);
  m_.assign(3 * n, 0.0);
  fd_.assign(3 * n, 0.0);
  md_.assign(3 * n, 0.0);
  if (st.force_rate_damping) {
    f_previous_.assign(3 * n, 0.0);
    m_previous_.assign(3 * n, 0.0);
  }
  reaction_.assign(boundary_.constraints.size(), 0.0);
  compute_forces(true);
  if (damping_) damping_forces(p.v.data(), p.w.data(), t_);
  for (std::size_t k = 0; k < boundary_.constraints.size(); ++k) {
    const auto& c = boundary_.constraints[k];
    const std::size_t a = 3 * c.particle + (c.dof % 3);
    reaction_[k] = c.dof < 3 ? -(f_[a] + fd_[a]) : -(m_[a] + md_[a]);
  }
  initial_ = bond_energy_.total() + kinetic_energy(p);
}

// The mass-proportional and local damping forces at velocities (v, w): fd_, md_ = their sum.
void ExplicitSolver::mass_and_local_damping(const double* v, const double* w, double t) {
  const Particles& p = model_.particles;
  const std::size_t n = p.size();
  const double alpha = settings_.alpha, lambda = settings_.local_damping;
  const std::vector<double>& shape = settings_.reference_shape;
  const double rate = shape.size() == 6 * n && settings_.reference_rate.value != 0
                          ? settings_.reference_rate.du(t) / settings_.reference_rate.value
                          : 0.0;
  auto local = [lambda](double f, double u) { return u > 0 ? -lambda * std::fabs(f) : u < 0 ? lambda * std::fabs(f) : 0.0; };
#pragma omp parallel for schedule(static) if (n > kParallelParticles)
  for (std::size_t i = 0; i < n; ++i)
    for (int d = 0; d < 3; ++d) {
      const std::size_t k = 3 * i + d;
      const double vr = rate != 0 ? rate * shape[6 * i + d] : 0.0, wr = rate != 0 ? rate * shape[6 * i + 3 + d] : 0.0;
      fd_[k] = -alpha * p.mass[i] * (v[k] - vr) + (lambda > 0 ? local(f_[k], v[k]) : 0.0);
      md_[k] = -alpha * p.inertia[i] * (w[k] - wr) + (lambda > 0 ? local(m_[k], w[k]) : 0.0);
    }
}

void ExplicitSolver::damping_forces(const double* v, const double* w, double t) {
  mass_and_local_damping(v, w, t);
  if (stability_.beta_K > 0) model_.stiffness_product(v, w, stability_.beta_K, fd_.data(), md_.data());
}

void ExplicitSolver::force_rate_damping(const double* v, const double* w, double t) {
  const std::size_t n3 = f_.size();
  const double rate = stability_.beta_K / stability_.dt;
  const bool alone = settings_.alpha == 0 && settings_.local_damping == 0;  // one pass: no other damping to add to
  if (!alone) mass_and_local_damping(v, w, t);
#pragma omp parallel for schedule(static) if (n3 > 3 * kParallelParticles)
  for (std::size_t k = 0; k < n3; ++k) {
    const double fk = rate * (f_[k] - f_previous_[k]), mk = rate * (m_[k] - m_previous_[k]);
    fd_[k] = alone ? fk : fd_[k] + fk;
    md_[k] = alone ? mk : md_[k] + mk;
  }
}

void ExplicitSolver::compute_forces(bool energy, const Damping* damping) {
  bond_energy_ = BondEnergy{};
  if (damping) model_.forces_and_damping(f_.data(), m_.data(), energy ? &bond_energy_ : nullptr, *damping);
  else model_.forces(f_.data(), m_.data(), energy ? &bond_energy_ : nullptr);
  energy_current_ = energy;
}

// One half kick with the forces of time t_force, then the prescribed DOFs: after the first kick
// (full_step false) the half-step velocity that lands exactly on u(t_to); after the second
// (full_step true) the prescribed velocity at t_to. The constraint's impulse J and its work are
// recorded (kick form: the work of each force over a half kick is h F (v_before + v_after) / 2,
// which closes the kinetic-energy balance exactly).
void ExplicitSolver::kick(double t_force, bool damping_work) {
  Particles& p = model_.particles;
  const std::size_t n = p.size();
  const double h = 0.5 * stability_.dt;
  double* v = p.v.data();
  double* w = p.w.data();
  const bool parallel = n > kParallelParticles;
  if (!damping_) {
#pragma omp parallel for schedule(static) if (parallel)
    for (std::size_t i = 0; i < n; ++i) {
      const double a = h * inv_m_[i], b = h * inv_i_[i];
      for (int d = 0; d < 3; ++d) {
        v[3 * i + d] += a * f_[3 * i + d];
        w[3 * i + d] += b * m_[3 * i + d];
      }
    }
  } else if (!damping_work) {
#pragma omp parallel for schedule(static) if (parallel)
    for (std::size_t i = 0; i < n; ++i) {
      const double a = h * inv_m_[i], b = h * inv_i_[i];
      for (int d = 0; d < 3; ++d) {
        v[3 * i + d] += a * (f_[3 * i + d] + fd_[3 * i + d]);
        w[3 * i + d] += b * (m_[3 * i + d] + md_[3 * i + d]);
      }
    }
  } else {
    // The damping forces' work, summed by blocks of particles in order: the same bits on any
    // number of threads.
    const std::size_t blocks = (n + kSumBlock - 1) / kSumBlock;
    block_work_.assign(blocks, 0.0);
#pragma omp parallel for schedule(static) if (parallel)
    for (std::size_t block = 0; block < blocks; ++block) {
      double work = 0;
      const std::size_t end = std::min(n, (block + 1) * kSumBlock);
      for (std::size_t i = block * kSumBlock; i < end; ++i) {
        const double a = h * inv_m_[i], b = h * inv_i_[i];
        for (int d = 0; d < 3; ++d) {
          const double v0 = v[3 * i + d], w0 = w[3 * i + d];
          v[3 * i + d] += a * (f_[3 * i + d] + fd_[3 * i + d]);
          w[3 * i + d] += b * (m_[3 * i + d] + md_[3 * i + d]);
          work += fd_[3 * i + d] * (v0 + v[3 * i + d]) + md_[3 * i + d] * (w0 + w[3 * i + d]);
        }
      }
      block_work_[block] = work;
    }
    double work = 0;
    for (double b : block_work_) work += b;
    damped_ -= 0.5 * h * work;
  }
  // A load P on translation DOF a of particle i (or rotation), its work in the kick form.
  auto apply = [&](std::uint32_t i, int dof, double P) {
    const std::size_t a = 3 * i + (dof % 3);
    double* vel = dof < 3 ? v : w;
    const double inv = dof < 3 ? inv_m_[i] : inv_i_[i];
    const double other = dof < 3 ? f_[a] + fd_[a] : m_[a] + md_[a];
    const double before = vel[a] - h * inv * other;
    vel[a] += h * inv * P;
    external_ += 0.5 * h * P * (before + vel[a]);
  };
  for (const auto& l : boundary_.loads) apply(l.particle, l.dof, l.at(t_force));
  for (const auto& l : boundary_.levers) {
    const double F = l.force(t_force, boundary_.motions, p.x, p.x0);
    for (auto i : l.a) apply(i, l.axis, F * l.wa / static_cast<double>(l.a.size()));
    for (auto i : l.b) apply(i, l.axis, -F * l.wb / static_cast<double>(l.b.size()));
  }
}

void ExplicitSolver::prescribe(double t_from, double t_to, bool full_step) {
  Particles& p = model_.particles;
  const double dt = stability_.dt, h = 0.5 * dt;
  const bool damping_work = damping_ && settings_.track_energy;
  for (std::size_t k = 0; k < boundary_.constraints.size(); ++k) {
    const Constraint& c = boundary_.constraints[k];
    const Motion& mo = boundary_.motions[c.motion];
    const std::size_t a = 3 * c.particle + (c.dof % 3);
    const bool rot = c.dof >= 3;
    double* vel = rot ? p.w.data() : p.v.data();
    const double mass = rot ? p.inertia[c.particle] : p.mass[c.particle];
    const double el = rot ? m_[a] : f_[a], da = rot ? md_[a] : fd_[a];
    const double target = full_step ? mo.du(t_to) : (mo.u(t_to) - mo.u(t_from)) / dt;
    const double after = vel[a];                                   // kicked by the bond and damping forces
    const double before = after - h * (el + da) / mass;            // before the kick
    const double J = mass * (target - after);                      // impulse of the support
    external_ += 0.5 * J * (before + target);
    if (damping_work) damped_ -= 0.5 * h * da * (target - after);  // the damping force did work at `target`
    vel[a] = target;
    if (full_step) reaction_[k] = J / h;
  }
}

void ExplicitSolver::step() {
  Particles& p = model_.particles;
  const std::size_t n = p.size();
  const double dt = stability_.dt;
  const double t0 = t_, t1 = t_ + dt;
  const bool damping_work = damping_ && settings_.track_energy;

  kick(t0, damping_work);
  prescribe(t0, t1, false);
  // Drift: positions, and orientations by the exact rotation of w dt.
  double* x = p.x.data();
  double* q = p.q.data();
  const double* v = p.v.data();
  const double* w = p.w.data();
#pragma omp parallel for schedule(static) if (n > kParallelParticles)
  for (std::size_t i = 0; i < n; ++i) {
    x[3 * i] += dt * v[3 * i];
    x[3 * i + 1] += dt * v[3 * i + 1];
    x[3 * i + 2] += dt * v[3 * i + 2];
    const Q4 r = rotation_quaternion({dt * w[3 * i], dt * w[3 * i + 1], dt * w[3 * i + 2]});
    store4(q + 4 * i, normalised(r * load4(q + 4 * i)));
  }
  for (const auto& c : boundary_.constraints)
    if (c.dof < 3) x[3 * c.particle + c.dof] = c.base + boundary_.motions[c.motion].u(t1);
  t_ = t1;
  ++step_;

  const bool check = settings_.check_interval > 0 && step_ % static_cast<std::uint64_t>(settings_.check_interval) == 0;
  // Damping at the half-step velocity (lagged, Belytschko). Without local damping (which needs
  // the new forces first) the stiffness-proportional part comes out of the force pass.
  const double t_damping = t0 + 0.5 * dt;
  if (stability_.force_rate_damping) {
    f_.swap(f_previous_);
    m_.swap(m_previous_);
    compute_forces(settings_.track_energy || check);
    model_.commit();
    force_rate_damping(v, w, t_damping);
  } else if (stability_.beta_K > 0 && settings_.local_damping == 0) {
    mass_and_local_damping(v, w, t_damping);
    const Damping damping{v, w, stability_.beta_K, fd_.data(), md_.data()};
    compute_forces(settings_.track_energy || check, &damping);
    model_.commit();
  } else {
    compute_forces(settings_.track_energy || check);
    model_.commit();
    if (damping_) damping_forces(v, w, t_damping);
  }
  kick(t1, damping_work);
  prescribe(t0, t1, true);
  if (check) check_growth();
}

void ExplicitSolver::set_time_step(double dt) {
  if (step_ != 0) throw Error("ExplicitSolver::set_time_step after the first step");
  if (!(dt > 0) || (!(dt <= stability_.dt_limit) && !settings_.allow_unstable))
    throw Error(ErrorContext{"", settings_.field_prefix + ".time_step", seconds_text(dt),
                             "(0, " + seconds_text(stability_.dt_limit) + "]"},
                "time step above the stability limit");
  stability_.dt = dt;
}

void ExplicitSolver::run(std::uint64_t n) {
  for (std::uint64_t k = 0; k < n; ++k) step();
}

void ExplicitSolver::check_growth() {
  const double e = bond_energy_.total() + kinetic_energy(model_.particles);
  const double supplied = initial_ + std::max(external_, 0.0);
  if (std::isfinite(e) && !(e > settings_.energy_growth_limit * supplied && e > 1e-300)) return;
  char buf[512];
  std::snprintf(buf, sizeof buf,
                "the run blew up at step %llu (t = %.6g s): kinetic + elastic energy %.4g J against %.4g J supplied "
                "(initial energy plus external work); the time step %.6g s (stability limit %.6g s with the damping) "
                "or the boundary conditions are wrong; nothing was written",
                static_cast<unsigned long long>(step_), t_, e, supplied, stability_.dt, stability_.dt_limit);
  throw BlowUp(ErrorContext{"", settings_.field_prefix + ".time_step", seconds_text(stability_.dt),
                            "(0, " + seconds_text(stability_.dt_limit) + "]"},
               buf);
}

Energies ExplicitSolver::energies() {
  if (!energy_current_) {
    std::vector<double> f(f_.size()), m(m_.size());
    bond_energy_ = BondEnergy{};
    model_.forces(f.data(), m.data(), &bond_energy_);
    energy_current_ = true;
  }
  Energies e;
  e.external = external_;
  e.elastic = bond_energy_.total();
  e.bonds = bond_energy_;
  e.kinetic = kinetic_energy(model_.particles);
  e.damped = damped_;
  e.dissipated = model_.dissipated();
  e.initial = initial_;
  return e;
}

void ExplicitSolver::save(io::Group& g) const {
  save_model_state(g, model_);
  io::Group s = g.create_group("explicit");
  s.set_attribute("time", t_);
  s.set_attribute("step", static_cast<std::int64_t>(step_));
  s.set_attribute("time_step", stability_.dt);
  s.set_attribute("external_work", external_);
  s.set_attribute("damped_energy", damped_);
  s.set_attribute("initial_energy", initial_);
  const std::size_t n = model_.size();
  s.write("force", f_, {n, 3}, "N");
  s.write("moment", m_, {n, 3}, "N m");
  s.write("damping_force", fd_, {n, 3}, "N");
  s.write("damping_moment", md_, {n, 3}, "N m");
  s.write("reaction", reaction_, {reaction_.size()}, "N or N m");
}

void ExplicitSolver::load(const io::Group& g) {
  load_model_state(g, model_);
  const io::Group s = g.group("explicit");
  const double dt = s.attribute_number("time_step");
  if (dt != stability_.dt)
    throw Error(ErrorContext{g.file_name(), "/checkpoint/explicit@time_step", seconds_text(dt), seconds_text(stability_.dt)},
                "the checkpoint was made with another time step: the configuration changed");
  t_ = s.attribute_number("time");
  step_ = static_cast<std::uint64_t>(s.attribute_integer("step", 0, io::kLargestExactInteger));
  external_ = s.attribute_number("external_work");
  damped_ = s.attribute_number("damped_energy");
  initial_ = s.attribute_number("initial_energy");
  const std::size_t n = model_.size();
  f_ = s.read<double>("force", {n, 3});
  m_ = s.read<double>("moment", {n, 3});
  fd_ = s.read<double>("damping_force", {n, 3});
  md_ = s.read<double>("damping_moment", {n, 3});
  reaction_ = s.read<double>("reaction", {boundary_.constraints.size()});
  energy_current_ = false;
}

ExplicitSettings read_explicit_settings(const Config& scene) {
  ExplicitSettings e;
  e.mass_scaling = 0.05;
  if (const auto x = scene.optional_section("explicit")) {
    e.mass_scaling = x->number("mass_scaling", 0.05, Range::closed(0.0, 0.5));
    e.Ct = x->number("Ct", 0.3, Range::open_closed(0.0, 2.0));
    e.time_step = x->quantity("time_step", "0 s", dim::time, Range::non_negative());
    e.beta = x->number("beta", 0.0, Range::closed(0.0, 1e6));
    const std::string how = x->choice("stiffness_damping", "auto", {"auto", "rate", "product"});
    e.stiffness_damping = how == "rate"      ? StiffnessDamping::force_rate
                          : how == "product" ? StiffnessDamping::product
                                             : StiffnessDamping::automatic;
    e.alpha = x->quantity("alpha", "0 1/s", Dimension{0, 0, -1}, Range::non_negative());
    e.local_damping = x->number("local_damping", 0.0, Range::closed_open(0.0, 1.0));
    e.check_interval = static_cast<int>(x->integer("check_interval", 100, Range::closed(1, 1e9)));
    e.energy_growth_limit = x->number("energy_growth_limit", 1e3, Range::open(1.0, 1e300));
  }
  return e;
}

}  // namespace sfrc::dem
