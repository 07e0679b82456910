#include "analysis/report/scene_facts.hpp"

#include <toml++/toml.h>

#include <algorithm>
#include <set>

namespace analysis {

SceneFacts scene_facts(const std::string& toml_text) {
  SceneFacts f;
  if (toml_text.empty()) return f;
  toml::table root;
  try {
    root = toml::parse(toml_text);
  } catch (const toml::parse_error&) {
    return f;
  }
  if (const auto c = root["paper_case"].value<std::string>(); c && *c != "none") f.paper_case = *c;
  bool damage = false;
  if (const auto* terms = root["terms"].as_array())
    for (const auto& t : *terms) damage |= t.value<std::string>() == std::optional<std::string>("damage");
  if (!damage) {
    f.flaw_mode = "none";
    return f;
  }
  // The modes of the materials the bodies use (default "threshold", docs/scene-format.md).
  std::set<std::string> modes;
  if (const auto* bodies = root["bodies"].as_array())
    for (const auto& b : *bodies) {
      const auto material = b.as_table() ? (*b.as_table())["material"].value<std::string>() : std::nullopt;
      if (!material) continue;
      modes.insert(root["materials"][*material]["flaws"]["mode"].value_or(std::string("threshold")));
    }
  f.flaw_mode = modes.empty() ? "threshold" : modes.size() == 1 ? *modes.begin() : "mixed";
  return f;
}

}  // namespace analysis
