// With ghosts (GhostLayout), the search orders every owned particle's neighbours by id, whatever
// their places in the arrays, and leaves out pairs of two ghosts: the sums of a particle are then
// the same bits whichever process holds it. Checked against the same points held without ghosts,
// in id order (the layout of a run alone).
#include <gtest/gtest.h>

#include <algorithm>
#include <numeric>
#include <random>
#include <vector>

#include "sim/neighbor/cell_list.hpp"
#include "sim/neighbor/verlet_list.hpp"

namespace {

template <class Search>
void check_ordering_by_id() {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(0, 1);
  const std::size_t n = 600, owned = 350;
  std::vector<sim::Vec<2>> by_id(n);
  for (auto& p : by_id) p = {u(rng), 0.5 * u(rng)};
  const auto kernel = sim::Kernel<2>::make("wendland_c2", 0.03);
  // Alone: index = id.
  sim::NeighborList<2> alone;
  Search().build(by_id, kernel, alone);
  // Spread: the ids in a shuffled order, the first `owned` of them owned.
  std::vector<std::int64_t> id(n);
  std::iota(id.begin(), id.end(), 0);
  std::shuffle(id.begin(), id.end(), rng);
  std::vector<sim::Vec<2>> x(n);
  for (std::size_t i = 0; i < n; ++i) x[i] = by_id[id[i]];
  Search search;
  search.set_layout({id.data(), owned, 1});
  sim::NeighborList<2> spread;
  search.build(x, kernel, spread);
  for (std::size_t i = 0; i < owned; ++i) {
    std::vector<std::int64_t> got, want;
    std::vector<double> got_w, want_w;
    spread.for_each_neighbor(
        i, [&](const sim::PairView<2>& q) { got.push_back(id[q.j]), got_w.push_back(q.w); });
    alone.for_each_neighbor(static_cast<std::size_t>(id[i]),
                            [&](const sim::PairView<2>& q) { want.push_back(q.j), want_w.push_back(q.w); });
    ASSERT_EQ(got, want) << "owned particle " << i << " (id " << id[i] << ")";
    ASSERT_EQ(got_w, want_w);  // the same kernel values, bit for bit
  }
  // No pair of two ghosts in the rows.
  for (std::size_t i = owned; i < n; ++i)
    for (std::uint32_t k = spread.offset[i]; k < spread.offset[i + 1]; ++k) EXPECT_LT(spread.j[k], owned);
}

TEST(GhostLayout, CellListOrdersNeighboursByIdAndDropsGhostPairs) {
  check_ordering_by_id<sim::CellList<2>>();
}
TEST(GhostLayout, VerletListOrdersNeighboursByIdAndDropsGhostPairs) {
  check_ordering_by_id<sim::VerletList<2>>();
}

}  // namespace
