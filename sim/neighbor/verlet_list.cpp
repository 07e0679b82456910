#include "sim/neighbor/verlet_list.hpp"

#include <algorithm>
#include <limits>

namespace sim {

template <int D>
bool VerletList<D>::moved_too_far(const std::vector<Vec<D>>& x, double half_skin) const {
  // A pair has closed by |d_i - d_j| <= |d_i - c| + |d_j - c| for the displacements d since the
  // search and any common shift c: measured from the middle of the displacements' bounding box, a
  // body in flight (or any rigid translation) never needs a new search; c = 0 is the old rule.
  const auto& box = cells_.box();
  Vec<D> lo = Vec<D>::Constant(std::numeric_limits<double>::infinity()), hi = -lo;
  for (std::size_t i = 0; i < x.size(); ++i) {
    const Vec<D> d = box.wrap(x[i] - reference_[i]);
    lo = lo.cwiseMin(d);
    hi = hi.cwiseMax(d);
  }
  const Vec<D> c = 0.5 * (lo + hi);
  if (!c.allFinite()) return true;  // NaN (or no particle): search again
  const double limit2 = half_skin * half_skin;
  for (std::size_t i = 0; i < x.size(); ++i)
    if (!((box.wrap(x[i] - reference_[i]) - c).squaredNorm() <= limit2)) return true;  // NaN: search again
  return false;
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
