#include "analysis/report/snapshot_pictures.hpp"

#include <fmt/format.h>

#include <cmath>

#include "analysis/io/read_particles.hpp"
#include "analysis/plot/snapshot_plot.hpp"
#include "analysis/report/snapshot_views.hpp"

namespace analysis {

std::vector<std::filesystem::path> write_snapshot_pictures(const std::string& run_h5,
                                                           const std::filesystem::path& out,
                                                           const SnapshotPictureOptions& options) {
  std::filesystem::create_directories(out);
  std::vector<std::optional<double>> times(options.times.begin(), options.times.end());
  if (times.empty()) times.push_back(std::nullopt);  // last frame
  const std::string stem = std::filesystem::path(run_h5).stem().string();
  std::vector<std::filesystem::path> written;
  for (const auto& t : times) {
    ReadOptions read;
    read.time = t;
    const ParticleSet p = read_particles(run_h5, read);
    const std::string tag = fmt::format("{:04.0f}us", p.time * 1e6);
    const std::string when = fmt::format("t = {:.3f} ms", p.time * 1e3);
    const auto views = snapshot_views(p);
    auto draw = [&](const std::string& what, const std::vector<double>& value, plot::SnapshotStyle style) {
      for (const auto& view : views) {
        std::vector<Eigen::Vector3d> x;
        std::vector<double> v;
        for (std::size_t i : view.members) x.push_back(p.x[i]), v.push_back(value[i]);
        plot::SnapshotStyle s = style;
        s.title = view.caption.empty() ? fmt::format("{}: {} at {}", stem, what, when)
                                       : fmt::format("{}: {} at {}, {}", stem, what, when, view.caption);
        s.radius = view.radius;
        const std::string name = view.name.empty() ? what : what + "_" + view.name;
        const auto png = out / fmt::format("{}_{}_{}.png", stem, name, tag);
        plot::plot_snapshot(png, x, v, s);
        written.push_back(png);
      }
    };
    if (!p.von_mises.empty())
      draw("von_mises", p.von_mises,
           {.colorbar_label = "von Mises stress (GPa)",
            .vmin = 0,
            .vmax = options.stress_max,
            .value_scale = 1e-9});
    draw("damage", p.damage, {.colorbar_label = "damage", .vmin = 0, .vmax = 1});
    std::vector<double> speed(p.size());
    for (std::size_t i = 0; i < p.size(); ++i) speed[i] = p.v[i].norm();
    draw("speed", speed, {.colorbar_label = "speed (m/s)", .vmin = 0, .vmax = options.speed_max});
  }
  return written;
}

}  // namespace analysis
