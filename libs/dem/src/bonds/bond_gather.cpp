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

void BondGather::add(const double* contributions, double* f, double* m) const {
  const std::size_t n = offset_.empty() ? 0 : offset_.size() - 1;
  const std::uint32_t* offset = offset_.data();
  const std::uint32_t* entry = entry_.data();
#pragma omp for schedule(static)
  for (std::size_t k = 0; k < n; ++k) {
    double fx = f[3 * k], fy = f[3 * k + 1], fz = f[3 * k + 2];
    double mx = m[3 * k], my = m[3 * k + 1], mz = m[3 * k + 2];
    for (std::uint32_t e = offset[k]; e < offset[k + 1]; ++e) {
      // Particle j of the bond (side 1) gets +force and the moment on j, particle i -force and
      // the moment on i. f + (-1) c is f - c exactly: no branch, the serial loop's bits.
      const std::uint32_t side = entry[e] & 1u;
      const double* c = contributions + kContributionStride * (entry[e] >> 1);
      const double sign = side ? 1.0 : -1.0;
      const double* moment = c + 3 + 3 * side;
      fx += sign * c[0];
      fy += sign * c[1];
      fz += sign * c[2];
      mx += moment[0];
      my += moment[1];
      mz += moment[2];
    }
    f[3 * k] = fx;
    f[3 * k + 1] = fy;
    f[3 * k + 2] = fz;
    m[3 * k] = mx;
    m[3 * k + 1] = my;
    m[3 * k + 2] = mz;
  }
}

}  // namespace sfrc::dem
