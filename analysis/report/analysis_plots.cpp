#include "analysis/report/analysis_plots.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "analysis/plot/histogram_plot.hpp"
#include "analysis/plot/line_plot.hpp"
#include "analysis/plot/snapshot_plot.hpp"
#include "analysis/statistics/histogram.hpp"

namespace analysis {
namespace {

namespace fs = std::filesystem;
constexpr double kMm = 1e3, kMs = 1e3;
constexpr int kSpeedBins = 22;             ///< 10 m/s bins on the paper's 0-220 m/s scale
constexpr double kSpeedPercentile = 0.99;  ///< the speed axis reaches kSpeedReach times this percentile
constexpr double kSpeedReach = 1.5;

std::string at_time(const AnalysisResult& r) { return fmt::format("t = {:.3f} ms", r.time * kMs); }

std::vector<double> scaled(const std::vector<double>& v, double s) {
  std::vector<double> out(v);
  for (double& x : out) x *= s;
  return out;
}

PlotFile size_histogram(const AnalysisResult& r, const fs::path& dir) {
  const auto& h = r.rock.size_histogram;
  plot::AxesStyle st{"Fragment sizes (" + at_time(r) + ", fragments of >= " +
                         std::to_string(r.options.min_fragment_particles) + " particles)",
                     "equivalent diameter (mm)", "number of fragments"};
  st.log_x = true;
  plot::plot_histogram(dir / "fragment_sizes.png", {{"", scaled(h.edges, kMm), h.counts}}, st);
  return {"fragment_sizes.png", "Number of fragments per log-spaced size bin."};
}

PlotFile cumulative(const AnalysisResult& r, const fs::path& dir) {
  const auto& c = r.rock.cumulative;
  const int n = r.rock.fragment_count;
  std::vector<plot::Series> s{
      {fmt::format("{} counted {}, of their mass", n, n == 1 ? "fragment" : "fragments"), scaled(c.size, kMm),
       c.passing, false, true}};
  const auto& all = r.rock.cumulative_with_debris;
  if (r.rock.debris_class_size > 0.0 && !all.size.empty())
    s.push_back({fmt::format("all material, debris as the finest class (d = {:.2g} mm), of the total mass",
                             r.rock.debris_class_size * kMm),
                 scaled(all.size, kMm), all.passing, false, true});
  std::string caption = "Share of the counted fragments' mass in fragments no larger than d";
  if (s.size() > 1)
    caption +=
        "; and of all the material, fragments below the size cut and the debris (one class at one "
        "particle's equivalent diameter) included";
  if (r.rock.rosin_rammler) {
    // Drawn over the sizes it was fitted to (0 < F < 1), not beyond.
    const auto& f = *r.rock.rosin_rammler;
    plot::Series fit{fmt::format("Rosin-Rammler fit to the {} fragments: n = {:.2f}, d0 = {:.1f} mm", n,
                                 f.shape, f.scale * kMm)};
    const double lo = f.x_min, hi = f.x_max;
    for (int k = 0; k <= 60; ++k) {
      const double d = lo * std::pow(hi / lo, k / 60.0);
      fit.x.push_back(d * kMm);
      fit.y.push_back(1.0 - std::exp(-std::pow(d / f.scale, f.shape)));
    }
    fit.dashed = true;
    s.push_back(fit);
  } else {
    caption +=
        fmt::format("; no fit: {} counted fragments, fewer than the {} a fit needs", n, kMinFragmentsForFit);
  }
  plot::AxesStyle st{"Cumulative mass distribution (" + at_time(r) + ")", "equivalent diameter d (mm)",
                     "mass fraction with size <= d"};
  st.log_x = true;
  st.y_range = {{0.0, 1.05}};
  plot::plot_lines(dir / "cumulative_mass.png", s, st);
  return {"cumulative_mass.png", caption + "."};
}

PlotFile speed_distribution(const ParticleSet& p, const AnalysisResult& r, const fs::path& dir) {
  // The axis reaches the paper's 220 m/s, or 1.5 times the 99th-percentile speed when higher: a
  // few far-flying debris particles do not squeeze the distribution into the first bins. Faster
  // particles are left out and counted in the title.
  std::vector<double> speeds;
  for (const auto& v : p.v) speeds.push_back(v.norm());
  std::vector<double> sorted = speeds;
  std::sort(sorted.begin(), sorted.end());
  const double p999 =
      sorted.empty() ? 0.0 : sorted[std::size_t(kSpeedPercentile * double(sorted.size() - 1))];
  const double top = std::ceil(std::max(r.options.speed_colour_max, 1.2 * p999) / 10.0) * 10.0;
  std::vector<double> frag_v, frag_m, deb_v, deb_m;
  std::size_t faster = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (speeds[i] > top) {
      ++faster;
      continue;
    }
    const bool debris = r.labels.label[i] == kDebris;
    (debris ? deb_v : frag_v).push_back(speeds[i]);
    (debris ? deb_m : frag_m).push_back(p.mass[i] / r.rock.total_mass);
  }
  const int bins = std::max(kSpeedBins, int(top / 10.0));
  const auto hf = linear_histogram(frag_v, frag_m, 0.0, top, bins);
  const auto hd = linear_histogram(deb_v, deb_m, 0.0, top, bins);
  std::string title = "Particle speeds (" + at_time(r) + ")";
  if (faster > 0)
    title += fmt::format(" ({} {} faster than {:g} m/s not shown)", faster,
                         faster == 1 ? "particle" : "particles", top);
  plot::AxesStyle st{title, "speed (m/s)", "mass fraction of the rock per 10 m/s"};
  plot::plot_histogram(dir / "speed_distribution.png",
                       {{"particles in fragments", hf.edges, hf.weights}, {"debris", hd.edges, hd.weights}},
                       st);
  return {"speed_distribution.png",
          "Mass-weighted distribution of particle speeds, fragments and debris" +
              (faster > 0 ? fmt::format(" ({} particles faster than {:g} m/s left out)", faster, top)
                          : std::string()) +
              "."};
}

std::vector<PlotFile> snapshots(const ParticleSet& p, const AnalysisResult& r, const fs::path& dir) {
  plot::SnapshotStyle st;
  st.radius = 0.5 * r.labels.spacing;
  st.title = fmt::format("Fragments at {} ({} counted)", at_time(r), r.rock.fragment_count);
  plot::plot_snapshot_labels(dir / "fragments_by_label.png", p.x, r.labels.label, st);
  std::vector<double> speed;
  for (const auto& v : p.v) speed.push_back(v.norm());
  st.title = "Particle speed at " + at_time(r);
  st.colorbar_label = "speed (m/s)";
  st.vmin = 0.0;
  st.vmax = r.options.speed_colour_max;
  plot::plot_snapshot(dir / "fragments_by_speed.png", p.x, speed, st);
  return {{"fragments_by_label.png", "Particles coloured by fragment label (largest first)."},
          {"fragments_by_speed.png", fmt::format("Particles coloured by speed, 0-{:g} m/s.", st.vmax)}};
}

PlotFile energy(const AnalysisResult& r, const fs::path& dir) {
  const auto& e = *r.energy;
  const double k0 = e.kinetic.empty() || !(e.kinetic[0] > 0.0) ? 1.0 : e.kinetic[0];
  const auto t = scaled(e.time, kMs);
  std::vector<plot::Series> s{{"kinetic", t, scaled(e.kinetic, 1.0 / k0)},
                              {"elastic", t, scaled(e.elastic, 1.0 / k0)},
                              {"dissipated (E0 - kinetic - elastic)", t, scaled(e.dissipated, 1.0 / k0)}};
  plot::AxesStyle st{"Energy partition over the run", "time since contact (ms)",
                     "energy / initial kinetic energy"};
  plot::plot_lines(dir / "energy_partition.png", s, st);
  return {"energy_partition.png",
          "Kinetic, elastic and dissipated energy over time, over the initial kinetic."};
}

}  // namespace

std::vector<PlotFile> write_analysis_plots(const ParticleSet& p, const AnalysisResult& r,
                                           const fs::path& dir) {
  std::vector<PlotFile> out;
  if (r.rock.fragment_count > 0) {
    out.push_back(size_histogram(r, dir));
    out.push_back(cumulative(r, dir));
  }
  if (r.rock.total_mass > 0.0) out.push_back(speed_distribution(p, r, dir));
  for (auto& f : snapshots(p, r, dir)) out.push_back(std::move(f));
  if (r.energy && !r.energy->time.empty()) out.push_back(energy(r, dir));
  return out;
}

}  // namespace analysis
