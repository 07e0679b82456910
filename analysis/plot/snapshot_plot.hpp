#pragma once
// Pictures of a particle snapshot: each particle a filled disc, coloured by a scalar on a fixed
// range with a colour bar (von Mises 0-5 GPa, damage 0-1, speed 0-220 m/s in the paper), or by
// fragment label. 3D sets are drawn as their projection on the x-y plane.
#include <Eigen/Dense>
#include <filesystem>
#include <string>
#include <vector>

namespace analysis::plot {

struct SnapshotStyle {
  std::string title = {};
  std::string colorbar_label = {};  ///< e.g. "von Mises stress (GPa)"
  double vmin = 0.0, vmax = 1.0;    ///< colour range; values outside are clamped (shown by caps)
  double value_scale = 1.0;         ///< colour bar shows value * value_scale (e.g. 1e-9 for GPa)
  double radius = 0.0;              ///< disc radius (m); 0: half the median nearest-neighbour distance
  double length_scale = 1e3;        ///< axes show metres * length_scale
  std::string length_unit = "mm";
  int width = 1100, height = 900;
};

/// The region a snapshot picture shows (m): every particle unless a few fly far from the rest.
/// Per axis the frame spans the 0.5th to the 99.5th percentile, widened on each side by half the
/// larger of the two spans, and no more than the data; particles beyond it (far-flying debris) are
/// left out, and the picture's title says how many.
struct SnapshotFrame {
  double x0 = 0, x1 = 0, y0 = 0, y1 = 0;
  std::size_t outside = 0;  ///< particles outside the frame
};
SnapshotFrame snapshot_frame(const std::vector<Eigen::Vector3d>& x);

/// Particles coloured by `value` (same length as `x`).
void plot_snapshot(const std::filesystem::path& png, const std::vector<Eigen::Vector3d>& x,
                   const std::vector<double>& value, const SnapshotStyle& style);

/// Particles coloured by fragment label (cyclic colours, label < 0 = debris in grey), with a
/// legend for the largest few fragments. Uses style's title, radius, lengths and size only.
void plot_snapshot_labels(const std::filesystem::path& png, const std::vector<Eigen::Vector3d>& x,
                          const std::vector<int>& label, const SnapshotStyle& style);

}  // namespace analysis::plot
