#include "sim/neighbor/verlet_list.hpp"

#include <algorithm>
#include <limits>

namespace sim {

template <int D>
bool VerletList<D>::moved_too_far(const std::vector<Vec<D>>& x, double half_skin) const {
  // A pair has closed by |d_i - d_j| <= |d_i - c| + |d_j - c| for the displacements d since the
  // search and any common shift c: measured from the middle of the displacements' bounding box, a
  // body in flight (or any rigid translation) never needs a new search; c = 0 is the old rule.
  // Both loops on the step's threads: a minimum, a maximum and an "any" are exact in any order.
  const auto& box = cells_.box();
  const std::size_t n = x.size();
  double lo[D], hi[D];
  for (int a = 0; a < D; ++a) lo[a] = std::numeric_limits<double>::infinity(), hi[a] = -lo[a];
#pragma omp parallel for schedule(static) reduction(min       \
                                                    : lo[:D]) \
    reduction(max                                             \
              : hi[:D]) if (n >= kMinParallelParticles)
  for (std::size_t i = 0; i < n; ++i) {
    const Vec<D> d = box.wrap(x[i] - reference_[i]);
    for (int a = 0; a < D; ++a) lo[a] = std::min(lo[a], d[a]), hi[a] = std::max(hi[a], d[a]);
  }
  Vec<D> c;
  for (int a = 0; a < D; ++a) c[a] = 0.5 * (lo[a] + hi[a]);
  if (!c.allFinite()) return true;  // no particle: search again (a NaN fails the test below)
  const double limit2 = half_skin * half_skin;
  bool far = false;
#pragma omp parallel for schedule(static) reduction(|| : far) if (n >= kMinParallelParticles)
  for (std::size_t i = 0; i < n; ++i)
    far = far || !((box.wrap(x[i] - reference_[i]) - c).squaredNorm() <= limit2);  // NaN: search again
  return far;
}

template <int D>
void VerletList<D>::build(const std::vector<Vec<D>>& x, const Kernel<D>& kernel, NeighborList<D>& out) {
  const double support = kernel.support();
  const bool new_layout = this->layout_.version != searched_layout_;
  if (new_layout || reference_.size() != x.size() || searched_support_ != support ||
      moved_too_far(x, 0.5 * skin_)) {
    skin_ = skin_fraction_ * support;
    // Minimum image needs the search radius below half of every periodic axis.
    const auto& box = cells_.box();
    for (int a = 0; a < D; ++a)
      if (box.periodic[a]) skin_ = std::min(skin_, std::max(0.0, 0.5 * (box.max[a] - box.min[a]) - support));
    cells_.find(x, support + skin_, candidates_, this->layout_);
    searched_layout_ = this->layout_.version;
    reference_ = x;
    searched_support_ = support;
    ++searches_;
  }
  fill_pairs(x, kernel, cells_.box(), candidates_, out);
}

template class VerletList<2>;
template class VerletList<3>;

}  // namespace sim
