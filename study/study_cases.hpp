#pragma once
// The cases of a study: the zipped groups and lone axes crossed, each case with a stable folder
// name made from its values (so adding a value to an axis renames no other case), grouped into
// points (the cases that differ only in seed).
#include <cstddef>
#include <filesystem>
#include <string>
#include <vector>

#include "sim/scene/scene.hpp"
#include "study/study_file.hpp"

namespace study {

struct Case {
  std::string name;                    ///< folder under out/cases, e.g. "rotation_deg-30_seed-2"
  std::size_t point = 0;               ///< index into CasePlan::points
  std::vector<std::size_t> index;      ///< value index per axis (StudyFile::axes order)
  std::vector<std::string> overrides;  ///< [set], then one key=value per axis
};

/// The cases that differ only in the seed: the unit the statistics report on.
struct Point {
  std::string name;                ///< the case name without its seed part ("all" without axes)
  std::vector<std::size_t> index;  ///< value index per axis; the seed axis' entry is unused
  std::vector<std::size_t> cases;  ///< indices into CasePlan::cases, one per seed
};

struct CasePlan {
  std::vector<Case> cases;  ///< points outermost in axis order, seeds innermost
  std::vector<Point> points;
};

/// A value's TOML text as a piece of a folder name: quotes dropped, anything but letters,
/// digits, '.', '+' and '-' replaced by '_'.
std::string value_slug(const std::string& toml_text);

/// Throws StudyFileError when two cases would get the same name.
CasePlan expand_cases(const StudyFile& study);

/// The folder of a case's run, and the overrides that make the run write there (output.dir,
/// output.name = "run"), after the case's own.
std::filesystem::path case_dir(const StudyFile& study, const Case& c);
std::vector<std::string> run_overrides(const StudyFile& study, const Case& c);

/// Loads and validates every case's scene before any run (throws sim::SceneError naming the case's
/// overrides in the message's file part).
std::vector<sim::Scene> load_case_scenes(const StudyFile& study, const CasePlan& plan);

}  // namespace study
