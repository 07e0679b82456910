#pragma once
// Neighbour search interface. The solver depends only on this, so a distributed (MPI halo)
// search can replace the cell list without touching the physics.
#include <cstdint>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#include "sim/kernel/kernels.hpp"
#include "sim/neighbor/neighbor_list.hpp"

namespace sim {

/// The search cannot represent the particles' pairs (the solver stops the run with its last good
/// state): a grid too large for the region they spread over, or more pairs than 32-bit indices hold.
struct NeighborSearchError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

/// Turns the per-row counts in offset[i + 1] into row offsets (offset[0] = 0), refusing a total
/// that 32-bit pair indices cannot hold instead of letting it wrap.
inline void counts_to_offsets(std::vector<std::uint32_t>& offset) {
  std::uint64_t total = 0;
  for (std::size_t i = 1; i < offset.size(); ++i) {
    total += offset[i];
    if (total > std::numeric_limits<std::uint32_t>::max())
      throw NeighborSearchError("more than 2^32 - 1 neighbour pairs (" + std::to_string(offset.size() - 1) +
                                " particles): the pair indices are 32-bit; fewer particles per process "
                                "(a coarser spacing, or more MPI processes) are needed");
    offset[i] = static_cast<std::uint32_t>(total);
  }
}

template <int D>
class NeighborSearch {
 public:
  virtual ~NeighborSearch() = default;
  /// Rebuild `out` for positions x with the given kernel (support radius = kernel.support()).
  virtual void build(const std::vector<Vec<D>>& x, const Kernel<D>& kernel, NeighborList<D>& out) = 0;
};

}  // namespace sim
