// Every scene in cases/shapes/ loads (its vertex and mesh files are found beside it) and fills its
// body with a plausible number of particles: the examples the docs point to cannot rot.
#include <gtest/gtest.h>

#include <filesystem>

#include "sim/geometry/lattice.hpp"
#include "sim/geometry/shapes.hpp"
#include "sim/scene/scene_toml.hpp"
#include "tests/support/tolerance.hpp"

namespace {

TEST(ShapeCases, EveryShapeSceneLoadsAndFills) {
  const std::filesystem::path dir = std::filesystem::path(SPHFRAC_SOURCE_DIR) / "cases" / "shapes";
  int scenes = 0;
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    if (entry.path().extension() != ".toml") continue;
    SCOPED_TRACE(entry.path().string());
    const auto s = sim::load_scene(entry.path().string(),
                                   {"output.dir=" + ::testing::TempDir() + "sphfrac-shape-cases"});
    const auto& b = s.bodies.at(0);
    const double count = static_cast<double>(sim::fill_body(b, s.dimension, s.spacing).size());
    // Coarse bodies (~10^3 particles): within 15 % of volume / dx^D.
    EXPECT_REL("count", count, sim::body_area(b, s.dimension) / std::pow(s.spacing, s.dimension), 0.15);
    ++scenes;
  }
  EXPECT_EQ(scenes, 5);
}

}  // namespace
