// --set spacing / --set target_count: one override of the resolution replaces the other key, so a
// scene written with a particle count can be run at a spacing and the other way round.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "sim/scene/scene_toml.hpp"
#include "tests/support/scene_error.hpp"
#include "tests/support/tolerance.hpp"

namespace {

const std::string kFile = "cases/test/resolution.toml";

std::string scene(const std::string& resolution) {
  return resolution + "\n" + testing_support::kGlassTermsAndMaterial + R"(
[[bodies]]
material = "glass"
shape = "disc"
radius = 0.05
lattice = "rings"
[time]
end = 1e-3
[output]
dir = ')" +
         ::testing::TempDir() + "sphfrac-resolution-test'\n";
}

TEST(ResolutionOverride, SpacingReplacesTargetCount) {
  const sim::Scene s = sim::parse_scene(scene("target_count = 500"), kFile, {"spacing=0.004"});
  EXPECT_FALSE(s.target_count.has_value());
  EXPECT_REL("spacing", s.spacing, 0.004, 1e-15);
  EXPECT_EQ(s.toml_text.find("target_count"), std::string::npos)
      << "the stored scene still names target_count";
}

TEST(ResolutionOverride, TargetCountReplacesSpacing) {
  const sim::Scene s = sim::parse_scene(scene("spacing = 0.004"), kFile, {"target_count=1000"});
  ASSERT_TRUE(s.target_count.has_value());
  EXPECT_EQ(*s.target_count, 1000);
  EXPECT_REL("spacing near sqrt(area / N)", s.spacing, std::sqrt(std::numbers::pi * 0.05 * 0.05 / 1000),
             0.05);
}

TEST(ResolutionOverride, TheLastResolutionOverrideWins) {
  const sim::Scene s =
      sim::parse_scene(scene("target_count = 500"), kFile, {"target_count=800", "spacing=0.003"});
  EXPECT_FALSE(s.target_count.has_value());
  EXPECT_REL("spacing", s.spacing, 0.003, 1e-15);
}

TEST(ResolutionOverride, BothInTheFileIsStillAnError) {
  try {
    sim::parse_scene(scene("spacing = 0.004\ntarget_count = 500"), kFile);
    ADD_FAILURE() << "no SceneError for a file giving both spacing and target_count";
  } catch (const sim::SceneError& e) {
    EXPECT_EQ(e.key, "spacing");
    EXPECT_NE(std::string(e.what()).find("not both"), std::string::npos) << e.what();
  }
}

TEST(ResolutionOverride, NestedKeysNamedSpacingAreUntouched) {
  // Only the top-level key is the resolution; a nested key of that name is validated as usual.
  EXPECT_THROW(sim::parse_scene(scene("target_count = 500"), kFile, {"time.spacing=1"}), sim::SceneError);
}

}  // namespace
