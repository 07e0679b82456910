#include "study/study_cases.hpp"

#include <fmt/format.h>

#include <map>
#include <set>

#include "sim/scene/scene_toml.hpp"

namespace study {
namespace {

// Axes varied together: a zip group, or one axis alone.
struct Unit {
  std::vector<std::size_t> axes;
  std::size_t size = 0;
  bool seed = false;
};

std::vector<Unit> units_of(const StudyFile& s) {
  std::vector<Unit> units;
  std::map<std::string, std::size_t> by_group;
  Unit seed;
  for (std::size_t i = 0; i < s.axes.size(); ++i) {
    const Axis& a = s.axes[i];
    if (a.seed) {
      seed = {{i}, a.values.size(), true};
      continue;
    }
    if (!a.group.empty()) {
      auto [it, fresh] = by_group.emplace(a.group, units.size());
      if (!fresh) {
        units[it->second].axes.push_back(i);
        continue;
      }
    }
    units.push_back({{i}, a.values.size(), false});
  }
  if (seed.size > 0) units.push_back(seed);  // innermost: a point's seeds are neighbours
  return units;
}

// A unit's part of a name: its first axis' label and value (zipped axes move together, so one
// value names the row).
std::string part(const StudyFile& s, const Unit& u, std::size_t k) {
  const Axis& a = s.axes[u.axes.front()];
  return value_slug(a.label) + "-" + value_slug(a.shown[k]);
}

}  // namespace

std::string value_slug(const std::string& text) {
  std::string out;
  for (char ch : text) {
    const bool keep = std::isalnum(static_cast<unsigned char>(ch)) || ch == '.' || ch == '+' || ch == '-';
    if (ch == '"' || ch == '\'') continue;
    if (keep)
      out += ch;
    else if (!out.empty() && out.back() != '_')
      out += '_';
  }
  while (!out.empty() && out.back() == '_') out.pop_back();
  return out.empty() ? "_" : out;
}

CasePlan expand_cases(const StudyFile& s) {
  const auto units = units_of(s);
  CasePlan plan;
  std::map<std::string, std::size_t> point_of;
  std::set<std::string> names;
  std::vector<std::size_t> k(units.size(), 0);  // odometer over the units, last fastest
  for (bool more = true; more;) {
    Case c;
    c.index.assign(s.axes.size(), 0);
    c.overrides = s.overrides;
    std::string point, seed;
    for (std::size_t u = 0; u < units.size(); ++u) {
      for (std::size_t ax : units[u].axes) {
        c.index[ax] = k[u];
        c.overrides.push_back(s.axes[ax].key + "=" + s.axes[ax].values[k[u]]);
      }
      std::string& name = units[u].seed ? seed : point;
      if (!name.empty()) name += '_';
      name += part(s, units[u], k[u]);
    }
    if (point.empty()) point = "all";
    c.name = seed.empty() ? point : (point == "all" ? seed : point + "_" + seed);
    if (!names.insert(c.name).second)
      throw StudyFileError(
          s.file.string(), "axes",
          "two cases would both be named \"" + c.name + "\": make the values or labels distinct");
    auto [it, fresh] = point_of.emplace(point, plan.points.size());
    if (fresh) plan.points.push_back({point, c.index, {}});
    c.point = it->second;
    plan.points[c.point].cases.push_back(plan.cases.size());
    plan.cases.push_back(std::move(c));
    more = false;
    for (std::size_t u = units.size(); u-- > 0;) {
      if (++k[u] < units[u].size) {
        more = true;
        break;
      }
      k[u] = 0;
    }
  }
  return plan;
}

std::filesystem::path case_dir(const StudyFile& s, const Case& c) { return s.out / "cases" / c.name; }

std::vector<std::string> run_overrides(const StudyFile& s, const Case& c) {
  auto ov = c.overrides;
  ov.push_back("output.dir=" + sim::toml_string(case_dir(s, c).string()));
  ov.push_back("output.name=\"run\"");
  return ov;
}

std::vector<sim::Scene> load_case_scenes(const StudyFile& s, const CasePlan& plan) {
  std::vector<sim::Scene> scenes;
  for (const auto& c : plan.cases) {
    try {
      scenes.push_back(sim::load_scene(s.base.string(), run_overrides(s, c)));
    } catch (const sim::SceneError& e) {
      throw sim::SceneError(e.file + " (study case " + c.name + ")", e.key, e.value, e.reason);
    }
  }
  return scenes;
}

}  // namespace study
