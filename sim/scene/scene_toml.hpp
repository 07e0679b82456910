#pragma once
// TOML -> sim::Scene, with `--set key=value` overrides and strict validation. The format is described
// in docs/scene-format.md. Every problem is reported as sim::SceneError before any simulation work.
#include <string>
#include <vector>

#include "sim/scene/scene.hpp"

namespace sim {

/// Read and validate the scene file at `path`. `overrides` are "dotted.key=value" strings applied to
/// the TOML table before conversion (value parsed as TOML; a bare word becomes a string).
Scene load_scene(const std::string& path, const std::vector<std::string>& overrides = {});

/// As load_scene, from TOML text; `source_name` names it in messages and gives the default output name.
Scene parse_scene(const std::string& toml_text, const std::string& source_name,
                  const std::vector<std::string>& overrides = {});

/// `s` as a TOML basic string (quoted and escaped), for building a "key=value" override from any
/// text, e.g. a folder name.
std::string toml_string(const std::string& s);

/// Output field names a scene may request in output.fields.
const std::vector<std::string>& known_output_fields();

}  // namespace sim
