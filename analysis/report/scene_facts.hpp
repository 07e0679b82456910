#pragma once
// What a run's stored scene (the resolved TOML the run file keeps) says about how to report it.
// Read here with toml++ rather than the solver's loader: the analysis never includes solver code.
#include <optional>
#include <string>

namespace analysis {

struct SceneFacts {
  std::string flaw_mode;                  ///< "threshold", "weibull", "mixed", "none"; empty if unreadable
  std::optional<std::string> paper_case;  ///< the scene's paper_case key unless absent or "none"
};

/// Never throws: a scene that does not parse gives empty facts (the run file's reader has already
/// checked the file itself).
SceneFacts scene_facts(const std::string& toml_text);

}  // namespace analysis
