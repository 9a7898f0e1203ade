#include "sfrc/dem/solvers/linear_static.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <memory>

#include <fmt/format.h>

#include "sfrc/core/error.hpp"
#include "sfrc/core/log.hpp"
#include "sfrc/core/progress.hpp"
#include "sfrc/dem/linalg/cholesky.hpp"
#include "sfrc/dem/linalg/petsc_gamg.hpp"

namespace sfrc::dem {
namespace {
// Solves of this many particles and more show their progress (they take tens of seconds).
constexpr std::size_t kProgressParticles = 100000;

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}
}  // namespace

const char* method_name(LinearSettings::Method m) {
  switch (m) {
    case LinearSettings::Method::automatic: return "auto";
    case LinearSettings::Method::direct: return "direct";
    case LinearSettings::Method::amg: return "amg";
    case LinearSettings::Method::jacobi: return "jacobi";
    case LinearSettings::Method::petsc: return "petsc";
  }
  return "?";
}

BlockMatrix assemble_stiffness(const Model& model) {
  std::vector<std::uint32_t> pairs;
  for (const auto& set : model.bonds) pairs.insert(pairs.end(), set->pairs().begin(), set->pairs().end());
  BlockMatrix K = symmetric_pattern(model.size(), pairs);
  for (const auto& set : model.bonds)
    set->for_each_element(model.particles, [&](std::uint32_t i, std::uint32_t j, const double* k) {
      const std::uint32_t node[2] = {i, j};
      for (int a = 0; a < 2; ++a)
        for (int b = 0; b < 2; ++b) {
          double* blk = K.block(K.find(node[a], node[b]));
          for (int r = 0; r < 6; ++r)
            for (int c = 0; c < 6; ++c) blk[6 * r + c] += k[12 * (6 * a + r) + 6 * b + c];
        }
    });
  return K;
}

struct LinearSystem::Impl {
  LinearSettings settings;
  LinearSettings::Method method;
  std::size_t n = 0, N = 0;
  Particles particles;  // positions at assembly (balance of moments)
  Boundary boundary;    // finalised
  BlockMatrix K;                      // scaled, Dirichlet rows and columns as identity
  std::vector<double> scale;          // S = diag(K)^-1/2
  std::vector<std::uint8_t> fixed;    // [N]
  struct Row {
    std::size_t dof;
    std::vector<std::pair<std::size_t, double>> entries;
  };
  std::vector<Row> rows;              // rows of K of the prescribed DOFs (reactions)
  V3 centre{0, 0, 0};
  std::unique_ptr<SparseCholesky> chol;
  std::unique_ptr<Amg> amg;
  std::unique_ptr<PetscGamg> gamg;
  std::vector<double> dinv;
  LinearReport setup;
  // Couplings of a particle's bonds that K leaves out (StrainAveraging): applied as products,
  // and the solve is then conjugate gradients on K + K_avg preconditioned by K's factor or
  // hierarchy (K_avg is a small part of the stiffness: a few iterations).
  std::vector<StrainAveraging> averaging;
  mutable std::vector<double> averaging_in, averaging_out;  // [N] scratch of multiply()
  // Matrix-free: K is the bonds' own product at the model's configuration (the strain
  // averaging included), nothing assembled.
  const Model* model = nullptr;
  mutable Model::SplitVectors split;  // scratch of the product

  // y (unscaled, [N]) += K_avg x with the prescribed DOFs of x and y taken as given (x's
  // entries there are used, y's are not masked: the caller picks the rows it needs).
  void add_averaging(const double* x, double* y) const {
    for (const auto& a : averaging) a.add_product(x, y);
  }

  // z = M^-1 r on the scaled system: the factor's solve, one V-cycle, or block Jacobi.
  void apply_preconditioner(const double* r, double* z) const {
    if (chol) {
      chol->solve(r, z);
      return;
    }
    if (amg) {
      amg->apply(r, z);
      return;
    }
    if (gamg) {
      gamg->apply(r, z);
      return;
    }
    for (std::size_t i = 0; i < n; ++i) {
      const double* d = &dinv[36 * i];
      for (int a = 0; a < 6; ++a) {
        double t = 0;
        for (int c = 0; c < 6; ++c) t += d[6 * a + c] * r[6 * i + c];
        z[6 * i + a] = t;
      }
    }
  }
  void release_bond_scratch() const {
    for (const auto& set : model->bonds) set->release_scratch();
    for (std::vector<double>* v : {&split.u, &split.theta, &split.f, &split.m}) std::vector<double>().swap(*v);
  }
  // w = K x (unscaled, no Dirichlet rows: every DOF of x used, every DOF of w computed).
  void bond_product(const double* x, double* w) const { model->interleaved_stiffness_product(x, w, split); }
  // The reactions (K u - f at each constraint, u = S y) for a solution y of the scaled system,
  // from the split product alone (no vector of all the DOFs).
  void bond_reactions(const double* y, const std::vector<Constraint>& cons, const std::vector<double>& f,
                      std::vector<double>& out) const {
    split.u.resize(3 * n);
    split.theta.resize(3 * n);
    for (std::size_t i = 0; i < n; ++i)
      for (int d = 0; d < 3; ++d) {
        split.u[3 * i + d] = y[6 * i + d] * scale[6 * i + d];
        split.theta[3 * i + d] = y[6 * i + 3 + d] * scale[6 * i + 3 + d];
      }
    model->split_stiffness_product(split);
    for (std::size_t k = 0; k < cons.size(); ++k) {
      const std::size_t i = cons[k].particle, d = cons[k].dof;
      const double ku = d < 3 ? split.f[3 * i + d] : split.m[3 * i + d - 3];
      out[k] = ku - (f.empty() ? 0.0 : f[6 * i + d]);
    }
  }
  // w = K [split.u; split.theta], interleaved per particle.
  void bond_product_of_split(double* w) const {
    model->split_stiffness_product(split);
    for (std::size_t i = 0; i < n; ++i)
      for (int d = 0; d < 3; ++d) {
        w[6 * i + d] = split.f[3 * i + d];
        w[6 * i + 3 + d] = split.m[3 * i + d];
      }
  }
  // The scaled system's product by the bonds: S K S y on the free DOFs, identity on the
  // prescribed ones (the same operator as the assembled one's, without storing it).
  void bond_scaled_product(const double* y, double* out) const {
    split.u.resize(3 * n);
    split.theta.resize(3 * n);
    for (std::size_t i = 0; i < n; ++i)
      for (int d = 0; d < 3; ++d) {
        const std::size_t ku = 6 * i + d, kr = ku + 3;
        split.u[3 * i + d] = fixed[ku] ? 0.0 : y[ku] * scale[ku];
        split.theta[3 * i + d] = fixed[kr] ? 0.0 : y[kr] * scale[kr];
      }
    bond_product_of_split(out);
    for (std::size_t k = 0; k < N; ++k) out[k] = fixed[k] ? y[k] : scale[k] * out[k];
  }

  // The scaled system's product A y = S (K + K_avg) S y, identity on the prescribed DOFs.
  void multiply(const double* y, double* out) const {
    if (model) {
      bond_scaled_product(y, out);
      return;
    }
    K.multiply(y, out);
    if (averaging.empty()) return;
    std::vector<double>& x = averaging_in;
    std::vector<double>& w = averaging_out;
    x.resize(N);
    w.assign(N, 0.0);
    for (std::size_t k = 0; k < N; ++k) x[k] = fixed[k] ? 0.0 : y[k] * scale[k];
    add_averaging(x.data(), w.data());
    for (std::size_t k = 0; k < N; ++k)
      if (!fixed[k]) out[k] += scale[k] * w[k];
  }

  // The near-null space: the six rigid-body modes about the centre, in the scaled unknowns
  // (B' = S^-1 B), zero on the prescribed DOFs; active[i] = 0 where all six are prescribed.
  std::vector<double> rigid_body_modes(const Particles& p, std::vector<std::uint8_t>& active) const {
    std::vector<double> modes(36 * n, 0.0);
    active.assign(n, 1);
    for (std::size_t i = 0; i < n; ++i) {
      const V3 r = load3(&p.x[3 * i]) - centre;
      double blk[36] = {0};
      for (int c = 0; c < 3; ++c) blk[6 * c + c] = 1.0;  // translations
      for (int c = 0; c < 3; ++c) {                       // rotations: u = e_c x r, theta = e_c
        V3 e{0, 0, 0};
        (&e.x)[c] = 1.0;
        const V3 uu = cross(e, r);
        blk[6 * 0 + 3 + c] = uu.x;
        blk[6 * 1 + 3 + c] = uu.y;
        blk[6 * 2 + 3 + c] = uu.z;
        blk[6 * (3 + c) + 3 + c] = 1.0;
      }
      int nfixed = 0;
      for (int row = 0; row < 6; ++row) {
        const std::size_t k = 6 * i + row;
        for (int c = 0; c < 6; ++c) modes[36 * i + 6 * row + c] = fixed[k] ? 0.0 : blk[6 * row + c] / scale[k];
        nfixed += fixed[k];
      }
      if (nfixed == 6) active[i] = 0;
    }
    return modes;
  }

  // The matrix-free system: the diagonal blocks from the bonds' elements give the scaling and
  // the smoother; the multigrid set-up reads the elements' off-diagonal blocks as a stream; the
  // solves use the bonds' product. Nothing of the size of the matrix is stored.
  void build_matrix_free(const Model& m_in, std::chrono::steady_clock::time_point t0) {
    model = &m_in;
    setup.stiffness = "matrix-free";
    release_bond_scratch();  // the hierarchy is built beside the model
    const Particles& p = m_in.particles;
    std::vector<double> diagonal(36 * n, 0.0);
    for (const auto& set : m_in.bonds)
      set->for_each_element(p, [&](std::uint32_t i, std::uint32_t j, const double* k) {
        for (int r = 0; r < 6; ++r)
          for (int c = 0; c < 6; ++c) {
            diagonal[36 * i + 6 * r + c] += k[12 * r + c];
            diagonal[36 * j + 6 * r + c] += k[12 * (6 + r) + 6 + c];
          }
      });
    scale.assign(N, 1.0);
    for (std::size_t i = 0; i < n; ++i)
      for (int r = 0; r < 6; ++r) {
        if (fixed[6 * i + r]) continue;
        const double x = diagonal[36 * i + 7 * r];
        if (!(x > 0))
          throw Error(ErrorContext{"", "boundary", "particle " + std::to_string(p.id[i]) + " DOF " + dof_name(r),
                                   "every particle bonded or held"},
                      "a degree of freedom without stiffness: a particle without bonds must be held by the boundary");
        scale[6 * i + r] = 1.0 / std::sqrt(x);
      }
    // S D S with the prescribed rows and columns as identity.
    for (std::size_t i = 0; i < n; ++i)
      for (int r = 0; r < 6; ++r)
        for (int c = 0; c < 6; ++c) {
          double& d = diagonal[36 * i + 6 * r + c];
          const std::size_t kr = 6 * i + r, kc = 6 * i + c;
          d = (fixed[kr] || fixed[kc]) ? (r == c ? 1.0 : 0.0) : d * scale[kr] * scale[kc];
        }
    setup.seconds_assemble = seconds_since(t0);
    setup.system_bytes = (scale.size() + 4 * 3 * n) * 8 + fixed.size();
    log::memory("linear system: diagonal blocks and scaling");
    const auto t1 = std::chrono::steady_clock::now();
    if (method == LinearSettings::Method::jacobi) {
      dinv.resize(36 * n);
      for (std::size_t i = 0; i < n; ++i) mat6_spd_inverse(&diagonal[36 * i], &dinv[36 * i]);
      setup.solver_bytes = dinv.size() * 8;
      setup.seconds_setup = seconds_since(t1);
      return;
    }
    AmgOperator op;
    op.rows = n;
    op.diagonal.assign(diagonal.begin(), diagonal.end());
    std::vector<double>().swap(diagonal);
    op.release_scratch = [this] { release_bond_scratch(); };
    op.for_each_off_diagonal = [this](const BlockSink& sink) {
      double block[36];
      for (const auto& set : model->bonds)
        set->for_each_element(model->particles, [&](std::uint32_t i, std::uint32_t j, const double* k) {
          for (int r = 0; r < 6; ++r)
            for (int c = 0; c < 6; ++c) {
              const std::size_t kr = 6 * std::size_t(i) + r, kc = 6 * std::size_t(j) + c;
              block[6 * r + c] = (fixed[kr] || fixed[kc]) ? 0.0 : k[12 * r + 6 + c] * scale[kr] * scale[kc];
            }
          sink(i, j, block);
        });
    };
    op.product = [this](const double* y, double* out) { bond_scaled_product(y, out); };
    std::vector<std::uint8_t> active;
    std::vector<double> modes = rigid_body_modes(p, active);
    amg = std::make_unique<Amg>(std::move(op), std::move(modes), active, settings.amg);
    setup.levels = amg->levels();
    setup.amg_bytes = amg->bytes_by_part();
    setup.solver_bytes = amg->bytes();
    setup.seconds_setup = seconds_since(t1);
  }
};

LinearSystem::LinearSystem(const Model& model, const Boundary& boundary_in, const LinearSettings& s)
    : impl_(std::make_unique<Impl>()) {
  Impl& m = *impl_;
  const auto t0 = std::chrono::steady_clock::now();
  if (!boundary_in.levers.empty())
    throw Error(ErrorContext{"", "solver", "", "explicit"}, "a lever (the MMB's) needs the explicit solver");
  m.boundary = boundary_in;
  m.boundary.finalise();
  const Boundary& boundary = m.boundary;
  const Particles& p = model.particles;
  const std::size_t n = p.size(), N = 6 * n;
  m.settings = s;
  m.n = n;
  m.N = N;
  for (std::size_t i = 0; i < n; ++i) m.centre += load3(&p.x[3 * i]);
  if (n) m.centre = (1.0 / static_cast<double>(n)) * m.centre;
  m.method = s.method;
  if (m.method == LinearSettings::Method::automatic)
    m.method = solves_directly(s, n) ? LinearSettings::Method::direct : LinearSettings::Method::amg;
  m.setup.method = method_name(m.method);
  m.fixed.assign(N, 0);
  for (const auto& c : boundary.constraints) m.fixed[6 * c.particle + c.dof] = 1;
  if (solves_matrix_free(s, n)) {
    m.build_matrix_free(model, t0);
    return;
  }
  m.setup.stiffness = "assembled";
  m.particles.x = p.x;  // the balance of moments reads the configuration the system was built at
  m.particles.radius = p.radius;
  BlockMatrix K = assemble_stiffness(model);
  for (const auto& set : model.bonds)
    if (set->has_strain_averaging()) m.averaging.push_back(set->strain_averaging(p));
  if (!m.averaging.empty() && s.indefinite)
    throw Error(ErrorContext{"", "quasi_static.tangent", "true", "false with the volumetric term"},
                "the volumetric term's solves are conjugate gradients, which need a positive definite matrix");
  m.setup.seconds_assemble = seconds_since(t0);
  m.rows.reserve(boundary.constraints.size());
  for (const auto& c : boundary.constraints) {
    Impl::Row r{6 * std::size_t(c.particle) + c.dof, {}};
    for (std::size_t k = K.ptr[c.particle]; k < K.ptr[c.particle + 1]; ++k) {
      const double* blk = K.block(k);
      for (int cc = 0; cc < 6; ++cc)
        if (blk[6 * c.dof + cc] != 0.0) r.entries.push_back({6 * std::size_t(K.col[k]) + cc, blk[6 * c.dof + cc]});
    }
    m.rows.push_back(std::move(r));
  }
  const auto& fixed = m.fixed;
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t k = K.ptr[i]; k < K.ptr[i + 1]; ++k) {
      double* blk = K.block(k);
      const std::size_t j = K.col[k];
      for (int r = 0; r < 6; ++r)
        for (int c = 0; c < 6; ++c)
          if (fixed[6 * i + r] || fixed[6 * j + c]) blk[6 * r + c] = (i == j && r == c) ? 1.0 : 0.0;
    }
  // Symmetric diagonal scaling: A = S K S, S = diag(K)^-1/2.
  m.scale.assign(N, 1.0);
  for (std::size_t i = 0; i < n; ++i) {
    const double* d = K.block(K.find(i, i));
    for (int r = 0; r < 6; ++r) {
      const double x = d[7 * r];
      if (!(x > 0))
        throw Error(ErrorContext{"", "boundary", "particle " + std::to_string(p.id[i]) + " DOF " + dof_name(r),
                                 "every particle bonded or held"},
                    "a degree of freedom without stiffness: a particle without bonds must be held by the boundary");
      m.scale[6 * i + r] = 1.0 / std::sqrt(x);
    }
  }
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t k = K.ptr[i]; k < K.ptr[i + 1]; ++k) {
      double* blk = K.block(k);
      const std::size_t j = K.col[k];
      for (int r = 0; r < 6; ++r)
        for (int c = 0; c < 6; ++c) blk[6 * r + c] *= m.scale[6 * i + r] * m.scale[6 * j + c];
    }
  std::size_t row_entries = 0;
  for (const auto& r : m.rows) row_entries += r.entries.size();
  m.setup.matrix_bytes = K.bytes() + row_entries * 16;
  m.setup.system_bytes = (m.scale.size() + 4 * n) * 8 + m.fixed.size();

  m.K = std::move(K);  // the hierarchy refers to it
  const BlockMatrix& Ks = m.K;
  const auto t1 = std::chrono::steady_clock::now();
  if (m.method == LinearSettings::Method::direct) {
    m.chol = std::make_unique<SparseCholesky>(Ks, s.indefinite);
    m.setup.solver_bytes = m.chol->factor_bytes();
  } else if (m.method == LinearSettings::Method::amg) {
    std::vector<std::uint8_t> active;
    const std::vector<double> modes = m.rigid_body_modes(p, active);
    m.amg = std::make_unique<Amg>(Ks, modes, active, s.amg);
    m.setup.levels = m.amg->levels();
    m.setup.amg_bytes = m.amg->bytes_by_part();
    m.setup.solver_bytes = m.amg->bytes();
  } else if (m.method == LinearSettings::Method::petsc) {
    std::vector<std::uint8_t> active;
    const std::vector<double> modes = m.rigid_body_modes(p, active);
    m.gamg = std::make_unique<PetscGamg>(Ks, modes);
    spdlog::debug("PETSc GAMG: {} levels, {:.1f} MB", m.gamg->levels(), m.gamg->bytes() / 1e6);
    m.setup.solver_bytes = m.gamg->bytes();
  } else {
    m.dinv.resize(36 * n);
    for (std::size_t i = 0; i < n; ++i) mat6_spd_inverse(Ks.block(Ks.find(i, i)), &m.dinv[36 * i]);
    m.setup.solver_bytes = m.dinv.size() * 8;
  }
  m.setup.seconds_setup = seconds_since(t1);
}

LinearSystem::~LinearSystem() = default;
const LinearReport& LinearSystem::setup_report() const { return impl_->setup; }

void LinearSystem::precondition(const double* r, double* z) const {
  const Impl& m = *impl_;
  const std::size_t N = m.N;
  std::vector<double> rs(N), zs(N, 0.0);
  for (std::size_t k = 0; k < N; ++k) rs[k] = m.fixed[k] ? 0.0 : m.scale[k] * r[k];
  m.apply_preconditioner(rs.data(), zs.data());
  for (std::size_t k = 0; k < N; ++k) z[k] = m.fixed[k] ? 0.0 : m.scale[k] * zs[k];
}

LinearSolution LinearSystem::solve(const std::vector<double>& prescribed, const std::vector<double>& loads) const {
  const Impl& m = *impl_;
  const std::size_t n = m.n, N = m.N;
  const auto& cons = m.boundary.constraints;
  if (prescribed.size() != cons.size()) throw Error("LinearSystem::solve: one prescribed value per constraint");
  LinearSolution sol;
  LinearReport& rep = sol.report;
  rep = m.setup;
  if (!loads.empty() && loads.size() != N) throw Error("LinearSystem::solve: loads must be [n][6]");
  const std::vector<double>& f = loads;  // empty: no loads
  // b = S (f - K u_p) on the free DOFs, u_p on the prescribed ones; K u_p from the stored rows
  // of the prescribed DOFs (K is symmetric), or by the bonds' product.
  std::vector<double> b(N, 0.0);
  {
    std::vector<double> up(N, 0.0);
    for (std::size_t k = 0; k < cons.size(); ++k) up[6 * cons[k].particle + cons[k].dof] = prescribed[k];
    if (!f.empty()) b = f;
    if (m.model) {
      std::vector<double> w(N);
      m.bond_product(up.data(), w.data());
      for (std::size_t k = 0; k < N; ++k) b[k] -= w[k];
    }
    for (std::size_t k = 0; k < cons.size() && !m.model; ++k)
      if (prescribed[k] != 0.0)
        for (const auto& [dof, v] : m.rows[k].entries) b[dof] -= v * prescribed[k];
    if (!m.averaging.empty()) {
      std::vector<double> w(N, 0.0);
      m.add_averaging(up.data(), w.data());
      for (std::size_t k = 0; k < N; ++k) b[k] -= w[k];
    }
    for (std::size_t k = 0; k < N; ++k) b[k] = m.fixed[k] ? up[k] : b[k] * m.scale[k];
  }

  // Reactions and their balance for a solution y of the scaled system.
  std::vector<double> u;
  std::vector<double> coupled;  // K_avg u
  auto reactions = [&](const double* y, std::vector<double>& out) {
    out.resize(cons.size());
    if (m.model) {  // K u by the bonds, read at the prescribed DOFs
      m.bond_reactions(y, cons, f, out);
      return;
    }
    u.resize(N);
    for (std::size_t k = 0; k < N; ++k) u[k] = y[k] * m.scale[k];
    if (!m.averaging.empty()) {
      coupled.assign(N, 0.0);
      m.add_averaging(u.data(), coupled.data());
    }
    for (std::size_t k = 0; k < m.rows.size(); ++k) {
      double s2 = f.empty() ? 0.0 : -f[m.rows[k].dof];
      for (const auto& [dof, v] : m.rows[k].entries) s2 += v * u[dof];
      if (!coupled.empty()) s2 += coupled[m.rows[k].dof];
      out[k] = s2;
    }
  };
  std::vector<double> react;
  auto balance = [&](const double* y) {
    reactions(y, react);
    return reaction_balance(m.model ? m.model->particles : m.particles, m.boundary, react, f);
  };

  std::vector<double> y(N, 0.0);
  for (std::size_t k = 0; k < N; ++k)
    if (m.fixed[k]) y[k] = b[k];
  const auto t2 = std::chrono::steady_clock::now();
  if (m.chol && m.averaging.empty()) {
    m.chol->solve(b.data(), y.data());
    rep.seconds_solve = seconds_since(t2);
    std::vector<double> r(N);
    m.K.multiply(y.data(), r.data());
    double rr = 0, bb = 0;
    for (std::size_t k = 0; k < N; ++k) {
      rr += (b[k] - r[k]) * (b[k] - r[k]);
      bb += b[k] * b[k];
    }
    rep.residual = bb > 0 ? std::sqrt(rr / bb) : 0.0;
    rep.balance = balance(y.data());
    rep.converged = true;
  } else {
    auto precondition = [&m](const double* r, double* z) { m.apply_preconditioner(r, z); };
    const LinearSettings& s = m.settings;
    // Preconditioned by the factor, the iterations converge in a handful: solve as tightly as
    // the direct solver would.
    constexpr double kFactorPreconditionedTolerance = 1e-12;
    const double tolerance = m.chol ? std::min(s.tolerance, kFactorPreconditionedTolerance) : s.tolerance;
    // Large solves report progress as orders of magnitude of the residual gained (the
    // convergence is about geometric, so the rate gives the time left).
    std::unique_ptr<Progress> progress;
    if (n >= kProgressParticles)
      progress = std::make_unique<Progress>(fmt::format("linear-static solve ({}-CG)", rep.method),
                                            std::log10(1.0 / tolerance));
    auto report_iteration = [&](int iteration, double residual) {
      if (progress)
        progress->update(std::max(0.0, std::log10(1.0 / std::max(residual, tolerance))),
                         fmt::format("iteration {}, residual {:.2e}", iteration, residual));
    };
    const CgReport cg = conjugate_gradients([&m](const double* in, double* out) { m.multiply(in, out); }, N, b.data(),
                                            y.data(), precondition, tolerance, s.max_iterations, balance,
                                            s.balance_tolerance, 1, report_iteration);
    if (progress) progress->finish(fmt::format("{} iterations", cg.iterations));
    rep.seconds_solve = seconds_since(t2);
    log::memory("linear system: solved");
    rep.iterations = cg.iterations;
    rep.residual = cg.residual;
    rep.balance = cg.balance;
    rep.history = cg.history;
    rep.converged = cg.converged;
    if (!cg.converged)
      throw Error(ErrorContext{"", s.field_prefix + ".max_iterations", std::to_string(s.max_iterations),
                               "more iterations, or solver: direct"},
                  fmt::format("the {}-preconditioned conjugate gradients did not converge in {} iterations: residual "
                              "{:.3g} (tolerance {:.3g}), reaction balance {:.3g} (tolerance {:.3g})",
                              rep.method, cg.iterations, cg.residual, s.tolerance, cg.balance, s.balance_tolerance));
  }
  reactions(y.data(), sol.reactions);
  sol.u.resize(3 * n);
  sol.theta.resize(3 * n);
  for (std::size_t i = 0; i < n; ++i)
    for (int d = 0; d < 3; ++d) {
      sol.u[3 * i + d] = y[6 * i + d] * m.scale[6 * i + d];
      sol.theta[3 * i + d] = y[6 * i + 3 + d] * m.scale[6 * i + 3 + d];
    }
  return sol;
}

std::vector<double> LinearSystem::solve_held(const std::vector<double>& loads, std::size_t columns) const {
  const Impl& m = *impl_;
  const std::size_t N = m.N, n = m.n;
  if (loads.size() != N * columns) throw Error("LinearSystem::solve_held: loads must be [columns][n][6]");
  std::vector<double> x(N * columns);
  if (!m.chol || !m.averaging.empty()) {
    const std::vector<double> held(m.boundary.constraints.size(), 0.0);
    for (std::size_t c = 0; c < columns; ++c) {
      const LinearSolution s = solve(held, std::vector<double>(loads.begin() + c * N, loads.begin() + (c + 1) * N));
      for (std::size_t i = 0; i < n; ++i)
        for (int d = 0; d < 3; ++d) {
          x[c * N + 6 * i + d] = s.u[3 * i + d];
          x[c * N + 6 * i + 3 + d] = s.theta[3 * i + d];
        }
    }
    return x;
  }
  // The scaled system A y = S f (held rows: 0), x = S y.
  for (std::size_t k = 0; k < N * columns; ++k) x[k] = m.fixed[k % N] ? 0.0 : loads[k] * m.scale[k % N];
  m.chol->solve(x.data(), x.data(), columns);
  for (std::size_t k = 0; k < N * columns; ++k) x[k] *= m.scale[k % N];
  return x;
}

LinearSolution solve_linear(const Model& model, const Boundary& boundary, const std::vector<double>& prescribed,
                            const std::vector<double>& loads, const LinearSettings& settings) {
  const LinearSystem system(model, boundary, settings);
  return system.solve(prescribed, loads);
}

double reaction_balance(const Particles& p, const Boundary& b, const std::vector<double>& reactions,
                        const std::vector<double>& loads) {
  const std::size_t n = p.size();
  V3 centre{0, 0, 0};
  for (std::size_t i = 0; i < n; ++i) centre += load3(&p.x[3 * i]);
  if (n) centre = (1.0 / static_cast<double>(n)) * centre;
  double size = 0;
  for (std::size_t i = 0; i < n; ++i) size = std::max(size, norm(load3(&p.x[3 * i]) - centre) + p.radius[i]);
  V3 F{0, 0, 0}, M{0, 0, 0};
  double fs = 0, ms = 0;
  auto add = [&](std::size_t i, int dof, double value) {
    V3 e{0, 0, 0};
    (&e.x)[dof % 3] = value;
    if (dof < 3) {
      F += e;
      const V3 m = cross(load3(&p.x[3 * i]) - centre, e);
      M += m;
      fs += std::fabs(value);
      ms += norm(m);
    } else {
      M += e;
      ms += std::fabs(value);
    }
  };
  for (std::size_t k = 0; k < b.constraints.size(); ++k) add(b.constraints[k].particle, b.constraints[k].dof, reactions[k]);
  for (std::size_t k = 0; k < loads.size(); ++k)
    if (loads[k] != 0.0) add(k / 6, static_cast<int>(k % 6), loads[k]);
  const double force_scale = 0.5 * std::max(fs, size > 0 ? ms / size : 0.0);
  if (!(force_scale > 0)) return 0.0;
  return std::max(norm(F) / force_scale, norm(M) / (force_scale * size));
}

FrequencyEstimate fundamental_frequency(const Model& model, const Boundary& boundary, const LinearSettings& settings,
                                        std::vector<double> x, int max_iterations, double tolerance) {
  const Particles& p = model.particles;
  const std::size_t n = p.size();
  const LinearSystem system(model, boundary, settings);
  Boundary b = boundary;
  b.finalise();
  const std::vector<double> held(b.constraints.size(), 0.0);
  auto mass_times = [&](const std::vector<double>& v) {
    std::vector<double> m(6 * n);
    for (std::size_t i = 0; i < n; ++i)
      for (int d = 0; d < 3; ++d) {
        m[6 * i + d] = p.mass[i] * v[6 * i + d];
        m[6 * i + 3 + d] = p.inertia[i] * v[6 * i + 3 + d];
      }
    return m;
  };
  for (const auto& c : b.constraints) x[6 * c.particle + c.dof] = 0.0;
  double omega2 = 0;
  FrequencyEstimate estimate;
  for (int it = 0; it < max_iterations; ++it) {
    const std::vector<double> mx = mass_times(x);
    const LinearSolution s = system.solve(held, mx);
    const std::vector<double> y = interleave_dofs(s.u, s.theta);
    const std::vector<double> my = mass_times(y);
    double num = 0, den = 0, nrm = 0;
    for (std::size_t k = 0; k < 6 * n; ++k) {
      num += y[k] * mx[k];
      den += y[k] * my[k];
    }
    if (!(den > 0)) break;
    const double previous = omega2;
    omega2 = num / den;
    estimate.iterations = it + 1;
    nrm = std::sqrt(den);
    for (std::size_t k = 0; k < 6 * n; ++k) x[k] = y[k] / nrm;
    if (it > 0 && std::fabs(previous - omega2) <= tolerance * omega2) {
      estimate.converged = true;
      break;
    }
  }
  estimate.omega = std::sqrt(omega2);
  return estimate;
}

void apply_increment(Model& model, const std::vector<double>& u, const std::vector<double>& theta) {
  Particles& p = model.particles;
  for (std::size_t i = 0; i < p.size(); ++i) {
    for (int d = 0; d < 3; ++d) p.x[3 * i + d] += u[3 * i + d];
    const Q4 r = rotation_quaternion(load3(&theta[3 * i]));
    store4(&p.q[4 * i], normalised(r * load4(&p.q[4 * i])));
  }
}

bool solves_matrix_free(const LinearSettings& linear, std::size_t particles) {
  if (linear.indefinite || solves_directly(linear, particles)) return false;
  using Method = LinearSettings::Method;
  const bool multigrid = linear.method == Method::amg || linear.method == Method::automatic;
  if (linear.method == Method::petsc) return false;  // PETSc reads an assembled matrix
  switch (linear.stiffness) {
    case LinearSettings::Operator::assembled: return false;
    case LinearSettings::Operator::matrix_free: return true;
    case LinearSettings::Operator::automatic: return multigrid;
  }
  return false;
}

bool solves_directly(const LinearSettings& linear, std::size_t particles) {
  return linear.method == LinearSettings::Method::direct ||
         (linear.method == LinearSettings::Method::automatic && particles <= linear.direct_limit);
}

LinearSettings read_linear_settings(const Config& scene) {
  LinearSettings ls;
  if (const auto x = scene.optional_section("linear")) {
    const std::string m = x->choice("solver", "auto", {"auto", "direct", "amg", "jacobi", "petsc"});
    ls.method = m == "direct" ? LinearSettings::Method::direct
                : m == "amg" ? LinearSettings::Method::amg
                : m == "jacobi" ? LinearSettings::Method::jacobi
                : m == "petsc" ? LinearSettings::Method::petsc
                                : LinearSettings::Method::automatic;
    if (ls.method == LinearSettings::Method::petsc && !petsc_built())
      throw Error(ErrorContext{x->source(), "linear.solver", m, "auto, direct, amg, jacobi (this build has no PETSc)"},
                  "this build has no PETSc: rebuild with -DSFRC_PETSC=ON (Debian's petsc-dev)");
    ls.tolerance = x->number("tolerance", 1e-8, Range::open(0.0, 1.0));
    ls.balance_tolerance = x->number("balance_tolerance", 1e-6, Range::open(0.0, 1.0));
    ls.max_iterations = static_cast<int>(x->integer("max_iterations", 1000, Range::closed(1, 1e7)));
    ls.direct_limit = static_cast<std::size_t>(x->integer("direct_limit", 2000, Range::closed(0, 1e12)));
    const std::string k = x->choice("stiffness", "auto", {"auto", "assembled", "matrix_free"});
    ls.stiffness = k == "assembled"     ? LinearSettings::Operator::assembled
                   : k == "matrix_free" ? LinearSettings::Operator::matrix_free
                                        : LinearSettings::Operator::automatic;
    if (ls.method == LinearSettings::Method::petsc && ls.stiffness == LinearSettings::Operator::matrix_free)
      throw Error(ErrorContext{x->source(), "linear.stiffness", k, "auto or assembled with solver petsc"},
                  "PETSc's multigrid reads an assembled matrix");
    if (const auto a = x->optional_section("amg")) {
      ls.amg.strength = a->number("strength", 0.0, Range::closed(0.0, 1.0));
      ls.amg.pre_smooth = static_cast<int>(a->integer("pre_smooth", 2, Range::closed(0, 20)));
      ls.amg.post_smooth = static_cast<int>(a->integer("post_smooth", 2, Range::closed(0, 20)));
      ls.amg.coarse_size = static_cast<std::size_t>(a->integer("coarse_size", 1500, Range::closed(1, 1e9)));
      ls.amg.implicit_prolongator = a->choice("prolongator", "stored", {"stored", "implicit"}) == "implicit";
    }
  }
  return ls;
}

}  // namespace sfrc::dem
