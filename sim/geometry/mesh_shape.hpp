#pragma once
// Closed triangle surfaces as body shapes (3D): read from OFF/STL/PLY files, or a seeded random
// convex polyhedron, and the inside test. CGAL does the work in mesh_shape.cpp; this header keeps
// CGAL out of everything that includes it.
#include <Eigen/Dense>
#include <cstdint>
#include <memory>
#include <stdexcept>
#include <string>

#include "sim/scene/scene.hpp"

namespace sim {

/// A surface refused as a body: not readable, not closed, self-intersecting, degenerate.
struct MeshError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

/// Read `path` (.off, .stl, .ply, .obj: CGAL::IO::read_polygon_mesh), triangulate, multiply every
/// coordinate by `scale`, and check it: closed, not self-intersecting, positive volume (a surface
/// oriented inwards is turned outwards). Throws MeshError with the file and the reason.
TriangleSurface read_surface_file(const std::string& path, double scale);

/// Convex hull (CGAL convex_hull_3) of `points` seeded points drawn uniformly in a ball of `radius`
/// about the origin; the same seed gives the same polyhedron with any compiler.
TriangleSurface random_convex_polyhedron(std::uint64_t seed, int points, double radius);

/// Enclosed volume (m^3; CGAL::Polygon_mesh_processing::volume) and volume centroid.
double surface_volume(const TriangleSurface& s);
Eigen::Vector3d surface_centroid(const TriangleSurface& s);

/// The same surface moved by `shift`.
TriangleSurface translated(TriangleSurface s, const Eigen::Vector3d& shift);

/// Strict inside test for a closed surface (CGAL::Side_of_triangle_mesh on an AABB tree built once).
/// Points exactly on the surface are outside.
class SurfaceInside {
 public:
  explicit SurfaceInside(const TriangleSurface& s);
  ~SurfaceInside();
  SurfaceInside(const SurfaceInside&) = delete;
  SurfaceInside& operator=(const SurfaceInside&) = delete;
  bool operator()(const Eigen::Vector3d& p) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace sim
