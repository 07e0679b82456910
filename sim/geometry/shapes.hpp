#pragma once
// Body shapes: membership tests, areas, polygon checks and the local frame a lattice is laid out in.
// Pure geometry on BodyConfig; no lattice or TOML knowledge.
#include <Eigen/Dense>
#include <array>
#include <memory>
#include <string>
#include <vector>

#include "sim/scene/scene.hpp"

namespace sim {

using Polygon2 = std::vector<std::array<double, 2>>;
class SurfaceInside;  // sim/geometry/mesh_shape.hpp

/// Shape names a scene may give in a dimension (2: disc annulus rectangle polygon regular_polygon
/// rock; 3: sphere box convex_polyhedron mesh). The loader turns regular_polygon and rock into
/// "polygon" and convex_polyhedron into "mesh"; Shape and body_area take the built names only.
const std::vector<std::string>& known_shapes(int dimension);

/// Shoelace area: positive when the vertices run counter-clockwise.
double polygon_signed_area(const Polygon2& v);
/// Area centroid of a simple polygon (either orientation).
std::array<double, 2> polygon_centroid(const Polygon2& v);
/// True if no edge has zero length and no two non-adjacent edges touch or cross.
bool polygon_is_simple(const Polygon2& v);
/// Even-odd point-in-polygon test; points on an edge may fall either way.
bool point_in_polygon(const Polygon2& v, double x, double y);

/// Area (2D) or volume (3D) of the body's shape, for mass checks (m^2 or m^3).
double body_area(const BodyConfig& body, int dimension);

/// A body's shape expressed in its own frame: origin at the centre (centroid for a polygon), axes
/// turned by rotation_deg about z. Lattices are laid out in this frame so rotated edges stay straight.
class Shape {
 public:
  enum class Kind { disc, annulus, rectangle, polygon, sphere, box, mesh };

  /// Throws std::invalid_argument for a shape name not valid in `dimension`.
  Shape(const BodyConfig& body, int dimension);

  Kind kind() const { return kind_; }
  /// Strictly inside, for a point q given in the local frame. Points within a relative 1e-9 of the
  /// boundary count as on it (outside), so lattice points exactly on an edge do not flip with roundoff.
  bool contains_local(const Eigen::Vector3d& q) const;
  /// Strictly inside, for a world point.
  bool contains(const Eigen::Vector3d& p) const { return contains_local(to_local(p)); }
  /// Centre and half-widths of a local-frame box enclosing the shape (z = 0 in 2D). The centre is 0
  /// except for a polygon, whose local origin is its centroid.
  const Eigen::Vector3d& box_centre() const { return box_centre_; }
  const Eigen::Vector3d& half_extent() const { return half_extent_; }
  Eigen::Vector3d to_world(const Eigen::Vector3d& q) const { return origin_ + rot_ * q; }
  Eigen::Vector3d to_local(const Eigen::Vector3d& p) const { return rot_.transpose() * (p - origin_); }

 private:
  double edge_distance(const Eigen::Vector3d& q) const;  // polygon: distance to the nearest edge

  Kind kind_;
  Eigen::Vector3d origin_ = Eigen::Vector3d::Zero();
  Eigen::Matrix3d rot_ = Eigen::Matrix3d::Identity();
  Eigen::Vector3d box_centre_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d half_extent_ = Eigen::Vector3d::Zero();
  double tol_ = 0.0;                             // boundary tolerance, relative to the shape size
  double r_in_ = 0.0, r_out_ = 0.0;              // disc/sphere use r_out_
  Polygon2 local_vertices_;                      // polygon, relative to its centroid
  std::shared_ptr<const SurfaceInside> inside_;  // mesh (world coordinates); shared by copies
};

}  // namespace sim
