#pragma once
// A half neighbour list: each pair once (row i holds its neighbours j > i) with the pair geometry
// computed once per step, plus the transpose (for each i, the pairs of rows j < i that hold it).
// Sweeps see every neighbour through for_each_neighbor(): the transposed pairs first, then the
// row, i.e. all neighbours in ascending j (the canonical order), with the geometry of the i -> j
// direction. Reversing a pair only negates dx and grad W, which is exact, so every sum comes out
// bit for bit as over a full list, and no sweep writes to another particle (no race, no reduction).
#include <cstdint>
#include <vector>

#include "sim/core/types.hpp"

namespace sim {

/// One neighbour j of particle i as a sweep sees it.
template <int D>
struct PairView {
  std::uint32_t j;
  std::uint32_t k;  ///< the pair's index in the row arrays (for per-pair values a sweep keeps)
  Vec<D> dx;        ///< x_i - x_j (minimum image on periodic axes)
  double r;         ///< |x_i - x_j|
  double w;         ///< W(r, h)
  Vec<D> grad_w;    ///< grad_i W_ij = dW/dr * dx / r
};

template <int D>
struct NeighborList {
  std::vector<std::uint32_t> offset;  ///< the pairs of row i are [offset[i], offset[i+1])
  std::vector<std::uint32_t> j;       ///< the row's neighbour, j > i
  std::vector<Vec<D>> dx;             ///< x_i - x_j of the row's pair
  std::vector<double> r;              ///< |x_i - x_j|
  std::vector<double> w;              ///< W(r, h)
  std::vector<Vec<D>> grad_w;         ///< grad_i W_ij, for the row's particle i
  // Transpose: particle j's neighbours i < j are lower_i[lower_offset[j] .. lower_offset[j+1]),
  // ascending, and their pair is lower_pair[...] (an index into the row arrays).
  std::vector<std::uint32_t> lower_offset, lower_i, lower_pair;
  std::vector<std::uint32_t> cursor;  ///< scratch of build_transpose (kept: no allocation per step)

  std::size_t particles() const { return offset.empty() ? 0 : offset.size() - 1; }
  /// Pairs counted in both directions (the neighbour count summed over particles).
  std::size_t pairs() const { return 2 * j.size(); }
  std::uint32_t neighbors(std::size_t i) const {
    return offset[i + 1] - offset[i] + lower_offset[i + 1] - lower_offset[i];
  }
  /// Calls f(PairView) for every neighbour of i, in ascending j.
  template <class F>
  void for_each_neighbor(std::size_t i, F&& f) const {
    for (std::uint32_t q = lower_offset[i]; q < lower_offset[i + 1]; ++q) {
      const std::uint32_t k = lower_pair[q];
      f(PairView<D>{lower_i[q], k, -dx[k], r[k], w[k], -grad_w[k]});
    }
    for (std::uint32_t k = offset[i]; k < offset[i + 1]; ++k)
      f(PairView<D>{j[k], k, dx[k], r[k], w[k], grad_w[k]});
  }
  /// Bytes held (for the memory report).
  std::size_t bytes() const {
    return (offset.capacity() + j.capacity() + lower_offset.capacity() + lower_i.capacity() +
            lower_pair.capacity() + cursor.capacity()) *
               sizeof(std::uint32_t) +
           (dx.capacity() + grad_w.capacity()) * sizeof(Vec<D>) +
           (r.capacity() + w.capacity()) * sizeof(double);
  }
};

/// resize() that grows capacity by an eighth, not the library's doubling: the pair arrays are most
/// of the memory, and a pair count that creeps up during a run would otherwise leave them with up
/// to twice the room they need.
template <class V>
void fit(V& v, std::size_t n) {
  if (n > v.capacity()) v.reserve(n + n / 8);
  v.resize(n);
}

/// Fills the transpose (lower_*) from the rows; deterministic for any thread count.
template <int D>
void build_transpose(NeighborList<D>& out);

}  // namespace sim
