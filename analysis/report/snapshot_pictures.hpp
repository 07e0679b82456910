#pragma once
// Pictures like the paper's Figs. 1-3 and 5: particles coloured by von Mises stress (0-5 GPa),
// damage (0-1) and speed (0-220 m/s), one PNG per quantity per requested time.
#include <filesystem>
#include <string>
#include <vector>

namespace analysis {

struct SnapshotPictureOptions {
  std::vector<double> times;  ///< times since contact (s); empty: the run's requested frame times, else last
  double stress_max = 5e9;    ///< Pa (paper: 5 GPa)
  double speed_max = 220.0;   ///< m/s (paper: 220 m/s)
};

/// Writes <out>/<stem>_<quantity>_<t in us>us.png (2D), or for a 3D run a mid-plane slice and a
/// projection along z, <stem>_<quantity>_slice_... and _projection_... (snapshot_views.hpp); returns
/// the files written.
std::vector<std::filesystem::path> write_snapshot_pictures(const std::string& run_h5,
                                                           const std::filesystem::path& out,
                                                           const SnapshotPictureOptions& options);

}  // namespace analysis
