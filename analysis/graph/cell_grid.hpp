#pragma once
// A sparse uniform cell grid over particle positions: finds all pairs closer than a radius in
// O(N) instead of O(N^2). Cells are sorted keys, not a dense array, so fragments flying far apart
// cost nothing extra in memory.
#include <Eigen/Dense>
#include <algorithm>
#include <array>
#include <cstdint>
#include <vector>

namespace analysis {

class CellGrid {
 public:
  /// Bins `x` (only the first `dim` components are used) into cubic cells of side >= `cell_size`.
  CellGrid(const std::vector<Eigen::Vector3d>& x, int dim, double cell_size);

  double cell_size() const { return cell_; }

  /// Calls f(i, j) once for every unordered pair i != j with |x_i - x_j| < radius.
  /// Requires radius <= cell_size(): then all partners lie in the 3^dim surrounding cells.
  template <class F>
  void for_each_pair_within(double radius, F&& f) const;

 private:
  struct Cell {
    std::uint64_t key;
    std::uint32_t begin, end;  ///< range in order_
  };
  static constexpr int kBits = 21;  ///< bits per axis in a cell key (2^21 cells per axis)
  std::uint64_t key_of(const std::array<std::int64_t, 3>& c) const {
    return (std::uint64_t(c[0]) << (2 * kBits)) | (std::uint64_t(c[1]) << kBits) | std::uint64_t(c[2]);
  }

  const std::vector<Eigen::Vector3d>& x_;
  int dim_;
  double cell_;
  Eigen::Vector3d origin_;
  std::vector<std::uint32_t> order_;                 ///< particle indices sorted by cell key
  std::vector<Cell> cells_;                          ///< occupied cells, sorted by key
  std::vector<std::array<std::int64_t, 3>> coords_;  ///< integer coords of each occupied cell
};

template <class F>
void CellGrid::for_each_pair_within(double radius, F&& f) const {
  const double r2 = radius * radius;
  // Half stencil: each neighbouring cell pair is visited from one side only.
  std::vector<std::array<std::int64_t, 3>> stencil;
  const int zr = dim_ == 3 ? 1 : 0;
  for (std::int64_t dz = -zr; dz <= zr; ++dz)
    for (std::int64_t dy = -1; dy <= 1; ++dy)
      for (std::int64_t dx = -1; dx <= 1; ++dx) {
        const bool positive = dz > 0 || (dz == 0 && (dy > 0 || (dy == 0 && dx > 0)));
        if (positive) stencil.push_back({dx, dy, dz});
      }
  // The cells are visited in key order, and the key of a cell's neighbour at a fixed offset grows
  // with the cell's key: one cursor per offset walks forward through the cells instead of a
  // binary search per lookup.
  constexpr std::int64_t kMax = (std::int64_t(1) << kBits) - 1;
  std::vector<std::size_t> cursor(stencil.size(), 0);
  for (std::size_t c = 0; c < cells_.size(); ++c) {
    const Cell& a = cells_[c];
    for (std::uint32_t p = a.begin; p < a.end; ++p)
      for (std::uint32_t q = p + 1; q < a.end; ++q) {
        const std::uint32_t i = order_[p], j = order_[q];
        if ((x_[i] - x_[j]).squaredNorm() < r2) f(i, j);
      }
    for (std::size_t s = 0; s < stencil.size(); ++s) {
      const auto& cc = coords_[c];
      const std::array<std::int64_t, 3> nc{cc[0] + stencil[s][0], cc[1] + stencil[s][1],
                                           cc[2] + stencil[s][2]};
      if (std::any_of(nc.begin(), nc.end(), [](std::int64_t v) { return v < 0 || v > kMax; })) continue;
      const std::uint64_t key = key_of(nc);
      std::size_t& k = cursor[s];
      while (k < cells_.size() && cells_[k].key < key) ++k;
      if (k == cells_.size() || cells_[k].key != key) continue;
      const Cell* b = &cells_[k];
      for (std::uint32_t p = a.begin; p < a.end; ++p)
        for (std::uint32_t q = b->begin; q < b->end; ++q) {
          const std::uint32_t i = order_[p], j = order_[q];
          if ((x_[i] - x_[j]).squaredNorm() < r2) f(i, j);
        }
    }
  }
}

}  // namespace analysis
