#pragma once
// A full (both directions) neighbour list in CSR form with the pair geometry computed once per
// step and reused by every sweep. Pair loops see only this, never the search machinery.
#include <cstdint>
#include <vector>

#include "sim/core/types.hpp"

namespace sim {

template <int D>
struct NeighborList {
  std::vector<std::uint32_t> offset;  ///< neighbours of i are [offset[i], offset[i+1])
  std::vector<std::uint32_t> j;       ///< neighbour index
  std::vector<Vec<D>> dx;             ///< x_i - x_j (minimum image on periodic axes)
  std::vector<double> r;              ///< |x_i - x_j|
  std::vector<double> w;              ///< W(r, h)
  std::vector<Vec<D>> grad_w;         ///< grad_i W_ij = dW/dr * dx / r

  std::size_t particles() const { return offset.empty() ? 0 : offset.size() - 1; }
  std::size_t pairs() const { return j.size(); }
  /// Bytes held (for the memory report).
  std::size_t bytes() const {
    return (offset.capacity() + j.capacity()) * sizeof(std::uint32_t) +
           (dx.capacity() + grad_w.capacity()) * sizeof(Vec<D>) +
           (r.capacity() + w.capacity()) * sizeof(double);
  }
};

}  // namespace sim
