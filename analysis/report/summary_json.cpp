#include "analysis/report/summary_json.hpp"

#include <cmath>

namespace analysis {
namespace {

using nlohmann::json;

json value(double v) { return std::isfinite(v) ? json(v) : json(nullptr); }
json value(const std::optional<double>& v) { return v ? value(*v) : json(nullptr); }
json vec(const Eigen::Vector3d& v, int dim) {
  json a = json::array();
  for (int k = 0; k < dim; ++k) a.push_back(value(v[k]));
  return a;
}

json thresholds(const AnalysisResult& r) {
  const auto& o = r.options;
  return {{"damage_threshold", r.labels.damage_threshold},
          {"link_length", r.labels.link_length},
          {"link_factor", o.link.link_length ? json(nullptr) : json(o.link.link_factor)},
          {"spacing", r.labels.spacing},
          {"spacing_estimated", r.labels.spacing_estimated},
          {"min_fragment_particles", o.min_fragment_particles},
          {"impact_direction", vec(o.impact_direction, 3)}};
}

json size_distribution(const RockSummary& s) {
  json j = {{"power_law_exponent", nullptr},  {"power_law_prefactor", nullptr},
            {"power_law_r2", nullptr},        {"rosin_rammler_shape", nullptr},
            {"rosin_rammler_scale", nullptr}, {"rosin_rammler_r2", nullptr}};
  j["fit_fragment_count"] = s.fragment_count;
  j["fit_min_fragments"] = kMinFragmentsForFit;
  if (s.power_law) {
    j["power_law_exponent"] = value(s.power_law->exponent);
    j["power_law_prefactor"] = value(s.power_law->prefactor);
    j["power_law_r2"] = value(s.power_law->r2);
  }
  if (s.rosin_rammler) {
    j["rosin_rammler_shape"] = value(s.rosin_rammler->shape);
    j["rosin_rammler_scale"] = value(s.rosin_rammler->scale);
    j["rosin_rammler_r2"] = value(s.rosin_rammler->r2);
  }
  j["histogram"] = {{"edges", s.size_histogram.edges},
                    {"counts", s.size_histogram.counts},
                    {"mass", s.size_histogram.weights}};
  j["cumulative"] = {{"size", s.cumulative.size}, {"passing", s.cumulative.passing}};
  j["cumulative_with_debris"] = {{"size", s.cumulative_with_debris.size},
                                 {"passing", s.cumulative_with_debris.passing},
                                 {"debris_class_size", s.debris_class_size}};
  return j;
}

json energy(const AnalysisResult& r) {
  if (!r.milestones) return nullptr;
  const auto& m = *r.milestones;
  json j = {{"initial_energy", value(r.energy->initial_energy)},
            {"min_kinetic_ratio", value(m.min_kinetic_ratio)},
            {"time_of_min_kinetic", value(m.time_of_min_kinetic)},
            {"peak_elastic_ratio", value(m.peak_elastic_ratio)},
            {"time_of_peak_elastic", value(m.time_of_peak_elastic)},
            {"loading_start", value(m.loading_start)},
            {"loading_end", value(m.loading_end)},
            {"final_kinetic_ratio", value(m.final_kinetic_ratio)},
            {"kinetic_lost_fraction", value(m.kinetic_lost_fraction)},
            {"final_dissipated_ratio", nullptr},
            {"final_mean_damage", nullptr}};
  if (!r.energy->dissipated.empty() && r.energy->kinetic[0] > 0.0)
    j["final_dissipated_ratio"] = value(r.energy->dissipated.back() / r.energy->kinetic[0]);
  if (!r.history->mean_damage.empty()) j["final_mean_damage"] = value(r.history->mean_damage.back());
  return j;
}

}  // namespace

json summary_json(const AnalysisResult& r) {
  const auto& s = r.rock;
  const auto& k = r.kinetic;
  json j;
  j["schema"] = "sphfrac-analysis-summary";
  j["schema_version"] = kSummarySchemaVersion;
  j["run_end"] = r.provenance.run_end.empty()
                     ? json(nullptr)
                     : json{{"summary", r.provenance.run_end}, {"unfinished", r.provenance.run_unfinished}};
  j["input"] = {{"file", r.provenance.input},
                {"selection", r.provenance.selection},
                {"time", r.time},
                {"dimension", r.dim},
                {"particle_count", r.particle_count},
                {"scene_file", r.provenance.scene_file},
                {"version", r.provenance.version},
                {"seed", r.provenance.seed ? json(*r.provenance.seed) : json(nullptr)},
                {"flaw_mode", r.provenance.flaw_mode.empty() ? json(nullptr) : json(r.provenance.flaw_mode)},
                {"paper_case", r.provenance.paper_case ? json(*r.provenance.paper_case) : json(nullptr)}};
  j["thresholds"] = thresholds(r);
  j["fragment_count"] = s.fragment_count;
  j["fragment_count_all"] = s.fragment_count_all;
  j["total_mass"] = s.total_mass;
  j["largest_fragment_mass_fraction"] = value(s.largest_fragment_mass_fraction);
  j["debris_mass_fraction"] = value(s.debris_mass_fraction);
  j["small_fragment_mass_fraction"] = value(s.small_fragment_mass_fraction);
  j["mean_damage"] = value(s.mean_damage);
  j["mean_damage_mass_weighted"] = value(s.mean_damage_mass_weighted);
  j["direction_index"] = value(s.direction_index);
  j["mean_fragment_speed"] = value(s.mean_fragment_speed);
  j["max_debris_speed"] = value(s.max_debris_speed);
  const auto& re = r.restitution;
  j["restitution_mean_speed"] = re ? value(re->mean_speed_ratio) : json(nullptr);
  j["restitution_com"] = re ? value(re->com_ratio) : json(nullptr);
  j["restitution_reference"] = nullptr;
  if (r.options.reference)
    j["restitution_reference"] = {{"source", r.options.reference->source},
                                  {"mean_speed", value(r.options.reference->mean_speed)},
                                  {"com_velocity", vec(r.options.reference->com_velocity, r.dim)},
                                  {"mean_speed_after", value(re->mean_speed_after)},
                                  {"com_normal_speed_after", value(re->com_normal_speed_after)}};
  j["kinetic_energy"] = {{"total", value(k.total)},
                         {"fragment_translation", value(k.fragment_translation)},
                         {"fragment_rotation", value(k.fragment_rotation)},
                         {"fragment_internal", value(k.fragment_internal)},
                         {"debris", value(k.debris)}};
  j["size_distribution"] = size_distribution(s);
  j["energy_history"] = energy(r);
  j["units"] = r.dim == 2 ? json{{"mass", "kg/m"}, {"energy", "J/m"}, {"length", "m"}, {"time", "s"}}
                          : json{{"mass", "kg"}, {"energy", "J"}, {"length", "m"}, {"time", "s"}};
  return j;
}

}  // namespace analysis
