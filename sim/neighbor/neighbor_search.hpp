#pragma once
// Neighbour search interface. The solver depends only on this, so a distributed (MPI halo)
// search can replace the cell list without touching the physics.
#include <vector>

#include "sim/kernel/kernels.hpp"
#include "sim/neighbor/neighbor_list.hpp"

namespace sim {

template <int D>
class NeighborSearch {
 public:
  virtual ~NeighborSearch() = default;
  /// Rebuild `out` for positions x with the given kernel (support radius = kernel.support()).
  virtual void build(const std::vector<Vec<D>>& x, const Kernel<D>& kernel, NeighborList<D>& out) = 0;
};

}  // namespace sim
