// Scene keys of the shapes a user brings: regular polygons (also through --set, as studies do),
// rocks, vertex files and meshes beside the scene, random convex polyhedra, and the affine initial
// velocity; every bad value is a SceneError naming the key, and the file where there is one.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "sim/geometry/lattice.hpp"
#include "sim/geometry/mesh_shape.hpp"
#include "sim/geometry/shapes.hpp"
#include "sim/scene/scene_toml.hpp"
#include "tests/support/scene_error.hpp"
#include "tests/support/tolerance.hpp"

namespace {

using testing_support::edit;

// One folder per test: ctest runs the tests side by side, and two of them write a cube.off.
std::string folder() {
  const std::string d = ::testing::TempDir() + "sphfrac-scene-shapes-" + std::to_string(::getpid()) + "-" +
                        ::testing::UnitTest::GetInstance()->current_test_info()->name() + "/";
  std::filesystem::create_directories(d);
  return d;
}
std::string scene_file() { return folder() + "scene.toml"; }  // relative shape files are found beside it

std::string scene(int dim, const std::string& body) {
  return "dimension = " + std::to_string(dim) + "\nspacing = 0.001\n" +
         testing_support::kGlassTermsAndMaterial + R"(
[[bodies]]
material = "glass"
)" + body +
         R"(
[time]
end = 1e-3
[output]
dir = ')" +
         folder() + "out'\n";
}

void expect_error(const std::string& text, const std::string& key, const std::string& reason,
                  const std::vector<std::string>& overrides = {}) {
  testing_support::expect_scene_error(text, scene_file(), key, reason, overrides);
}

TEST(SceneShapes, RegularPolygonBecomesAPolygonOfTheGivenArea) {
  const auto s =
      sim::parse_scene(scene(2,
                             "shape = \"regular_polygon\"\nsides = 6\narea = 4e-4\ncenter = [0.1, 0.2]\n"
                             "rotation_deg = 15"),
                       scene_file());
  const auto& b = s.bodies[0];
  EXPECT_EQ(b.shape, "polygon");
  EXPECT_EQ(b.vertices.size(), 6u);
  EXPECT_REL("area", sim::body_area(b, 2), 4e-4, 1e-13);
  EXPECT_REL("rotation", b.rotation_deg, 15.0, 0);
  EXPECT_REL("velocity origin x", b.velocity_origin[0], 0.1, 1e-13);
  const auto r =
      sim::parse_scene(scene(2, "shape = \"regular_polygon\"\nsides = 4\nradius = 0.01"), scene_file());
  EXPECT_REL("square from circumradius", sim::body_area(r.bodies[0], 2), 2e-4, 1e-13);
}

TEST(SceneShapes, StudyOverridesTurnADiscIntoRegularPolygons) {
  const std::string disc = scene(2, "shape = \"disc\"\nradius = 0.0113\n");
  for (int sides : {3, 5, 12}) {
    const auto s = sim::parse_scene(
        disc, scene_file(),
        {"bodies.0.shape=regular_polygon", "bodies.0.sides=" + std::to_string(sides), "bodies.0.area=4e-4"});
    EXPECT_EQ(s.bodies[0].vertices.size(), static_cast<std::size_t>(sides));
    EXPECT_REL("area wins over the disc's radius", sim::body_area(s.bodies[0], 2), 4e-4, 1e-13);
  }
}

TEST(SceneShapes, LatticeErrorNamesTheShapeTheUserGave) {
  expect_error(scene(2, "shape = \"regular_polygon\"\nsides = 5\narea = 1e-4\nlattice = \"rings\""),
               "bodies.0.lattice",
               "not available for shape \"regular_polygon\" in 2D; allowed: square, hexagonal");
}

TEST(SceneShapes, RegularPolygonErrors) {
  expect_error(scene(2, "shape = \"regular_polygon\"\nsides = 2\narea = 1e-4"), "bodies.0.sides",
               "must be an integer in [3,");
  expect_error(scene(2, "shape = \"regular_polygon\"\nsides = 4.5\narea = 1e-4"), "bodies.0.sides",
               "expected an integer");
  expect_error(scene(2, "shape = \"regular_polygon\"\narea = 1e-4"), "bodies.0.sides",
               "missing required key");
  expect_error(scene(2, "shape = \"regular_polygon\"\nsides = 5"), "bodies.0.area",
               "give area (m^2) or radius");
  expect_error(scene(2, "shape = \"regular_polygon\"\nsides = 5\narea = -1"), "bodies.0.area", "must be > 0");
  expect_error(scene(2, "shape = \"regular_polygon\"\nsides = 5\narea = 1e-4\nsize = [1, 1]"),
               "bodies.0.size", "not used by shape \"regular_polygon\"");
  expect_error(scene(3, "shape = \"regular_polygon\"\nsides = 5\narea = 1e-4"), "bodies.0.shape",
               "unknown shape in 3D");
}

TEST(SceneShapes, RockIsASeededPolygon) {
  const std::string rock =
      scene(2, "shape = \"rock\"\nseed = 3\nradius = 0.02\nroughness = 0.5\ncenter = [0, 0.05]");
  const auto a = sim::parse_scene(rock, scene_file()), b = sim::parse_scene(rock, scene_file());
  EXPECT_EQ(a.bodies[0].shape, "polygon");
  EXPECT_EQ(a.bodies[0].vertices, b.bodies[0].vertices);
  EXPECT_NE(a.bodies[0].vertices,
            sim::parse_scene(rock, scene_file(), {"bodies.0.seed=4"}).bodies[0].vertices);
  EXPECT_GT(sim::fill_body(a.bodies[0], 2, a.spacing).size(), 300u);
  expect_error(rock, "bodies.0.roughness", "must lie in [0, 1)", {"bodies.0.roughness=1.0"});
  expect_error(rock, "bodies.0.points", "must be an integer in [3,", {"bodies.0.points=2"});
  expect_error(rock, "bodies.0.radius", "must be > 0", {"bodies.0.radius=0"});
}

TEST(SceneShapes, VerticesFileIsReadBesideTheScene) {
  std::ofstream(folder() + "square.xy") << "# 20 mm square\n0 0\n0.02 0\n0.02, 0.02\n0 0.02\n";
  const auto s =
      sim::parse_scene(scene(2, "shape = \"polygon\"\nvertices_file = \"square.xy\""), scene_file());
  EXPECT_EQ(s.bodies[0].vertices.size(), 4u);
  EXPECT_REL("area", sim::body_area(s.bodies[0], 2), 4e-4, 1e-12);
  EXPECT_EQ(s.bodies[0].shape_file, folder() + "square.xy");

  std::ofstream(folder() + "bad.xy") << "0 0\n0.02 0\n0.02 zero\n";
  expect_error(scene(2, "shape = \"polygon\"\nvertices_file = \"bad.xy\""), "bodies.0.vertices_file",
               folder() + "bad.xy:3: \"zero\" is not a number");
  std::ofstream(folder() + "clockwise.xy") << "0 0\n0 0.02\n0.02 0.02\n0.02 0\n";
  expect_error(scene(2, "shape = \"polygon\"\nvertices_file = \"clockwise.xy\""), "bodies.0.vertices_file",
               "clockwise");
  expect_error(scene(2, "shape = \"polygon\"\nvertices_file = \"missing.xy\""), "bodies.0.vertices_file",
               "cannot open");
  expect_error(scene(2, "shape = \"polygon\"\nvertices_file = \"square.xy\"\nvertices = [[0,0],[1,0],[0,1]]"),
               "bodies.0.vertices_file", "not both");
  expect_error(scene(2, "shape = \"polygon\""), "bodies.0.vertices", "or vertices_file");
}

const std::string kCube =
    "OFF\n8 6 0\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n0 0 1\n1 0 1\n1 1 1\n0 1 1\n"
    "4 0 3 2 1\n4 4 5 6 7\n4 0 1 5 4\n4 2 3 7 6\n4 1 2 6 5\n4 0 4 7 3\n";

TEST(SceneShapes, MeshFileIsScaledPlacedAndFilled) {
  std::ofstream(folder() + "cube.off") << kCube;
  // A 10 mm cube given in mm, its centroid moved to `center`.
  const auto s = sim::parse_scene(
      scene(3, "shape = \"mesh\"\nmesh_file = \"cube.off\"\nscale = 0.01\ncenter = [0, 0, 0.1]"),
      scene_file());
  const auto& b = s.bodies[0];
  EXPECT_EQ(b.shape, "mesh");
  EXPECT_REL("volume", sim::body_area(b, 3), 1e-6, 1e-12);
  EXPECT_REL("centroid z", sim::surface_centroid(b.surface)[2], 0.1, 1e-12);
  EXPECT_EQ(sim::fill_body(b, 3, s.spacing).size(), 1000u);
  // Without center the mesh stays where the file puts it.
  const auto t =
      sim::parse_scene(scene(3, "shape = \"mesh\"\nmesh_file = \"cube.off\"\nscale = 0.01"), scene_file());
  EXPECT_REL("centre from the file", t.bodies[0].center[0], 0.005, 1e-12);
}

TEST(SceneShapes, MeshRefusalsNameTheFileAndTheReason) {
  std::string open = kCube;
  open.replace(open.find("8 6 0"), 5, "8 5 0");
  open.erase(open.find("4 0 4 7 3"));
  std::ofstream(folder() + "open.off") << open;
  expect_error(scene(3, "shape = \"mesh\"\nmesh_file = \"open.off\""), "bodies.0.mesh_file",
               folder() + "open.off: the surface is not closed");
  expect_error(scene(3, "shape = \"mesh\"\nmesh_file = \"nothing.stl\""), "bodies.0.mesh_file",
               "no such file");
  std::ofstream(folder() + "cube.off") << kCube;
  // A 0.4 mm cube at 1 mm spacing holds no particle.
  expect_error(scene(3, "shape = \"mesh\"\nmesh_file = \"cube.off\"\nscale = 0.0004"), "bodies.0",
               "contains no particles at spacing 0.001 m (body smaller than the spacing); shape from " +
                   folder() + "cube.off");
  expect_error(scene(3, "shape = \"mesh\"\nscale = 0.01"), "bodies.0.mesh_file", "missing required key");
}

TEST(SceneShapes, ConvexPolyhedronIsASeededMesh) {
  const std::string poly = scene(3,
                                 "shape = \"convex_polyhedron\"\nradius = 0.01\npoints = 30\nseed = 9\n"
                                 "center = [0, 0, 0.05]");
  const auto a = sim::parse_scene(poly, scene_file());
  EXPECT_EQ(a.bodies[0].shape, "mesh");
  EXPECT_REL("centroid", sim::surface_centroid(a.bodies[0].surface)[2], 0.05, 1e-12);
  EXPECT_EQ(a.bodies[0].surface.points, sim::parse_scene(poly, scene_file()).bodies[0].surface.points);
  expect_error(poly, "bodies.0.points", "must be an integer in [4,", {"bodies.0.points=3"});
}

TEST(SceneShapes, AffineVelocityKeys) {
  const std::string disc = scene(2,
                                 "shape = \"disc\"\nradius = 0.01\ncenter = [0.1, 0]\n"
                                 "initial_velocity_gradient = [[1, 2], [3, 4]]");
  const auto s = sim::parse_scene(disc, scene_file());
  EXPECT_EQ(s.bodies[0].initial_velocity_gradient[1][0], 3.0);
  EXPECT_EQ(s.bodies[0].velocity_origin[0], 0.1);  // the body centre by default
  const auto o = sim::parse_scene(disc, scene_file(), {"bodies.0.velocity_origin=[0, 0.5]"});
  EXPECT_EQ(o.bodies[0].velocity_origin[1], 0.5);
  expect_error(disc, "bodies.0.initial_velocity_gradient", "expected 2 rows of 2 numbers",
               {"bodies.0.initial_velocity_gradient=[[1, 2, 0], [3, 4, 0], [0, 0, 0]]"});
  expect_error(disc, "bodies.0.initial_velocity_gradient", "expected a number",
               {"bodies.0.initial_velocity_gradient=[[1, \"a\"], [3, 4]]"});
  expect_error(scene(2, "shape = \"disc\"\nradius = 0.01\nvelocity_origin = [0, 0]"),
               "bodies.0.velocity_origin", "needs initial_velocity_gradient");
  const auto t = sim::parse_scene(scene(3,
                                        "shape = \"sphere\"\nradius = 0.005\n"
                                        "initial_velocity_gradient = [[0, 0, 1], [0, 0, 0], [-1, 0, 0]]"),
                                  scene_file());
  EXPECT_EQ(t.bodies[0].initial_velocity_gradient[2][0], -1.0);
}

}  // namespace
