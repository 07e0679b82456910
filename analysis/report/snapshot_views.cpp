#include "analysis/report/snapshot_views.hpp"

#include <fmt/format.h>

#include <numeric>

#include "analysis/graph/nearest_neighbor.hpp"

namespace analysis {
namespace {
/// Slice half-width in spacings: a hair under one, so that on a lattice with a layer at the centre
/// the layers one spacing away (exactly, give or take roundoff) are left out: one layer thick, or
/// two when the centre lies between layers.
constexpr double kSliceHalfWidth = 0.99;
}  // namespace

std::vector<SnapshotView> snapshot_views(const ParticleSet& p) {
  std::vector<std::size_t> all(p.size());
  std::iota(all.begin(), all.end(), 0);
  if (p.dim != 3) return {{"", "", all, 0.0}};
  const double dx = p.spacing ? *p.spacing : median_nearest_neighbor_distance(p.x, p.id, 3);
  double mz = 0.0, m = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const double w = p.mass.empty() ? 1.0 : p.mass[i];
    mz += w * p.x[i].z(), m += w;
  }
  const double zc = m > 0.0 ? mz / m : 0.0;
  SnapshotView slice{"slice", fmt::format("slice |z-{:.1f}|<{:.1f} mm", zc * 1e3, dx * 1e3), {}, 0.5 * dx};
  for (std::size_t i = 0; i < p.size(); ++i)
    if (std::abs(p.x[i].z() - zc) < kSliceHalfWidth * dx) slice.members.push_back(i);
  // Projected lattice columns coincide, so the plot's nearest-neighbour disc size would be zero.
  SnapshotView projection{"projection", "z projection (max)", all, 0.5 * dx};
  return {slice, projection};
}

}  // namespace analysis
