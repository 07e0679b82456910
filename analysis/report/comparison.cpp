#include "analysis/report/comparison.hpp"

#include <functional>

namespace analysis {
namespace {

using Ours = std::function<std::optional<double>(const AnalysisResult&)>;
using Paper = std::function<std::optional<double>(const PaperCase&)>;

struct Spec {
  const char* key;
  const char* label;
  const char* definition;
  Unit unit;
  Ours ours;
  Paper paper;
};

std::optional<double> at_unloading_end(const AnalysisResult& r, const std::vector<double>& y) {
  if (!r.milestones || !r.milestones->loading_end || y.empty()) return std::nullopt;
  return interpolate(r.history->time, y, *r.milestones->loading_end);
}

template <class F>
Ours milestone(F f) {
  return [f](const AnalysisResult& r) -> std::optional<double> {
    if (!r.milestones) return std::nullopt;
    return f(*r.milestones);
  };
}

const std::vector<Spec>& specs() {
  static const std::vector<Spec> s{
      {"restitution_mean_speed", "coefficient of restitution (mean speed)",
       "mass-weighted mean particle speed at the analysed snapshot / before impact (the paper's definition)",
       Unit::kNumber,
       [](const AnalysisResult& r) { return r.restitution ? r.restitution->mean_speed_ratio : std::nullopt; },
       [](const PaperCase& c) { return c.restitution; }},
      {"restitution_com", "coefficient of restitution (centre of mass, normal)", "|v_com . n| after / before",
       Unit::kNumber,
       [](const AnalysisResult& r) { return r.restitution ? r.restitution->com_ratio : std::nullopt; },
       nullptr},
      {"kinetic_lost_fraction", "kinetic energy lost", "1 - KE(end of run) / KE(start)", Unit::kFraction,
       milestone([](const EnergyMilestones& m) { return m.kinetic_lost_fraction; }),
       [](const PaperCase& c) { return c.kinetic_lost; }},
      {"min_kinetic_ratio", "minimum kinetic energy / initial", "min over the run of KE / KE(start)",
       Unit::kFraction, milestone([](const EnergyMilestones& m) { return m.min_kinetic_ratio; }),
       [](const PaperCase& c) { return c.min_kinetic_ratio; }},
      {"peak_elastic_ratio", "peak elastic energy / initial kinetic",
       "max over the run of elastic / KE(start)", Unit::kFraction,
       milestone([](const EnergyMilestones& m) { return m.peak_elastic_ratio; }),
       [](const PaperCase& c) { return c.peak_elastic_ratio; }},
      {"loading_duration", "elastic loading-unloading duration",
       "time the elastic energy stays above 5 % of its peak", Unit::kMilliseconds,
       milestone([](const EnergyMilestones& m) -> std::optional<double> {
         if (!m.loading_start || !m.loading_end) return std::nullopt;
         return *m.loading_end - *m.loading_start;
       }),
       [](const PaperCase& c) { return c.loading_duration; }},
      {"kinetic_change_after_unloading", "KE change after unloading",
       "KE / KE(start) at the end of the run minus at the end of unloading", Unit::kFraction,
       [](const AnalysisResult& r) -> std::optional<double> {
         const auto at = r.energy ? at_unloading_end(r, r.energy->kinetic_ratio) : std::nullopt;
         if (!at) return std::nullopt;
         return r.milestones->final_kinetic_ratio - *at;
       },
       [](const PaperCase& c) { return c.kinetic_change_after_unloading; }},
      {"mean_damage_end_of_unloading", "mean damage at end of unloading (paper: at point P)",
       "mean damage when the elastic energy falls below 5 % of its peak; the paper's P ends primary + "
       "secondary fracture",
       Unit::kNumber,
       [](const AnalysisResult& r) {
         return r.history ? at_unloading_end(r, r.history->mean_damage) : std::nullopt;
       },
       [](const PaperCase& c) { return c.mean_damage_at_p; }},
      {"final_mean_damage", "final mean damage",
       "the run time series' mean damage (the solver weights it by particle volume) at its end; without a "
       "time series, the snapshot's mean over particles",
       Unit::kNumber,
       [](const AnalysisResult& r) -> std::optional<double> {
         if (r.history && !r.history->mean_damage.empty()) return r.history->mean_damage.back();
         return r.rock.mean_damage;
       },
       [](const PaperCase& c) { return c.final_mean_damage; }},
      {"snapshot_time", "analysed snapshot time", "time since contact of the snapshot", Unit::kMilliseconds,
       [](const AnalysisResult& r) { return r.time; }, nullptr},
      {"fragment_count", "fragments", "fragments above the size cut", Unit::kCount,
       [](const AnalysisResult& r) { return double(r.rock.fragment_count); }, nullptr},
      {"largest_fragment_mass_fraction", "largest fragment", "mass of the largest fragment / rock mass",
       Unit::kFraction, [](const AnalysisResult& r) { return r.rock.largest_fragment_mass_fraction; },
       nullptr},
      {"debris_mass_fraction", "debris", "mass of fully damaged particles / rock mass", Unit::kFraction,
       [](const AnalysisResult& r) { return r.rock.debris_mass_fraction; }, nullptr},
      {"direction_index", "direction index", "share of fragment momentum along the impact axis (1 vertical)",
       Unit::kNumber, [](const AnalysisResult& r) { return r.rock.direction_index; }, nullptr},
      {"mean_fragment_speed", "mean fragment speed", "mass-weighted over counted fragments", Unit::kSpeed,
       [](const AnalysisResult& r) { return r.rock.mean_fragment_speed; }, nullptr},
      {"max_debris_speed", "fastest debris", "largest debris particle speed", Unit::kSpeed,
       [](const AnalysisResult& r) { return r.rock.max_debris_speed; }, nullptr},
      {"power_law_exponent", "power-law exponent b", "N(>= m) ~ m^-b, counted fragments", Unit::kNumber,
       [](const AnalysisResult& r) -> std::optional<double> {
         if (!r.rock.power_law) return std::nullopt;
         return r.rock.power_law->exponent;
       },
       nullptr},
      {"ke_fragment_translation", "KE in fragment translation", "share of the snapshot's kinetic energy",
       Unit::kFraction,
       [](const AnalysisResult& r) -> std::optional<double> {
         if (!(r.kinetic.total > 0)) return std::nullopt;
         return r.kinetic.fragment_translation / r.kinetic.total;
       },
       nullptr},
      {"ke_fragment_rotation", "KE in fragment rotation", "share of the snapshot's kinetic energy",
       Unit::kFraction,
       [](const AnalysisResult& r) -> std::optional<double> {
         if (!(r.kinetic.total > 0)) return std::nullopt;
         return r.kinetic.fragment_rotation / r.kinetic.total;
       },
       nullptr},
      {"ke_debris", "KE in debris", "share of the snapshot's kinetic energy", Unit::kFraction,
       [](const AnalysisResult& r) -> std::optional<double> {
         if (!(r.kinetic.total > 0)) return std::nullopt;
         return r.kinetic.debris / r.kinetic.total;
       },
       nullptr},
  };
  return s;
}

}  // namespace

std::vector<ComparisonRow> comparison_rows(const std::vector<ComparedRun>& runs) {
  std::vector<ComparisonRow> rows;
  for (const Spec& s : specs()) {
    ComparisonRow row{s.key, s.label, s.definition, s.unit, {}, {}};
    for (const ComparedRun& run : runs) {
      row.ours.push_back(s.ours(run.result));
      const auto paper = run.paper;
      row.paper.push_back(paper && s.paper ? s.paper(*paper) : std::nullopt);
    }
    rows.push_back(std::move(row));
  }
  // Crack orientation, measured on its own snapshot (the report says which).
  using Crack = std::function<std::optional<double>(const CrackOrientation&)>;
  const auto crack_row = [&](const char* key, const char* label, const char* definition, Unit unit, Crack f) {
    ComparisonRow row{key, label, definition, unit, {}, {}};
    for (const ComparedRun& run : runs) {
      row.ours.push_back(run.cracks ? f(*run.cracks) : std::nullopt);
      row.paper.push_back(std::nullopt);
    }
    rows.push_back(std::move(row));
  };
  crack_row("crack_time", "crack pattern snapshot",
            "time since contact of the snapshot the crack rows measure", Unit::kMilliseconds,
            [](const CrackOrientation&) -> std::optional<double> { return std::nullopt; });
  for (std::size_t k = 0; k < runs.size(); ++k)
    if (runs[k].cracks) rows.back().ours[k] = runs[k].cracks_time;
  crack_row("crack_axis_angle", "crack axis to vertical (deg)",
            "major principal axis of the cracked mass (damage >= the debris threshold) to the impact axis",
            Unit::kNumber, [](const CrackOrientation& c) { return c.axis_angle_deg; });
  crack_row("crack_elongation", "crack elongation",
            "1 - minor/major second moment of the cracked mass (1: one line)", Unit::kNumber,
            [](const CrackOrientation& c) -> std::optional<double> { return c.elongation; });
  crack_row(
      "crack_median_angle", "crack angle from contact (deg, median)",
      "mass-weighted median angle between the impact axis and the line from the contact point to cracked "
      "material (0: straight above the contact, 90: level with it)",
      Unit::kNumber, [](const CrackOrientation& c) { return c.median_angle_deg; });
  return rows;
}

}  // namespace analysis
