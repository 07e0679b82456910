#include "analysis/report/report_md.hpp"

#include <algorithm>

#include "analysis/report/format.hpp"

namespace analysis {
namespace {

using format::num;
using format::percent;

std::string speed(const std::optional<double>& v) { return v ? num(*v) + " m/s" : "n/a"; }

void inputs(std::ostream& o, const AnalysisResult& r) {
  const auto& p = r.provenance;
  o << "## Inputs\n\n| | |\n|---|---|\n";
  o << "| input file | `" << p.input << "` |\n";
  o << "| snapshot | " << (p.selection.empty() ? "as read" : p.selection) << ", t = " << num(r.time * 1e3, 5)
    << " ms |\n";
  o << "| dimension, particles | " << r.dim << "D, " << r.particle_count << " |\n";
  if (!p.scene_file.empty()) o << "| scene | `" << p.scene_file << "` |\n";
  if (!p.version.empty()) o << "| written by | " << p.version << " |\n";
  if (p.seed) o << "| seed | " << *p.seed << " |\n";
  if (!p.flaw_mode.empty())
    o << "| flaw mode | " << p.flaw_mode
      << (p.flaw_mode == "weibull" ? " (the seed draws the flaws)" : " (the seed changes nothing)") << " |\n";
  o << "\n";
}

void thresholds(std::ostream& o, const AnalysisResult& r) {
  const auto& l = r.labels;
  const auto& opt = r.options;
  o << "## Thresholds\n\n";
  o << "- Debris: particles with damage >= " << num(l.damage_threshold) << " (fully damaged fines).\n";
  o << "- Link length: " << num(l.link_length * 1e3) << " mm";
  if (!opt.link.link_length) o << " = " << num(opt.link.link_factor) << " x spacing";
  o << "; spacing " << num(l.spacing * 1e3) << " mm"
    << (l.spacing_estimated ? " (median nearest-neighbour distance; the input states none)"
                            : " (from the input)")
    << ".\n";
  o << "- Counted fragments: at least " << opt.min_fragment_particles << " particles.\n";
  o << "- Impact direction: (" << num(opt.impact_direction.x()) << ", " << num(opt.impact_direction.y())
    << ", " << num(opt.impact_direction.z()) << ").\n";
  if (opt.reference)
    o << "- Restitution reference: mean speed " << num(opt.reference->mean_speed) << " m/s, from "
      << opt.reference->source << ".\n";
  else
    o << "- Restitution: no reference before impact (give `--initial-speed`, or a run with a first frame).\n";
  o << "\n";
}

void results(std::ostream& o, const AnalysisResult& r) {
  const auto& s = r.rock;
  const auto& re = r.restitution;
  o << "## Results\n\n| quantity | value | definition |\n|---|---|---|\n";
  o << "| fragment_count | " << s.fragment_count << " | fragments of >= " << r.options.min_fragment_particles
    << " particles (" << s.fragment_count_all << " of any size) |\n";
  o << "| largest_fragment_mass_fraction | " << percent(s.largest_fragment_mass_fraction)
    << " | of the rock |\n";
  o << "| debris_mass_fraction | " << percent(s.debris_mass_fraction) << " | fully damaged particles |\n";
  o << "| small_fragment_mass_fraction | " << percent(s.small_fragment_mass_fraction)
    << " | fragments below the size cut |\n";
  o << "| mean_damage | " << num(s.mean_damage) << " | mean over particles |\n";
  o << "| direction_index | " << num(s.direction_index)
    << " | mass-weighted share of fragment momentum along the impact axis (1 vertical, 0 sideways) |\n";
  o << "| mean_fragment_speed | " << speed(s.mean_fragment_speed)
    << " | mass-weighted, counted fragments |\n";
  o << "| max_debris_speed | " << speed(s.max_debris_speed) << " | fastest debris particle |\n";
  o << "| restitution_mean_speed | " << (re ? num(re->mean_speed_ratio) : "n/a")
    << " | mass-weighted mean particle speed after / before (the paper's definition) |\n";
  o << "| restitution_com | " << (re ? num(re->com_ratio) : "n/a")
    << " | centre-of-mass velocity along the impact axis, after / before |\n\n";
  const auto& k = r.kinetic;
  const double total = k.total;
  const auto share = [total](double v) { return total > 0 ? percent(v / total) : std::string("n/a"); };
  o << "Kinetic energy " << num(k.total) << (r.dim == 2 ? " J/m" : " J") << ": fragment translation "
    << share(k.fragment_translation) << ", fragment rotation " << share(k.fragment_rotation)
    << ", motion inside fragments " << share(k.fragment_internal) << ", debris " << share(k.debris)
    << ".\n\n";
}

void distribution(std::ostream& o, const AnalysisResult& r) {
  const auto& s = r.rock;
  o << "## Size distribution\n\n";
  if (std::size_t(s.fragment_count) < kMinFragmentsForFit) {
    o << "- No fits: " << s.fragment_count
      << (s.fragment_count == 1 ? " counted fragment" : " counted fragments") << ", fewer than the "
      << kMinFragmentsForFit
      << " a fit needs (with fewer, a two-parameter fit's exponent is as uncertain as its value).\n\n";
    return;
  }
  o << "- Power law N(>= m) ~ m^-b over the " << s.fragment_count << " counted fragments' masses: b = "
    << (s.power_law ? num(s.power_law->exponent) + " (R^2 " + num(s.power_law->r2, 3) + ", " +
                          std::to_string(s.power_law->n) + " distinct masses)"
                    : "n/a")
    << ".\n";
  o << "- Rosin-Rammler F(d) = 1 - exp(-(d/d0)^n) on the cumulative mass distribution of the "
    << s.fragment_count << " counted fragments: "
    << (s.rosin_rammler
            ? "n = " + num(s.rosin_rammler->shape) + ", d0 = " + num(s.rosin_rammler->scale * 1e3) +
                  " mm (R^2 " + num(s.rosin_rammler->r2, 3) + ", fitted on " +
                  std::to_string(s.rosin_rammler->n) + " points with 0 < F < 1, d = " +
                  num(s.rosin_rammler->x_min * 1e3) + " to " + num(s.rosin_rammler->x_max * 1e3) + " mm)"
            : "n/a")
    << ".\n\n";
}

void energy(std::ostream& o, const AnalysisResult& r) {
  if (!r.milestones) return;
  const auto& m = *r.milestones;
  o << "## Energy over the run\n\n| quantity | value |\n|---|---|\n";
  o << "| minimum KE / initial KE | " << percent(m.min_kinetic_ratio) << " at "
    << num(m.time_of_min_kinetic * 1e3) << " ms |\n";
  o << "| peak elastic energy / initial KE | " << percent(m.peak_elastic_ratio) << " at "
    << num(m.time_of_peak_elastic * 1e3) << " ms |\n";
  if (m.loading_start && m.loading_end)
    o << "| elastic loading-unloading duration | " << num((*m.loading_end - *m.loading_start) * 1e3)
      << " ms (elastic energy above " << num(kElasticOnsetFraction * 100) << " % of its peak) |\n";
  o << "| KE lost by the end | " << percent(m.kinetic_lost_fraction) << " |\n";
  if (r.history && !r.history->mean_damage.empty())
    o << "| final mean damage (run time series, as the solver weights it) | "
      << num(r.history->mean_damage.back()) << " |\n";
  o << "\n";
}

void largest(std::ostream& o, const AnalysisResult& r) {
  const std::size_t n = std::min<std::size_t>(r.fragments.size(), 10);
  if (n == 0) return;
  o << "## Largest fragments\n\n| label | particles | mass share | d_eq (mm) | speed (m/s) | angle to impact "
       "(deg) | omega (rad/s) | solidity | aspect | mean damage "
       "|\n|---|---|---|---|---|---|---|---|---|---|\n";
  for (std::size_t k = 0; k < n; ++k) {
    const auto& f = r.fragments[k];
    const double w = r.dim == 3 ? f.angular_velocity.norm() : f.angular_velocity.z();
    o << "| " << f.label << " | " << f.count << " | " << percent(f.mass / r.rock.total_mass) << " | "
      << num(f.equivalent_diameter * 1e3) << " | " << num(f.speed) << " | " << num(f.angle_to_impact_deg)
      << " | " << num(w) << " | " << num(f.solidity, 3) << " | " << num(f.aspect_ratio, 3) << " | "
      << num(f.mean_damage, 3) << " |\n";
  }
  o << "\nAll fragments: `fragments.csv`; every number above: `summary.json`.\n\n";
}

}  // namespace

void write_report_md(std::ostream& o, const AnalysisResult& r, const std::vector<PlotFile>& plots) {
  o << "# Fragment analysis: " << r.provenance.input << "\n\n";
  if (!r.provenance.run_end.empty())
    o << (r.provenance.run_unfinished ? "**The run did not complete.** " : "")
      << "How the run ended: " << r.provenance.run_end << ".\n\n";
  o << "Written by `sphfrac analyze`. Units SI"
    << (r.dim == 2 ? "; 2D masses and energies per metre of depth" : "")
    << ". Definitions: docs/analysis.md.\n\n";
  inputs(o, r);
  thresholds(o, r);
  results(o, r);
  distribution(o, r);
  energy(o, r);
  largest(o, r);
  if (!plots.empty()) o << "## Plots\n\n";
  for (const auto& p : plots) o << "![" << p.caption << "](" << p.file << ")\n\n" << p.caption << "\n\n";
}

}  // namespace analysis
