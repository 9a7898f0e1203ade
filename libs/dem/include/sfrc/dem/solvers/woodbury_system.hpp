#pragma once
// The Newton matrix of path following on softening interfaces, factorised once and updated:
// a LinearSystem K0 (the secant matrix when it was built) and the interface links whose 3 x 3
// stiffness has changed since, as a low-rank correction solved by the Sherman-Morrison-Woodbury
// identity (Golub & Van Loan, Matrix Computations, sec. 2.1.4):
//   K = K0 + U C U^T,  U = [B_b^T] (3 columns per changed link b), C = diag(k_b - k0_b),
//   K^-1 g = K0^-1 g - Z (I + C W)^-1 C U^T K0^-1 g,  Z = K0^-1 U,  W = U^T Z.
// Z costs three solves with K0 per link, once, when the link joins the changed set; an update of
// the links' stiffnesses (secant or tangent) then costs the small dense matrix I + C W only, and
// a solve one solve with K0 and a product with Z. The beams stay as K0 had them (a modified
// Newton for their geometric change); the residual is exact, so is the converged state.
// K0 is positive definite (links at their secant), the tangent of softening links enters
// through C only: an indefinite K shows as a pivot of I + C W, no LDL' is needed.
#include <cstddef>
#include <cstdint>
#include <memory>
#include <vector>

#include "sfrc/dem/solvers/linear_static.hpp"

namespace sfrc::io {
class Group;
}

namespace sfrc::dem {

class InterfaceLinks;

class WoodburySystem {
 public:
  WoodburySystem(const Boundary& boundary, const LinearSettings& settings, std::vector<InterfaceLinks*> links);
  // K0 := the secant matrix of the model now (broken links at `floor` of their stiffness), the
  // changed set emptied.
  void refactor(const Model& model, double floor);
  bool ready() const { return static_cast<bool>(k0_); }
  // The links' stiffness now (tangent or secant; broken ones at `floor`): links that differ from
  // K0's join the changed set, C and I + C W are rebuilt. `full` (nothing changed) when the set
  // would grow beyond max_changed links: refactor() then; `singular` when I + C W is (K is).
  enum class Status { ok, full, singular };
  Status update(const Model& model, bool tangent, double floor, std::size_t max_changed);
  // As LinearSystem::solve, with K (no reactions: the path following reads them from the
  // residual).
  LinearSolution solve(const std::vector<double>& prescribed, const std::vector<double>& loads) const;
  std::size_t changed() const { return members_.size(); }
  // Checkpoints of the changed set: its links, their levers and K0 stiffness when they joined,
  // and the batches their columns were solved in. restore(), right after refactor() at the
  // configuration K0 was built at, solves the same columns in the same batches: the same Z and
  // W to the bits (update() then gives C and M at the configuration of the day).
  void save(io::Group& g) const;
  void restore(const io::Group& g);
  int factorisations() const { return factorisations_; }
  int column_solves() const { return column_solves_; }

 private:
  struct Member {
    std::size_t set, link;  // index into links_, link in that set
    std::uint32_t i, j;
    double B[3][12];   // columns of U: B^T (lever when the link joined)
    double k0[9];      // its stiffness in K0
  };
  Boundary boundary_;
  LinearSettings settings_;
  std::vector<InterfaceLinks*> links_;
  std::unique_ptr<LinearSystem> k0_;
  std::vector<std::vector<double>> k0_links_;  // per set: [links][9] the stiffness in K0
  std::vector<std::vector<std::uint8_t>> joined_;
  std::vector<Member> members_;
  std::vector<std::size_t> batch_ends_;  // members_ [end of the previous, end) had their columns solved together
  std::vector<double> z_;      // [3 members][6 n] columns of Z (scaled back to u, theta per particle)
  std::vector<double> w_;      // [3m][3m] W = U^T Z
  std::vector<double> c_;      // [m][9] C blocks
  std::vector<double> lu_;     // LU of M = I + C W, row pivots in piv_
  std::vector<int> piv_;
  std::size_t n_ = 0;
  void solve_new_columns(std::size_t before);  // Z and W for members_ [before, end)
  int factorisations_ = 0, column_solves_ = 0;
};

}  // namespace sfrc::dem
