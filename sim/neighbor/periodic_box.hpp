#pragma once
// The periodic box separations wrap in (minimum image), shared by the searches and the pair list.
#include <array>
#include <cmath>

#include "sim/core/types.hpp"

namespace sim {

/// Axis-aligned periodic box (only axes with periodic[a] set wrap).
template <int D>
struct PeriodicBox {
  std::array<bool, D> periodic{};
  Vec<D> min = Vec<D>::Zero(), max = Vec<D>::Zero();
  bool any() const {
    for (bool p : periodic)
      if (p) return true;
    return false;
  }
  /// Minimum-image separation vector.
  Vec<D> wrap(Vec<D> d) const {
    for (int a = 0; a < D; ++a)
      if (periodic[a]) {
        const double L = max[a] - min[a];
        d[a] -= L * std::round(d[a] / L);
      }
    return d;
  }
  /// Map a position back into the box on periodic axes.
  Vec<D> fold(Vec<D> x) const {
    for (int a = 0; a < D; ++a)
      if (periodic[a]) {
        const double L = max[a] - min[a];
        x[a] -= L * std::floor((x[a] - min[a]) / L);
      }
    return x;
  }
};

}  // namespace sim
