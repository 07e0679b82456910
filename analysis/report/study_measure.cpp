#include "analysis/report/study_measure.hpp"

#include <algorithm>

#include "analysis/convergence/measure.hpp"
#include "analysis/energy/energy_history.hpp"
#include "analysis/report/load_snapshot.hpp"

namespace analysis {
namespace {

using convergence::QuantityKind;
using convergence::QuantitySpec;

const QuantitySpec& standard(const std::string& key) {
  const auto& q = convergence::standard_quantities();
  return *std::find_if(q.begin(), q.end(), [&](const QuantitySpec& s) { return s.key == key; });
}

QuantitySpec scalar(std::string key, std::string label, std::string definition) {
  return {std::move(key), std::move(label), std::move(definition), QuantityKind::kScalar, std::nullopt};
}

}  // namespace

const std::vector<QuantitySpec>& study_quantities() {
  static const std::vector<QuantitySpec> q{
      standard("restitution_mean_speed"),
      standard("restitution_com"),
      scalar("final_kinetic_ratio", "kinetic energy retained", "KE at the end / KE at the start"),
      scalar("kinetic_lost_fraction", "kinetic energy lost", "1 - KE at the end / KE at the start"),
      standard("peak_elastic_ratio"),
      scalar("mean_damage_end_of_unloading", "mean damage at end of unloading",
             "mean damage when the elastic energy falls back below 5 % of its peak"),
      standard("final_mean_damage"),
      standard("fragment_count"),
      standard("largest_fragment_mass_fraction"),
      scalar("debris_mass_fraction", "debris mass fraction", "fully damaged particles' mass / rock mass"),
      scalar("power_law_exponent", "power-law exponent", "b of N(>= m) ~ m^-b over counted fragments"),
      scalar("rosin_rammler_n", "Rosin-Rammler n", "shape of F(d) = 1 - exp(-(d/d0)^n)"),
      scalar("rosin_rammler_d0", "Rosin-Rammler d0 (m)", "scale d0 of the same fit"),
      scalar("direction_index", "direction index",
             "share of fragment momentum along the impact axis (1 all vertical, 0 all sideways)"),
  };
  return q;
}

StudyMeasure measure_study_run(const std::string& h5, const AnalysisOptions& options) {
  const LoadedSnapshot loaded = load_snapshot(h5, {}, std::nullopt, options.impact_direction);
  const AnalysisResult r = analyze_loaded(loaded, options);
  StudyMeasure m;
  m.record = convergence::record_of(r, read_run_meta(h5, false), read_timeseries(h5), h5);
  auto& s = m.record.scalars;
  if (r.milestones) {
    s["final_kinetic_ratio"] = r.milestones->final_kinetic_ratio;
    s["kinetic_lost_fraction"] = r.milestones->kinetic_lost_fraction;
    if (r.milestones->loading_end && r.history && !r.history->mean_damage.empty())
      s["mean_damage_end_of_unloading"] =
          interpolate(r.history->time, r.history->mean_damage, *r.milestones->loading_end);
  }
  if (s.count("final_mean_damage")) {  // a run with damage: the fragment statistics mean something
    s["debris_mass_fraction"] = r.rock.debris_mass_fraction;
    if (r.rock.power_law) s["power_law_exponent"] = r.rock.power_law->exponent;
    if (r.rock.rosin_rammler) {
      s["rosin_rammler_n"] = r.rock.rosin_rammler->shape;
      s["rosin_rammler_d0"] = r.rock.rosin_rammler->scale;
    }
    if (r.rock.direction_index) s["direction_index"] = *r.rock.direction_index;
  }
  for (const auto& f : r.fragments)
    if (f.count >= options.min_fragment_particles && r.rock.total_mass > 0)
      m.fragments.push_back({f.equivalent_diameter, f.speed, f.mass / r.rock.total_mass});
  return m;
}

}  // namespace analysis
