#pragma once
// The numbers a study reports, from the measured cases: per point (the cases that differ only in
// seed) each quantity's mean with its 95 % interval over seeds; differences between neighbouring
// points along each axis (Welch); and, along a resolution axis (spacing or target_count), each
// quantity's error against resolution with converge's order estimates. Pure data: no files.
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "analysis/convergence/study.hpp"
#include "analysis/report/study_measure.hpp"
#include "analysis/statistics/seed_interval.hpp"

namespace analysis {

struct StudyAxisInfo {
  std::string key, label;
  std::vector<std::string> values;             ///< TOML text
  std::vector<std::optional<double>> numbers;  ///< numeric values, where they are numbers
  std::string group;                           ///< zip group, "" alone
  bool seed = false, resolution = false;
  std::vector<std::string> shown;  ///< the values as names and reports show them; empty: `values`
};

/// Value i of an axis as reports show it.
inline const std::string& shown_value(const StudyAxisInfo& a, std::size_t i) {
  return a.shown.empty() ? a.values[i] : a.shown[i];
}

struct StudyCaseInfo {
  std::string name;
  std::size_t point = 0;
  std::string status;  ///< "made", "reused", "stopped", "failed"
  std::string message;
  double wall_seconds = 0;
  std::optional<StudyMeasure> measure;  ///< none: left out (stopped, failed or unreadable)
};

struct StudyPointInfo {
  std::string name;
  std::vector<std::size_t> index;  ///< value index per axis
  std::vector<std::size_t> cases;
};

struct StudyInputs {
  std::string study_file, base_scene, version, command;
  std::vector<std::string> overrides;
  std::vector<StudyAxisInfo> axes;
  std::vector<StudyPointInfo> points;
  std::vector<StudyCaseInfo> cases;
};

/// Neighbouring points along one axis: `to` is one value further than `from`, all else equal.
struct PointComparison {
  std::size_t from = 0, to = 0;
  std::size_t axis = 0;
  std::map<std::string, Difference> differences;  ///< by quantity key: to - from
  /// Per quantity, whether |difference| exceeds the discretisation error at the points' resolution
  /// (the larger of the two: the finest level's estimate, or a coarser level's error against the
  /// finest); absent without a resolution axis or an estimate.
  std::map<std::string, bool> resolved;
};

/// A convergence study of the points that differ only in resolution (and seed).
struct ResolutionFamily {
  std::string name;  ///< the other axes' values, "all" without any
  std::vector<std::size_t> points;
  convergence::Study study;
};

struct StudyStatistics {
  std::vector<std::map<std::string, MeanInterval>> points;  ///< per point, by quantity key
  std::vector<PointComparison> comparisons;
  std::vector<ResolutionFamily> resolution;
};

/// The values of `key` over a point's measured cases.
std::vector<double> point_values(const StudyInputs& in, std::size_t point, const std::string& key);

/// Whether an axis' value names a point: not the seed, and the first of its zip group (the others
/// move with it).
bool names_points(const StudyInputs& in, std::size_t axis);

/// "label = value, ..." over the axes that name points, for tables and legends.
std::string point_title(const StudyInputs& in, std::size_t point);

StudyStatistics study_statistics(const StudyInputs& in);

}  // namespace analysis
