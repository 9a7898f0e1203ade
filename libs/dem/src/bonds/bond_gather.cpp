#include "sfrc/dem/bonds/bond_gather.hpp"

#include <algorithm>

#include "sfrc/core/error.hpp"

namespace sfrc::dem {

BondGather::BondGather(const std::vector<std::uint32_t>& pairs, std::size_t particles) {
  const std::size_t bonds = pairs.size() / 2;
  if (2 * bonds >= (std::size_t{1} << 32))
    throw Error("BondGather: " + std::to_string(bonds) + " bonds, more than 2^31 cannot be indexed");
  offset_.assign(particles + 1, 0);
  for (std::size_t k = 0; k < 2 * bonds; ++k) {
    if (pairs[k] >= particles) throw Error("BondGather: a bond refers to a missing particle");
    ++offset_[pairs[k] + 1];
  }
  for (std::size_t k = 0; k < particles; ++k) offset_[k + 1] += offset_[k];
  entry_.resize(2 * bonds);
  std::vector<std::uint32_t> next(offset_.begin(), offset_.end() - 1);
  // Bonds in ascending order: each particle's list comes out sorted by bond.
  for (std::size_t b = 0; b < bonds; ++b) {
    entry_[next[pairs[2 * b]]++] = static_cast<std::uint32_t>(2 * b);
    entry_[next[pairs[2 * b + 1]]++] = static_cast<std::uint32_t>(2 * b + 1);
  }
}

namespace {
std::size_t particles_referred_to(const std::vector<std::uint32_t>& pairs) {
  std::size_t n = 0;
  for (std::uint32_t k : pairs) n = std::max<std::size_t>(n, std::size_t{k} + 1);
  return n;
}
}  // namespace

BondGather::BondGather(const std::vector<std::uint32_t>& pairs) : BondGather(pairs, particles_referred_to(pairs)) {}

namespace {

// f, m += one bond's contribution c for its particle on `side` (1: j, 0: i). Particle j gets
// +force and the moment on j, particle i -force and the moment on i; f + (-1) c is f - c
// exactly, so there is no branch and the bits are the serial loop's.
inline void add_contribution(const double* c, std::uint32_t side, double (&f)[3], double (&m)[3]) {
  const double sign = side ? 1.0 : -1.0;
  const double* moment = c + 3 + 3 * side;
  for (int d = 0; d < 3; ++d) {
    f[d] += sign * c[d];
    m[d] += moment[d];
  }
}

}  // namespace

void BondGather::add(const double* contributions, double* f, double* m) const {
  const std::size_t n = offset_.empty() ? 0 : offset_.size() - 1;
#pragma omp for schedule(static)
  for (std::size_t k = 0; k < n; ++k) {
    double fk[3] = {f[3 * k], f[3 * k + 1], f[3 * k + 2]}, mk[3] = {m[3 * k], m[3 * k + 1], m[3 * k + 2]};
    for (std::uint32_t e = offset_[k]; e < offset_[k + 1]; ++e)
      add_contribution(contributions + kContributionStride * (entry_[e] >> 1), entry_[e] & 1u, fk, mk);
    for (int d = 0; d < 3; ++d) {
      f[3 * k + d] = fk[d];
      m[3 * k + d] = mk[d];
    }
  }
}

void BondGather::add(const double* contributions, double* f, double* m, const double* product, double* fd,
                     double* md) const {
  const std::size_t n = offset_.empty() ? 0 : offset_.size() - 1;
#pragma omp for schedule(static)
  for (std::size_t k = 0; k < n; ++k) {
    double fk[3] = {f[3 * k], f[3 * k + 1], f[3 * k + 2]}, mk[3] = {m[3 * k], m[3 * k + 1], m[3 * k + 2]};
    double fdk[3] = {fd[3 * k], fd[3 * k + 1], fd[3 * k + 2]}, mdk[3] = {md[3 * k], md[3 * k + 1], md[3 * k + 2]};
    for (std::uint32_t e = offset_[k]; e < offset_[k + 1]; ++e) {
      const std::size_t slot = kContributionStride * (entry_[e] >> 1);
      add_contribution(contributions + slot, entry_[e] & 1u, fk, mk);
      add_contribution(product + slot, entry_[e] & 1u, fdk, mdk);
    }
    for (int d = 0; d < 3; ++d) {
      f[3 * k + d] = fk[d];
      m[3 * k + d] = mk[d];
      fd[3 * k + d] = fdk[d];
      md[3 * k + d] = mdk[d];
    }
  }
}

void BondGather::weighted_sum(const double* per_bond, std::size_t width, const double* scale, double* out,
                              std::size_t particles) const {
  const std::size_t n = offset_.empty() ? 0 : offset_.size() - 1;
#pragma omp for schedule(static)
  for (std::size_t k = 0; k < particles; ++k) {
    for (std::size_t w = 0; w < width; ++w) {
      double sum = 0;
      if (k < n)
        for (std::uint32_t e = offset_[k]; e < offset_[k + 1]; ++e) sum += per_bond[width * (entry_[e] >> 1) + w];
      out[width * k + w] = scale[k] * sum;
    }
  }
}

}  // namespace sfrc::dem
