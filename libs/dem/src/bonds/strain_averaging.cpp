#include "sfrc/dem/bonds/bond_set.hpp"

namespace sfrc::dem {

void StrainAveraging::add_product(const double* x, double* y) const {
  const std::size_t bonds = pairs.size() / 2, n = particle_scale.size();
  std::vector<double>& t = particle_sum;  // t_i = sum_b w_b n_b . (u_j - u_i)
  t.assign(n, 0.0);
  for (std::size_t b = 0; b < bonds; ++b) {
    const std::uint32_t i = pairs[2 * b], j = pairs[2 * b + 1];
    const double* wn = &weighted_chord[3 * b];
    double opening = 0;
    for (int d = 0; d < 3; ++d) opening += wn[d] * (x[6 * j + d] - x[6 * i + d]);
    t[i] += opening;
    t[j] += opening;
  }
  // grad(1/2 s_i t_i^2) = s_i t_i grad(t_i); bond b enters the lists of both its ends.
  for (std::size_t b = 0; b < bonds; ++b) {
    const std::uint32_t i = pairs[2 * b], j = pairs[2 * b + 1];
    const double* wn = &weighted_chord[3 * b];
    const double force = particle_scale[i] * t[i] + particle_scale[j] * t[j];
    for (int d = 0; d < 3; ++d) {
      y[6 * j + d] += force * wn[d];
      y[6 * i + d] -= force * wn[d];
    }
  }
}

}  // namespace sfrc::dem
