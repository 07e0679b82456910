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

/// The particles a process holds when some are ghost copies of other processes' particles
/// (sim/parallel): the owned ones first, then the ghosts. Each pair is then kept in the row of its
/// lower id and every row in ascending id, so a particle's neighbours come in ascending id (its sums
/// the same bits whichever process holds it, wherever the neighbours sit in the arrays); pairs of
/// two ghosts are left out (nobody sums over them). Without ghosts the index order is the id order
/// (particles are never reordered), and the search runs as it always did.
struct GhostLayout {
  const std::int64_t* id = nullptr;  ///< the particles' ids (in any order)
  std::size_t owned = 0;             ///< particles [0, owned) are owned, the rest ghosts
  std::uint64_t version = 0;         ///< changes whenever the set of ghosts changes
  bool any(std::size_t n) const { return id && owned < n; }
};

template <int D>
class NeighborSearch {
 public:
  virtual ~NeighborSearch() = default;
  /// Rebuild `out` for positions x with the given kernel (support radius = kernel.support()).
  virtual void build(const std::vector<Vec<D>>& x, const Kernel<D>& kernel, NeighborList<D>& out) = 0;
  /// The layout of the next builds (set again whenever the ghosts change; none by default).
  void set_layout(const GhostLayout& layout) { layout_ = layout; }

 protected:
  GhostLayout layout_;
};

}  // namespace sim
