#pragma once
// Polygon outlines made for a body: a regular polygon, a seeded random rock, or vertices read from
// a file. Each returns counter-clockwise vertices; the scene loader stores them as a "polygon".
#include <cstdint>
#include <stdexcept>
#include <string>

#include "sim/geometry/shapes.hpp"

namespace sim {

/// Circumradius of a regular polygon with `sides` sides and area `area`.
double regular_polygon_circumradius(int sides, double area);

/// `sides` vertices on a circle of radius `circumradius` about `center`, the first along +y.
Polygon2 regular_polygon(int sides, double circumradius, const std::array<double, 2>& center);

struct RockOutline {
  std::uint64_t seed = 1;
  int points = 24;         ///< random points whose convex hull is the rock's base outline
  double roughness = 0.2;  ///< in [0, 1): radial jitter of the extra points on the hull edges
  double radius = 0.0;     ///< the points are drawn uniformly in a disc of this radius (m)
};

/// Convex hull (CGAL) of seeded random points, each hull edge split in kRockEdgeSplits parts whose
/// inner points move radially by a factor in [1 - roughness/2, 1 + roughness/2], centroid at `center`.
/// The same seed gives the same outline with any compiler. Throws std::invalid_argument for bad input
/// or an outline that is not simple.
Polygon2 rock_outline(const RockOutline& rock, const std::array<double, 2>& center);

/// A file could not give a polygon: the reason names the file and, where it applies, the line.
struct OutlineFileError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

/// Vertices from a text file, one "x y" or "x, y" per line; '#' starts a comment, blank lines are
/// skipped. No check of simplicity or orientation (the scene loader does those as for `vertices`).
Polygon2 read_vertex_file(const std::string& path);

}  // namespace sim
