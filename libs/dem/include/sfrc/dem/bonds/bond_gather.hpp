#pragma once
// Deterministic parallel sums of bond forces onto particles. A bond set's kernel writes each
// bond's contribution (force on j, moment on i, moment on j) to its own slot, in parallel over
// bonds; the gather then sums, in parallel over particles, each particle's contributions in
// ascending bond order. That is the order of a serial scatter loop, so the forces have the same
// bits as the serial loop's, on any number of threads. The price is one write and two reads of
// 72 bytes per bond, against the race-free scatter of a colouring whose sum order would change
// with the thread count.
#include <cstddef>
#include <cstdint>
#include <vector>

namespace sfrc::dem {

// Doubles per bond in a contributions array: force on j (i receives minus it), moment on i,
// moment on j.
constexpr std::size_t kContributionStride = 9;

// Below this many bonds a parallel region costs more than it saves.
constexpr std::size_t kParallelBonds = 4096;

// Bonds per block of an energy sum: blocks are summed in order, so the total has the same bits
// on any number of threads.
constexpr std::size_t kSumBlock = 4096;

class BondGather {
 public:
  BondGather() = default;
  // pairs: [m][2] particle indices, each below `particles`.
  BondGather(const std::vector<std::uint32_t>& pairs, std::size_t particles);
  // The particles up to the last one a bond refers to (those past it have nothing to gather).
  explicit BondGather(const std::vector<std::uint32_t>& pairs);

  // f, m ([n][3]) += the contributions ([m][kContributionStride]) in ascending bond order per
  // particle. A work-sharing loop: called inside a parallel region it splits the particles among
  // its threads (and ends on a barrier), outside one it runs serially.
  void add(const double* contributions, double* f, double* m) const;
  // Two sets of contributions in one pass over the particles' lists: the forces into (f, m),
  // the stiffness product into (fd, md).
  void add(const double* contributions, double* f, double* m, const double* product, double* fd, double* md) const;

  // out[k][w] = scale[k] x the sum, in ascending bond order, of per_bond[b][w] over particle k's
  // bonds (both ends get the bond's value), w < width; out holds `particles` rows (those no bond
  // refers to get 0). A work-sharing loop, as add().
  void weighted_sum(const double* per_bond, std::size_t width, const double* scale, double* out,
                    std::size_t particles) const;

  std::size_t bytes() const { return (offset_.size() + entry_.size()) * sizeof(std::uint32_t); }

 private:
  std::vector<std::uint32_t> offset_;  // [n + 1]: particle k's entries are entry_[offset_[k] .. offset_[k+1])
  std::vector<std::uint32_t> entry_;   // 2 b + 1 where the particle is bond b's j, 2 b where it is its i
};

}  // namespace sfrc::dem
