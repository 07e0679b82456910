#pragma once
// A study file (docs/study.md): a base scene, the axes to vary (any scene key in the --set
// spelling, as a list or a range), which axes are zipped, overrides for every case and the
// analysis options. Parsed with toml++ like a scene; every problem names the file, key and reason.
#include <filesystem>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "analysis/report/analysis_options.hpp"

namespace study {

/// A bad study file: the CLI exits 2.
struct StudyFileError : std::runtime_error {
  StudyFileError(std::string file, std::string key, std::string reason)
      : std::runtime_error(file + ": " + key + ": " + reason),
        file(std::move(file)),
        key(std::move(key)),
        reason(std::move(reason)) {}
  std::string file, key, reason;
};

struct Axis {
  std::string key;                             ///< scene key as --set spells it, e.g. "bodies.0.rotation_deg"
  std::string label;                           ///< for names and reports; default: the key's last part
  std::vector<std::string> values;             ///< each as TOML text, ready for key=value
  std::vector<std::optional<double>> numbers;  ///< the value as a number (plots), none otherwise
  /// Each value as case names, tables and plots show it: `values`, or `plot_values` when given
  /// (e.g. the tilt for a rotation, the aspect ratio for a size); `numbers` are then those.
  std::vector<std::string> shown;
  std::string group;  ///< zip group; "" = crossed with everything
  bool seed = false;  ///< the replicate axis the statistics average over
  /// A resolution axis (spacing or target_count): the report studies convergence along it.
  bool resolution() const { return key == "spacing" || key == "target_count"; }
};

struct StudyFile {
  std::filesystem::path file;          ///< the study file as given
  std::filesystem::path base;          ///< base scene, resolved against the study file's folder
  std::filesystem::path out;           ///< output folder (default: <study stem> next to the study file)
  std::vector<Axis> axes;              ///< in file order
  std::vector<std::string> overrides;  ///< [set], as key=value, applied to every case first
  analysis::AnalysisOptions analysis;
  /// The seed axis, if any.
  const Axis* seed_axis() const;
};

/// Reads and checks a study file (not the scenes: see study_cases). Throws StudyFileError.
StudyFile read_study_file(const std::filesystem::path& file);
/// As read_study_file, from text; `file` names it and anchors relative paths.
StudyFile parse_study_file(const std::string& text, const std::filesystem::path& file);

}  // namespace study
