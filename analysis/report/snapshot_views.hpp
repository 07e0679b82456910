#pragma once
// What a snapshot picture shows: a 2D set as it is; a 3D set as a slice through its mid-plane and
// as a projection along z, so that the inside of a body can be seen as well as its outline.
#include <string>
#include <vector>

#include "analysis/io/particle_set.hpp"

namespace analysis {

struct SnapshotView {
  std::string name;                  ///< file-name part: "" (2D), "slice", "projection"
  std::string caption;               ///< said in the picture's title, short, e.g. "slice |z-20.0|<2.0 mm"
  std::vector<std::size_t> members;  ///< particles drawn, indices into the set
  double radius = 0.0;               ///< disc radius (m); 0: the plot's own choice
};

/// 2D: one view of every particle. 3D: the slice of particles within one spacing of the
/// mass-weighted mean z, and the projection of all along z (the highest value in front). The
/// spacing is the set's own, else the median nearest-neighbour distance.
std::vector<SnapshotView> snapshot_views(const ParticleSet& p);

}  // namespace analysis
