#include <fmt/format.h>

#include <algorithm>
#include <limits>
#include <vector>

#include "analysis/report/comparison.hpp"

namespace analysis {
namespace {

// The first contact point: the lowest material of the first snapshot along the impact direction
// (mean position of the particles within half a spacing of the lowest one).
Eigen::Vector3d contact_point(const ParticleSet& first, const Eigen::Vector3d& impact_direction) {
  const Eigen::Vector3d d = impact_direction.normalized();
  double lowest = -std::numeric_limits<double>::infinity();
  for (const auto& x : first.x) lowest = std::max(lowest, x.dot(d));
  const double band = 0.5 * first.spacing.value_or(0.0);
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  int n = 0;
  for (const auto& x : first.x)
    if (x.dot(d) >= lowest - band) {
      sum += x;
      ++n;
    }
  return sum / std::max(n, 1);
}

}  // namespace

ComparedRun load_compared_run(const std::string& path, const ReadOptions& read,
                              std::optional<double> initial_speed, const AnalysisOptions& options) {
  const auto loaded = load_snapshot(path, read, initial_speed, options.impact_direction);
  ComparedRun run{
      std::filesystem::path(path).stem().string(), analyze_loaded(loaded, options), {}, 0, {}, {}};
  if (loaded.provenance.paper_case) run.paper = paper_case_named(*loaded.provenance.paper_case);
  const auto& paper = run.paper;
  ReadOptions at = read;
  at.frame.reset();
  // A paper case comes from a sphfrac run file's scene, so its frames' times are in the metadata.
  const auto frames = paper ? read_run_meta(path).frames : std::vector<FrameMeta>{};
  double last = -std::numeric_limits<double>::infinity();
  for (const auto& f : frames) last = std::max(last, f.time_since_contact);
  if (paper && paper->primary_fracture_time > last) {
    at.time.reset();
    run.cracks_when = fmt::format(
        "the last snapshot ({:g} ms): the run ends before {:g} ms, where the paper "
        "describes primary fracture",
        last * 1e3, paper->primary_fracture_time * 1e3);
  } else if (paper) {
    at.time = paper->primary_fracture_time;
    run.cracks_when = fmt::format("the snapshot nearest {:g} ms, where the paper describes primary fracture",
                                  paper->primary_fracture_time * 1e3);
  } else if (run.result.milestones && run.result.milestones->loading_end) {
    at.time = *run.result.milestones->loading_end;
    run.cracks_when = "the snapshot nearest the end of elastic unloading";
  } else {
    at = read;
    run.cracks_when = "the analysed snapshot";
  }
  const ParticleSet cracked = read_particles(path, at);
  ReadOptions first = read;
  first.time.reset();
  first.frame = 0;
  const Eigen::Vector3d contact = contact_point(read_particles(path, first), options.impact_direction);
  run.cracks = crack_orientation(cracked, contact, options.impact_direction, options.link.damage_threshold);
  run.cracks_time = cracked.time;
  return run;
}

}  // namespace analysis
