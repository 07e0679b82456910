#pragma once
// Helpers for scene-parser tests: edit a scene text, and expect a SceneError on a given key.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "sim/scene/scene_toml.hpp"

namespace testing_support {

/// The terms and the one material most parser tests share (glass, elastic only).
inline const std::string kGlassTermsAndMaterial = R"(terms = ["continuity", "elasticity"]
[materials.glass]
density = 2500
bulk_modulus = 40e9
shear_modulus = 30e9
)";

/// Replace the first occurrence of `from` (which must exist) with `to`.
inline std::string edit(std::string s, const std::string& from, const std::string& to) {
  const auto at = s.find(from);
  EXPECT_NE(at, std::string::npos) << "test bug: '" << from << "' not in scene";
  if (at != std::string::npos) s.replace(at, from.size(), to);
  return s;
}

/// Parsing `text` (named `file`) must fail with a SceneError on `key` whose message names the file,
/// the key and `reason`.
inline void expect_scene_error(const std::string& text, const std::string& file, const std::string& key,
                               const std::string& reason, const std::vector<std::string>& overrides = {}) {
  try {
    sim::parse_scene(text, file, overrides);
    ADD_FAILURE() << "no SceneError; expected key '" << key << "' reason '" << reason << "'";
  } catch (const sim::SceneError& e) {
    const std::string msg = e.what();
    EXPECT_EQ(e.file, file);
    EXPECT_EQ(e.key, key) << msg;
    EXPECT_NE(msg.find(file), std::string::npos) << msg;
    EXPECT_NE(msg.find(key), std::string::npos) << msg;
    EXPECT_NE(msg.find(reason), std::string::npos) << "expected '" << reason << "' in: " << msg;
  } catch (const std::exception& e) {
    ADD_FAILURE() << "wrong exception type: " << e.what();
  }
}

}  // namespace testing_support
