// Generated 2D outlines: a regular polygon has its area and vertex count exactly and fills with
// area/dx^2 particles; a rock is the same for a seed on every platform, simple, rougher with
// roughness; a vertex file reads "x y" and "x, y" lines and names the line of a bad one.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <numbers>

#include "sim/geometry/lattice.hpp"
#include "sim/geometry/outlines.hpp"
#include "tests/support/tolerance.hpp"

namespace {

sim::BodyConfig polygon_body(sim::Polygon2 v) {
  sim::BodyConfig b;
  b.shape = "polygon";
  b.vertices = std::move(v);
  return b;
}

TEST(RegularPolygon, AreaVertexCountAndFirstVertexAlongY) {
  for (int sides : {3, 4, 5, 7, 12}) {
    const double area = 0.0123;
    const double r = sim::regular_polygon_circumradius(sides, area);
    const auto v = sim::regular_polygon(sides, r, {0.1, -0.2});
    ASSERT_EQ(v.size(), static_cast<std::size_t>(sides));
    EXPECT_REL("area", sim::polygon_signed_area(v), area, 1e-13);  // positive: counter-clockwise
    EXPECT_REL_ABS("first vertex x", v[0][0], 0.1, 0, 1e-15);
    EXPECT_REL("first vertex y", v[0][1], -0.2 + r, 1e-14);
    const auto c = sim::polygon_centroid(v);
    EXPECT_REL_ABS("centroid x", c[0], 0.1, 0, 1e-14);
    EXPECT_REL_ABS("centroid y", c[1], -0.2, 0, 1e-14);
    EXPECT_TRUE(sim::polygon_is_simple(v));
  }
}

TEST(RegularPolygon, LatticeFillCountMatchesAreaOverCellArea) {
  const double dx = 0.001, area = 0.0025;  // about 2,500 cells
  for (int sides : {3, 6, 9}) {
    for (const char* lattice : {"square", "hexagonal"}) {
      auto b =
          polygon_body(sim::regular_polygon(sides, sim::regular_polygon_circumradius(sides, area), {0, 0}));
      b.lattice = lattice;
      const double count = static_cast<double>(sim::fill_body(b, 2, dx).size());
      // Boundary cells: O(perimeter/dx) of ~2,500, a triangle's perimeter being the longest.
      EXPECT_REL((std::to_string(sides) + " sides, " + lattice).c_str(), count, area / (dx * dx), 0.03);
    }
  }
}

TEST(Rock, SameSeedSameOutlineOtherSeedOther) {
  sim::RockOutline rock{.seed = 42, .roughness = 0.4, .radius = 0.05};
  const auto a = sim::rock_outline(rock, {0.0, 0.1});
  const auto b = sim::rock_outline(rock, {0.0, 0.1});
  EXPECT_EQ(a, b);
  rock.seed = 43;
  EXPECT_NE(sim::rock_outline(rock, {0.0, 0.1}), a);
  EXPECT_TRUE(sim::polygon_is_simple(a));
  EXPECT_GT(sim::polygon_signed_area(a), 0.0);
  const auto c = sim::polygon_centroid(a);
  EXPECT_REL_ABS("centroid x", c[0], 0.0, 0, 1e-12);
  EXPECT_REL_ABS("centroid y", c[1], 0.1, 0, 1e-12);
}

TEST(Rock, OutlineForASeedIsPinned) {
  // Values computed once; mt19937_64's stream is fixed by the standard and the draws avoid
  // std::uniform_real_distribution, so every standard library must give these.
  const auto v = sim::rock_outline({.seed = 7, .roughness = 0.3, .radius = 1.0}, {0.0, 0.0});
  ASSERT_EQ(v.size(), 28u);
  EXPECT_REL("x0", v[0][0], -0.75323623595116329, 1e-12);
  EXPECT_REL("y0", v[0][1], -0.48198250780508239, 1e-12);
}

TEST(Rock, RoughnessAddsJitteredPointsAndKeepsItSimple) {
  sim::RockOutline rock{.points = 30, .roughness = 0.0, .radius = 0.05};
  const auto smooth = sim::rock_outline(rock, {0, 0});
  rock.roughness = 0.9;
  for (std::uint64_t seed = 1; seed <= 50; ++seed) {
    rock.seed = seed;
    const auto rough = sim::rock_outline(rock, {0, 0});
    EXPECT_TRUE(sim::polygon_is_simple(rough)) << "seed " << seed;
  }
  rock.seed = 1;
  const auto rough = sim::rock_outline(rock, {0, 0});
  EXPECT_EQ(rough.size(), 4 * smooth.size());  // three extra points per hull edge
  EXPECT_THROW(sim::rock_outline({1, 24, 1.0, 0.05}, {0, 0}), std::invalid_argument);
  EXPECT_THROW(sim::rock_outline({1, 2, 0.1, 0.05}, {0, 0}), std::invalid_argument);
}

class VertexFile : public ::testing::Test {
 protected:
  std::string write(const std::string& text) {
    const std::string path = ::testing::TempDir() + "sphfrac-vertices-" +
                             ::testing::UnitTest::GetInstance()->current_test_info()->name() + ".txt";
    std::ofstream(path) << text;
    return path;
  }
};

TEST_F(VertexFile, ReadsSpacesCommasCommentsAndBlankLines) {
  const auto path = write("# a square\n0 0\n1.5, 0   # comment\n\n1.5\t2e0\n  0 , 2\n");
  const sim::Polygon2 expected{{0, 0}, {1.5, 0}, {1.5, 2}, {0, 2}};
  EXPECT_EQ(sim::read_vertex_file(path), expected);
}

TEST_F(VertexFile, ErrorsNameTheFileTheLineAndTheReason) {
  auto expect_error = [](const std::string& path, const std::string& what) {
    try {
      sim::read_vertex_file(path);
      ADD_FAILURE() << "no error for " << what;
    } catch (const sim::OutlineFileError& e) {
      EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find(what), std::string::npos) << e.what();
    }
  };
  expect_error(write("0 0\n1 0\n1 x\n"), ":3: \"x\" is not a number");
  expect_error(write("0 0\n1 0 5\n"), ":2: expected two numbers \"x y\", found 3");
  expect_error(write("0 0\n7\n"), ":2: expected two numbers \"x y\", found 1");
  expect_error(::testing::TempDir() + "no-such-vertex-file.txt", "cannot open");
}

}  // namespace
