#include "analysis/report/load_snapshot.hpp"

#include <fmt/format.h>

#include "analysis/report/scene_facts.hpp"

namespace analysis {
namespace {

std::string selection(const ReadOptions& r) {
  if (r.frame) return fmt::format("frame {}", *r.frame);
  if (r.time) return fmt::format("snapshot nearest t = {:g} s", *r.time);
  return "last snapshot";
}

}  // namespace

LoadedSnapshot load_snapshot(const std::string& path, const ReadOptions& read,
                             std::optional<double> initial_speed, const Eigen::Vector3d& impact_direction) {
  LoadedSnapshot out;
  out.particles = read_particles(path, read);
  out.provenance.input = path;
  out.provenance.selection = selection(read);
  const bool ours = detect_format(path) == InputFormat::kSphfracHdf5;
  if (ours) {
    const RunMeta meta = read_run_meta(path, false);  // provenance only: no frame file opened
    out.provenance.scene_file = meta.scene_file;
    out.provenance.version = meta.version;
    out.provenance.seed = meta.seed;
    const SceneFacts facts = scene_facts(meta.scene_toml);
    out.provenance.flaw_mode = facts.flaw_mode;
    out.provenance.paper_case = facts.paper_case;
    const RunEndRecord end = read_run_end(path);
    out.provenance.run_end = end.summary();
    out.provenance.run_unfinished = end.format_version >= 2 && !end.completed();
    out.history = run_history(read_timeseries(path), path);
  }
  if (initial_speed) {
    out.reference = reference_from_speed(*initial_speed, impact_direction);
    return out;
  }
  ReadOptions first = read;
  first.time.reset();
  first.frame = 0;
  ParticleSet before = read_particles(path, first);
  if (before.time == out.particles.time && before.size() == out.particles.size() &&
      before.x == out.particles.x) {
    out.note = "the file holds no earlier snapshot; give --initial-speed for restitution";
    return out;
  }
  out.reference = reference_from_snapshot(before);
  out.reference->source = fmt::format("first snapshot of {} (t = {:g} s)", path, before.time);
  return out;
}

AnalysisResult analyze_loaded(const LoadedSnapshot& loaded, AnalysisOptions options) {
  if (loaded.reference) options.reference = loaded.reference;
  AnalysisResult r = analyze(loaded.particles, options);
  r.provenance = loaded.provenance;
  if (loaded.history) attach_history(r, *loaded.history);
  return r;
}

}  // namespace analysis
