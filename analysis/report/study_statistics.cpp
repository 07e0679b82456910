#include "analysis/report/study_statistics.hpp"

#include <algorithm>
#include <cmath>

namespace analysis {
namespace {

// The axes whose values tell points apart in the given sense: neither seed nor resolution.
bool shape_axis(const StudyAxisInfo& a) { return !a.seed && !a.resolution; }

std::optional<std::size_t> neighbour_axis(const StudyInputs& in, const StudyPointInfo& p,
                                          const StudyPointInfo& q) {
  std::optional<std::size_t> first;
  std::string group;
  for (std::size_t a = 0; a < in.axes.size(); ++a) {
    if (in.axes[a].seed || p.index[a] == q.index[a]) continue;
    if (!shape_axis(in.axes[a])) return std::nullopt;  // compare at equal resolution only
    if (!first) {
      first = a, group = in.axes[a].group;
      if (q.index[a] != p.index[a] + 1) return std::nullopt;
    } else if (group.empty() || in.axes[a].group != group) {
      return std::nullopt;  // two independent axes differ
    }
  }
  return first;
}

std::string family_name(const StudyInputs& in, const StudyPointInfo& p) {
  std::string s;
  for (std::size_t a = 0; a < in.axes.size(); ++a)
    if (shape_axis(in.axes[a]) && names_points(in, a))
      s += (s.empty() ? "" : ", ") + in.axes[a].label + " = " + shown_value(in.axes[a], p.index[a]);
  return s.empty() ? "all" : s;
}

}  // namespace

std::vector<double> point_values(const StudyInputs& in, std::size_t point, const std::string& key) {
  std::vector<double> v;
  for (std::size_t c : in.points[point].cases) {
    const auto& m = in.cases[c].measure;
    if (!m) continue;
    const auto it = m->record.scalars.find(key);
    if (it != m->record.scalars.end() && std::isfinite(it->second)) v.push_back(it->second);
  }
  return v;
}

bool names_points(const StudyInputs& in, std::size_t axis) {
  const auto& a = in.axes[axis];
  if (a.seed) return false;
  for (std::size_t b = 0; b < axis; ++b)
    if (!a.group.empty() && in.axes[b].group == a.group) return false;
  return true;
}

std::string point_title(const StudyInputs& in, std::size_t p) {
  std::string s;
  for (std::size_t a = 0; a < in.axes.size(); ++a)
    if (names_points(in, a))
      s +=
          (s.empty() ? "" : ", ") + in.axes[a].label + " = " + shown_value(in.axes[a], in.points[p].index[a]);
  return s.empty() ? "all cases" : s;
}

StudyStatistics study_statistics(const StudyInputs& in) {
  StudyStatistics st;
  const auto& specs = study_quantities();
  for (std::size_t p = 0; p < in.points.size(); ++p) {
    std::map<std::string, MeanInterval> q;
    for (const auto& s : specs)
      if (auto v = point_values(in, p, s.key); !v.empty()) q[s.key] = mean_interval(v);
    st.points.push_back(std::move(q));
  }

  const bool has_resolution =
      std::any_of(in.axes.begin(), in.axes.end(), [](const StudyAxisInfo& a) { return a.resolution; });
  std::map<std::string, std::size_t> family_of_name;
  std::vector<std::size_t> family_of_point(in.points.size(), 0);
  if (has_resolution) {
    for (std::size_t p = 0; p < in.points.size(); ++p) {
      const std::string name = family_name(in, in.points[p]);
      auto [it, fresh] = family_of_name.emplace(name, st.resolution.size());
      if (fresh) st.resolution.push_back({name, {}, {}});
      st.resolution[it->second].points.push_back(p);
      family_of_point[p] = it->second;
    }
    for (auto& f : st.resolution) {
      std::vector<convergence::RunRecord> records;
      for (std::size_t p : f.points)
        for (std::size_t c : in.points[p].cases)
          if (in.cases[c].measure) records.push_back(in.cases[c].measure->record);
      if (!records.empty()) f.study = convergence::analyse_study(records, specs);
    }
  }
  // The discretisation error of a quantity at a point's own resolution: the finest level's
  // estimate there, a coarser level's error against the finest elsewhere.
  auto resolution_error = [&](std::size_t p, const std::string& key) -> std::optional<double> {
    if (!has_resolution) return std::nullopt;
    const auto& study = st.resolution[family_of_point[p]].study;
    std::optional<double> dx;
    for (std::size_t c : in.points[p].cases)
      if (in.cases[c].measure) dx = in.cases[c].measure->record.spacing;
    if (!dx) return std::nullopt;
    for (const auto& q : study.quantities) {
      if (q.spec.key != key) continue;
      for (std::size_t k = 0; k < study.levels.size() && k < q.levels.size(); ++k)
        if (std::abs(study.levels[k].spacing - *dx) <= 1e-6 * *dx)
          return k + 1 == study.levels.size() ? q.finest_error : q.levels[k].error;
    }
    return std::nullopt;
  };

  for (std::size_t p = 0; p < in.points.size(); ++p)
    for (std::size_t q = 0; q < in.points.size(); ++q) {
      if (p == q) continue;
      const auto axis = neighbour_axis(in, in.points[p], in.points[q]);
      if (!axis) continue;
      PointComparison cmp{p, q, *axis, {}, {}};
      for (const auto& s : specs) {
        const auto a = point_values(in, p, s.key), b = point_values(in, q, s.key);
        if (a.empty() || b.empty()) continue;
        const Difference d = welch_difference(a, b);
        cmp.differences[s.key] = d;
        const auto ea = resolution_error(p, s.key), eb = resolution_error(q, s.key);
        if (ea && eb) cmp.resolved[s.key] = std::abs(d.value) > std::max(*ea, *eb);
      }
      st.comparisons.push_back(std::move(cmp));
    }
  return st;
}

}  // namespace analysis
