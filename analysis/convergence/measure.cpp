#include "analysis/convergence/measure.hpp"

#include <algorithm>
#include <stdexcept>

#include "analysis/report/load_snapshot.hpp"

namespace analysis::convergence {
namespace {

const std::vector<double>* column(const RunTimeSeries& s, const std::string& name) {
  const auto it = s.columns.find(name);
  return it == s.columns.end() ? nullptr : &it->second;
}

// First to last time with a plate force, if contact began and ended within the run.
std::optional<double> contact_duration(const RunTimeSeries& s) {
  const auto* t = column(s, "time");
  const auto* f = column(s, "contact_force");
  if (!t || !f || t->size() != f->size() || t->empty()) return std::nullopt;
  std::optional<std::size_t> first, last;
  for (std::size_t i = 0; i < f->size(); ++i)
    if ((*f)[i] > 0) {
      if (!first) first = i;
      last = i;
    }
  if (!first || *last + 1 == f->size()) return std::nullopt;  // never touched, or still touching
  return (*t)[*last] - (*t)[*first];
}

// (E_end - E_0 - W_contact) / E_0 from the time series.
std::optional<double> energy_error(const RunTimeSeries& s) {
  const auto* e = column(s, "total_energy");
  if (!e || e->empty() || !(e->front() > 0)) return std::nullopt;
  const auto* w = column(s, "contact_work");
  const double work = w && !w->empty() ? w->back() : 0.0;
  return (e->back() - e->front() - work) / e->front();
}

}  // namespace

const std::vector<QuantitySpec>& standard_quantities() {
  using K = QuantityKind;
  static const std::vector<QuantitySpec> q{
      {"mean_damage", "mean damage over time",
       "the run's mean damage against time since contact; error: rms over time", K::kCurve, std::nullopt},
      {"final_mean_damage", "final mean damage", "mean damage at the end of the run", K::kScalar,
       std::nullopt},
      {"min_kinetic_ratio", "minimum KE ratio", "min over the run of KE / KE(start)", K::kScalar,
       std::nullopt},
      {"peak_elastic_ratio", "peak elastic energy ratio", "max over the run of elastic energy / KE(start)",
       K::kScalar, std::nullopt},
      {"restitution_mean_speed", "restitution (mean speed)",
       "mass-weighted mean speed at the last snapshot / at the first (the paper's definition)", K::kScalar,
       std::nullopt},
      {"restitution_com", "restitution (centre of mass)", "|v_com . n| at the last snapshot / at the first",
       K::kScalar, std::nullopt},
      {"largest_fragment_mass_fraction", "largest-fragment mass fraction",
       "mass of the largest fragment / rock mass, last snapshot", K::kScalar, std::nullopt},
      {"fragment_count", "fragment count", "fragments above the size cut, last snapshot", K::kScalar,
       std::nullopt},
      {"contact_duration", "contact duration", "first to last time step with a plate force (s)", K::kScalar,
       std::nullopt},
      {"energy_error", "energy error", "(E_end - E_0 - W_contact) / E_0; an elastic body conserves energy",
       K::kScalar, 0.0},
      {"kinetic_ratio", "KE ratio over time",
       "KE / KE(start) against time since contact; error: rms over time", K::kCurve, std::nullopt},
  };
  return q;
}

std::vector<QuantitySpec> with_exact(std::vector<QuantitySpec> specs,
                                     const std::map<std::string, double>& exact) {
  for (const auto& [key, value] : exact) {
    auto it = std::find_if(specs.begin(), specs.end(), [&](const QuantitySpec& s) { return s.key == key; });
    if (it == specs.end()) {
      std::string known;
      for (const auto& s : specs)
        if (s.kind == QuantityKind::kScalar) known += (known.empty() ? "" : ", ") + s.key;
      throw std::invalid_argument("unknown quantity \"" + key + "\" (scalar quantities: " + known + ")");
    }
    if (it->kind == QuantityKind::kCurve)
      throw std::invalid_argument("\"" + key + "\" is a curve; curves are compared with the finest run");
    it->exact = value;
  }
  return specs;
}

RunRecord measure_run(const std::string& h5_path, const AnalysisOptions& options) {
  const LoadedSnapshot loaded = load_snapshot(h5_path, {}, std::nullopt, options.impact_direction);
  return record_of(analyze_loaded(loaded, options), read_run_meta(h5_path), read_timeseries(h5_path),
                   h5_path);
}

RunRecord record_of(const AnalysisResult& r, const RunMeta& meta, const RunTimeSeries& series,
                    const std::string& h5_path) {
  RunRecord rec;
  rec.spacing = meta.spacing;
  rec.particles = r.particle_count;
  rec.seed = meta.seed;
  rec.file = h5_path;
  auto& s = rec.scalars;
  const bool damage = r.history && !r.history->mean_damage.empty();
  if (r.milestones) {
    s["min_kinetic_ratio"] = r.milestones->min_kinetic_ratio;
    if (r.history && !r.history->elastic.empty()) s["peak_elastic_ratio"] = r.milestones->peak_elastic_ratio;
  }
  if (r.restitution) {
    if (r.restitution->mean_speed_ratio) s["restitution_mean_speed"] = *r.restitution->mean_speed_ratio;
    if (r.restitution->com_ratio) s["restitution_com"] = *r.restitution->com_ratio;
  }
  if (auto d = contact_duration(series)) s["contact_duration"] = *d;
  if (r.energy) rec.curves["kinetic_ratio"] = {r.energy->time, r.energy->kinetic_ratio};
  if (damage) {
    s["final_mean_damage"] = r.history->mean_damage.back();
    s["largest_fragment_mass_fraction"] = r.rock.largest_fragment_mass_fraction;
    s["fragment_count"] = r.rock.fragment_count;
    rec.curves["mean_damage"] = {r.history->time, r.history->mean_damage};
  } else if (auto e = energy_error(series)) {
    s["energy_error"] = *e;
  }
  return rec;
}

}  // namespace analysis::convergence
