#pragma once
// Cell-list pair search: bin particles into cells no smaller than the search radius, then test
// only the 3^D surrounding cells. Each pair comes out once, in the row of its lower index, and
// every row in ascending order, the canonical order of a NeighborList: sums over neighbours are
// then the same whichever search produced the list, run to run and for any thread count.
#include "sim/neighbor/neighbor_search.hpp"

namespace sim {

/// Neighbour indices only, CSR: the neighbours j > i of i are j[offset[i] .. offset[i+1]), ascending.
/// With ghosts (GhostLayout), "j > i" and "ascending" are by id: key[i] is i's place in id order and
/// by_key the particles in that order (both empty without ghosts: the index order is the id order).
struct PairIndex {
  std::vector<std::uint32_t> offset, j;
  std::vector<std::uint32_t> key, by_key;
};

template <int D>
class CellList final : public NeighborSearch<D> {
 public:
  explicit CellList(PeriodicBox<D> box = {}) : box_(box) {}
  /// All pairs closer than `radius` (minimum image on periodic axes), each once: j > i in row i
  /// (by id, and no pair of two ghosts, when `layout` has ghosts).
  void find(const std::vector<Vec<D>>& x, double radius, PairIndex& out, const GhostLayout& layout = {});
  void build(const std::vector<Vec<D>>& x, const Kernel<D>& kernel, NeighborList<D>& out) override;
  const PeriodicBox<D>& box() const { return box_; }

 private:
  PeriodicBox<D> box_;
  PairIndex index_;
  // Scratch reused between builds (no allocation in the steady state).
  std::vector<std::uint32_t> cell_of_, cell_start_, sorted_, cursor_;
};

/// The pairs of `candidates` that lie inside the kernel support, with their kernel values (W, dW/dr / r),
/// in the candidates' order.
template <int D>
void fill_pairs(const std::vector<Vec<D>>& x, const Kernel<D>& kernel, const PeriodicBox<D>& box,
                const PairIndex& candidates, NeighborList<D>& out);

/// Fills the transpose (lower_*) from the rows, visiting rows in `row_order` (empty: index order), so
/// that each particle's lower pairs come in that order; deterministic for any thread count.
template <int D>
void build_transpose(NeighborList<D>& out, const std::vector<std::uint32_t>& row_order);

/// Brute-force O(N^2) search with the same output, for tests.
template <int D>
void brute_force_neighbors(const std::vector<Vec<D>>& x, const Kernel<D>& kernel, const PeriodicBox<D>& box,
                           NeighborList<D>& out);

}  // namespace sim
