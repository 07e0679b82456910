#pragma once
// Verlet list: the cell list searches a radius of support + skin, and only when some particle has
// moved more than skin/2 since that search, relative to the particles' common motion (so no pair
// can have closed by more than the skin).
// Every step in between just filters the candidates and computes the pairs' kernel values. The output is
// the canonical neighbour order (ascending j), identical to a fresh cell-list search.
#include <cstdint>

#include "sim/neighbor/cell_list.hpp"

namespace sim {

template <int D>
class VerletList final : public NeighborSearch<D> {
 public:
  /// skin as a fraction of the kernel support; narrowed where a periodic box is too thin for it.
  explicit VerletList(PeriodicBox<D> box = {}, double skin_fraction = 0.15)
      : cells_(box), skin_fraction_(skin_fraction) {}
  void build(const std::vector<Vec<D>>& x, const Kernel<D>& kernel, NeighborList<D>& out) override;
  std::int64_t searches() const { return searches_; }  ///< cell-list searches so far

 private:
  bool moved_too_far(const std::vector<Vec<D>>& x, double half_skin) const;

  CellList<D> cells_;
  double skin_fraction_;

  double searched_support_ = 0;        ///< the support the candidates were found for
  std::uint64_t searched_layout_ = 0;  ///< GhostLayout::version they were found for
  double skin_ = 0;
  std::vector<Vec<D>> reference_;  ///< positions at the last search
  PairIndex candidates_;
  std::int64_t searches_ = 0;
};

}  // namespace sim
