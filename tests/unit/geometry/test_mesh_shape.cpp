// Closed triangle surfaces as bodies: a cube OFF fills with L^3/dx^3 particles, a tetrahedron's inside
// test is right on both sides of each face, an open or self-intersecting mesh is refused with the
// file and the reason, and a random convex polyhedron's lattice count matches its CGAL volume.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

#include "sim/geometry/lattice.hpp"
#include "sim/geometry/mesh_shape.hpp"
#include "sim/geometry/shapes.hpp"
#include "tests/support/tolerance.hpp"

namespace {

std::string write(const std::string& name, const std::string& text) {
  const std::string path = ::testing::TempDir() + "sphfrac-mesh-" + name;
  std::ofstream(path) << text;
  return path;
}

// A unit cube [0,1]^3 as quads (the reader triangulates them), faces listed outwards.
const std::string kCubeOff = R"(OFF
8 6 0
0 0 0
1 0 0
1 1 0
0 1 0
0 0 1
1 0 1
1 1 1
0 1 1
4 0 3 2 1
4 4 5 6 7
4 0 1 5 4
4 2 3 7 6
4 1 2 6 5
4 0 4 7 3
)";

sim::BodyConfig mesh_body(sim::TriangleSurface s) {
  sim::BodyConfig b;
  b.shape = "mesh";
  b.lattice = "cubic";
  b.center = {0, 0, 0};
  const auto c = sim::surface_centroid(s);
  b.center = {c[0], c[1], c[2]};
  b.surface = std::move(s);
  return b;
}

TEST(MeshShape, CubeOffReadsScalesAndFillsWithLCubedOverDxCubed) {
  const double scale = 0.02;  // the file's unit cube becomes 20 mm
  const auto s = sim::read_surface_file(write("cube.off", kCubeOff), scale);
  EXPECT_EQ(s.triangles.size(), 12u);
  EXPECT_REL("volume", sim::surface_volume(s), scale * scale * scale, 1e-12);
  const auto b = mesh_body(s);
  EXPECT_REL("body_area", sim::body_area(b, 3), scale * scale * scale, 1e-12);
  const double dx = 0.001;
  // Side 20 dx: the centred lattice puts exactly 20 points per row, none on a face.
  EXPECT_EQ(sim::fill_body(b, 3, dx).size(), 8000u);
}

TEST(MeshShape, InwardFacingFacesAreTurnedOutwards) {
  std::string inward = kCubeOff;
  for (auto [from, to] : {std::pair{"4 0 3 2 1", "4 1 2 3 0"},
                          {"4 4 5 6 7", "4 7 6 5 4"},
                          {"4 0 1 5 4", "4 4 5 1 0"},
                          {"4 2 3 7 6", "4 6 7 3 2"},
                          {"4 1 2 6 5", "4 5 6 2 1"},
                          {"4 0 4 7 3", "4 3 7 4 0"}})
    inward.replace(inward.find(from), std::string(from).size(), to);
  const auto s = sim::read_surface_file(write("inward.off", inward), 1.0);
  EXPECT_REL("volume", sim::surface_volume(s), 1.0, 1e-12);
}

TEST(MeshShape, AsciiStlTriangleSoupIsWelded) {
  // STL repeats each corner in every facet; the reader must merge them into a closed surface.
  const std::string stl = R"(solid tet
facet normal 0 0 -1
outer loop
vertex 0 0 0
vertex 0 1 0
vertex 1 0 0
endloop
endfacet
facet normal 0 -1 0
outer loop
vertex 0 0 0
vertex 1 0 0
vertex 0 0 1
endloop
endfacet
facet normal -1 0 0
outer loop
vertex 0 0 0
vertex 0 0 1
vertex 0 1 0
endloop
endfacet
facet normal 1 1 1
outer loop
vertex 1 0 0
vertex 0 1 0
vertex 0 0 1
endloop
endfacet
endsolid tet
)";
  const auto s = sim::read_surface_file(write("tet.stl", stl), 0.01);
  EXPECT_EQ(s.points.size(), 4u);
  EXPECT_EQ(s.triangles.size(), 4u);
  EXPECT_REL("volume", sim::surface_volume(s), 1e-6 / 6.0, 1e-12);
}

TEST(MeshShape, TetrahedronInsideTest) {
  sim::TriangleSurface t;
  t.points = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  t.triangles = {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}};
  EXPECT_REL("volume", sim::surface_volume(t), 1.0 / 6.0, 1e-14);
  const sim::SurfaceInside inside(t);
  EXPECT_TRUE(inside({0.1, 0.1, 0.1}));
  EXPECT_TRUE(inside({0.3, 0.3, 0.3}));   // x+y+z = 0.9 < 1
  EXPECT_FALSE(inside({0.4, 0.4, 0.4}));  // beyond the slanted face
  EXPECT_FALSE(inside({-0.01, 0.1, 0.1}));
  EXPECT_FALSE(inside({0.1, 0.1, -0.01}));
  EXPECT_FALSE(inside({0.0, 0.1, 0.1}));  // on a face: outside
  const sim::Shape shape(mesh_body(t), 3);
  EXPECT_TRUE(shape.contains({0.2, 0.2, 0.2}));
  EXPECT_FALSE(shape.contains({0.5, 0.5, 0.5}));
}

void expect_refused(const std::string& path, const std::string& reason) {
  try {
    sim::read_surface_file(path, 1.0);
    ADD_FAILURE() << "accepted " << path;
  } catch (const sim::MeshError& e) {
    EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find(reason), std::string::npos) << e.what();
  }
}

TEST(MeshShape, OpenSelfIntersectingAndUnreadableMeshesAreRefusedWithTheReason) {
  std::string open = kCubeOff;
  open.replace(open.find("8 6 0"), 5, "8 5 0");
  open.erase(open.find("4 0 4 7 3"));
  expect_refused(write("open.off", open), "not closed");
  // Two closed tetrahedra that pass through each other: closed, but self-intersecting.
  expect_refused(write("crossing.off", R"(OFF
8 8 0
0 0 0
1 0 0
0 1 0
0 0 1
0.2 0.2 0.2
1.2 0.2 0.2
0.2 1.2 0.2
0.2 0.2 1.2
3 0 2 1
3 0 1 3
3 0 3 2
3 1 2 3
3 4 6 5
3 4 5 7
3 4 7 6
3 5 6 7
)"),
                 "intersects itself");
  expect_refused(write("garbage.off", "this is not a mesh\n"), "cannot be read");
  expect_refused(::testing::TempDir() + "no-such-mesh.stl", "no such file");
}

TEST(MeshShape, ConvexPolyhedronVolumeMatchesTheLatticeCount) {
  const auto s = sim::random_convex_polyhedron(5, 40, 0.02);
  // The same bits every time (CGAL's hull order alone varies between calls; the surface is sorted).
  for (int k = 0; k < 20; ++k) {
    const auto again = sim::random_convex_polyhedron(5, 40, 0.02);
    ASSERT_EQ(again.points, s.points);
    ASSERT_EQ(again.triangles, s.triangles);
  }
  EXPECT_NE(s.points, sim::random_convex_polyhedron(6, 40, 0.02).points);
  const double volume = sim::surface_volume(s);
  EXPECT_GT(volume, 0.0);
  EXPECT_LT(volume, 4.0 / 3.0 * M_PI * 0.02 * 0.02 * 0.02);
  const double dx = 0.001;
  const double count = static_cast<double>(sim::fill_body(mesh_body(s), 3, dx).size());
  // ~ 10^4 cells; boundary cells give an error of order (surface dx)/volume.
  EXPECT_REL("count dx^3 / volume", count * dx * dx * dx, volume, 0.04);
}

}  // namespace
