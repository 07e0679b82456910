#include "sim/geometry/shapes.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

#include "sim/geometry/mesh_shape.hpp"

namespace sim {
namespace {

using P2 = std::array<double, 2>;

double cross(const P2& o, const P2& a, const P2& b) {
  return (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0]);
}

// q lies on segment [a, b], given that the three points are collinear.
bool on_segment(const P2& a, const P2& b, const P2& q) {
  return std::min(a[0], b[0]) <= q[0] && q[0] <= std::max(a[0], b[0]) && std::min(a[1], b[1]) <= q[1] &&
         q[1] <= std::max(a[1], b[1]);
}

int sign(double x) { return (x > 0) - (x < 0); }

// Closed segments [a, b] and [c, d] share at least one point (standard orientation test).
bool segments_touch(const P2& a, const P2& b, const P2& c, const P2& d) {
  const int o1 = sign(cross(a, b, c)), o2 = sign(cross(a, b, d));
  const int o3 = sign(cross(c, d, a)), o4 = sign(cross(c, d, b));
  if (o1 != o2 && o3 != o4) return true;
  return (o1 == 0 && on_segment(a, b, c)) || (o2 == 0 && on_segment(a, b, d)) ||
         (o3 == 0 && on_segment(c, d, a)) || (o4 == 0 && on_segment(c, d, b));
}

Shape::Kind kind_of(const std::string& shape, int dimension) {
  if (dimension == 2) {
    if (shape == "disc") return Shape::Kind::disc;
    if (shape == "annulus") return Shape::Kind::annulus;
    if (shape == "rectangle") return Shape::Kind::rectangle;
    if (shape == "polygon") return Shape::Kind::polygon;
  } else if (dimension == 3) {
    if (shape == "sphere") return Shape::Kind::sphere;
    if (shape == "box") return Shape::Kind::box;
    if (shape == "mesh") return Shape::Kind::mesh;
  }
  throw std::invalid_argument("shape \"" + shape + "\" is not available in " + std::to_string(dimension) +
                              "D");
}

Eigen::Vector3d vec3(const std::array<double, 3>& a) { return {a[0], a[1], a[2]}; }

}  // namespace

const std::vector<std::string>& known_shapes(int dimension) {
  static const std::vector<std::string> two{"disc",    "annulus",         "rectangle",
                                            "polygon", "regular_polygon", "rock"};
  static const std::vector<std::string> three{"sphere", "box", "convex_polyhedron", "mesh"};
  static const std::vector<std::string> none;
  return dimension == 2 ? two : dimension == 3 ? three : none;
}

double polygon_signed_area(const Polygon2& v) {
  double a = 0.0;
  for (std::size_t i = 0, n = v.size(); i < n; ++i) {
    const P2& p = v[i];
    const P2& q = v[(i + 1) % n];
    a += p[0] * q[1] - q[0] * p[1];
  }
  return 0.5 * a;
}

std::array<double, 2> polygon_centroid(const Polygon2& v) {
  const double a = polygon_signed_area(v);
  double cx = 0.0, cy = 0.0;
  for (std::size_t i = 0, n = v.size(); i < n; ++i) {
    const P2& p = v[i];
    const P2& q = v[(i + 1) % n];
    const double w = p[0] * q[1] - q[0] * p[1];
    cx += (p[0] + q[0]) * w;
    cy += (p[1] + q[1]) * w;
  }
  return {cx / (6.0 * a), cy / (6.0 * a)};
}

bool polygon_is_simple(const Polygon2& v) {
  const std::size_t n = v.size();
  if (n < 3) return false;
  for (std::size_t i = 0; i < n; ++i)
    if (v[i] == v[(i + 1) % n]) return false;  // zero-length edge (e.g. a repeated closing vertex)
  for (std::size_t i = 0; i < n; ++i) {
    const P2 &a = v[i], &b = v[(i + 1) % n];
    for (std::size_t j = i + 1; j < n; ++j) {
      const P2 &c = v[j], &d = v[(j + 1) % n];
      const bool adjacent = (j == i + 1) || (i == 0 && j == n - 1);
      if (!adjacent) {
        if (segments_touch(a, b, c, d)) return false;
        continue;
      }
      // Adjacent edges share one vertex; they must not fold back onto each other.
      const P2& shared = (j == i + 1) ? b : a;
      const P2& far_i = (j == i + 1) ? a : b;
      const P2& far_j = (j == i + 1) ? d : c;
      if (cross(shared, far_i, far_j) == 0.0 &&
          (on_segment(shared, far_i, far_j) || on_segment(shared, far_j, far_i)))
        return false;
    }
  }
  return true;
}

bool point_in_polygon(const Polygon2& v, double x, double y) {
  bool in = false;
  for (std::size_t i = 0, n = v.size(), j = n - 1; i < n; j = i++) {
    const P2 &a = v[i], &b = v[j];
    if ((a[1] > y) != (b[1] > y) && x < (b[0] - a[0]) * (y - a[1]) / (b[1] - a[1]) + a[0]) in = !in;
  }
  return in;
}

double body_area(const BodyConfig& body, int dimension) {
  constexpr double pi = std::numbers::pi;
  switch (kind_of(body.shape, dimension)) {
    case Shape::Kind::disc:
      return pi * body.radius * body.radius;
    case Shape::Kind::annulus:
      return pi * (body.outer_radius * body.outer_radius - body.inner_radius * body.inner_radius);
    case Shape::Kind::rectangle:
      return body.size[0] * body.size[1];
    case Shape::Kind::polygon:
      return std::abs(polygon_signed_area(body.vertices));
    case Shape::Kind::sphere:
      return 4.0 / 3.0 * pi * body.radius * body.radius * body.radius;
    case Shape::Kind::box:
      return body.size[0] * body.size[1] * body.size[2];
    case Shape::Kind::mesh:
      return surface_volume(body.surface);
  }
  return 0.0;
}

Shape::Shape(const BodyConfig& body, int dimension) : kind_(kind_of(body.shape, dimension)) {
  origin_ = vec3(body.center);
  const double angle = body.rotation_deg * std::numbers::pi / 180.0;
  switch (kind_) {
    case Kind::disc:
    case Kind::sphere:
      r_out_ = body.radius;
      half_extent_ = Eigen::Vector3d::Constant(r_out_);
      break;
    case Kind::annulus:
      r_in_ = body.inner_radius;
      r_out_ = body.outer_radius;
      half_extent_ = Eigen::Vector3d::Constant(r_out_);
      break;
    case Kind::rectangle:
    case Kind::box:
      half_extent_ = 0.5 * vec3(body.size);
      rot_ = Eigen::AngleAxisd(angle, Eigen::Vector3d::UnitZ()).toRotationMatrix();
      break;
    case Kind::polygon: {
      const auto c = polygon_centroid(body.vertices);
      origin_ = {c[0], c[1], 0.0};
      Eigen::Vector3d lo = Eigen::Vector3d::Constant(INFINITY), hi = -lo;
      for (const auto& p : body.vertices) {
        local_vertices_.push_back({p[0] - c[0], p[1] - c[1]});
        const Eigen::Vector3d q(p[0] - c[0], p[1] - c[1], 0.0);
        lo = lo.cwiseMin(q);
        hi = hi.cwiseMax(q);
      }
      box_centre_ = 0.5 * (lo + hi);
      half_extent_ = 0.5 * (hi - lo);
      rot_ = Eigen::AngleAxisd(angle, Eigen::Vector3d::UnitZ()).toRotationMatrix();
      break;
    }
    case Kind::mesh: {
      Eigen::Vector3d lo = Eigen::Vector3d::Constant(INFINITY), hi = -lo;
      for (const auto& p : body.surface.points) {
        lo = lo.cwiseMin(vec3(p) - origin_);
        hi = hi.cwiseMax(vec3(p) - origin_);
      }
      box_centre_ = 0.5 * (lo + hi);
      half_extent_ = 0.5 * (hi - lo);
      inside_ = std::make_shared<const SurfaceInside>(body.surface);
      break;
    }
  }
  if (dimension == 2) {
    origin_[2] = 0.0;
    half_extent_[2] = 0.0;
  }
  tol_ = 1e-9 * half_extent_.maxCoeff();
}

double Shape::edge_distance(const Eigen::Vector3d& q) const {
  double d = INFINITY;
  for (std::size_t i = 0, n = local_vertices_.size(); i < n; ++i) {
    const Eigen::Vector2d a(local_vertices_[i][0], local_vertices_[i][1]);
    const Eigen::Vector2d b(local_vertices_[(i + 1) % n][0], local_vertices_[(i + 1) % n][1]);
    const Eigen::Vector2d ab = b - a, aq = q.head<2>() - a;
    const double t = std::clamp(aq.dot(ab) / ab.squaredNorm(), 0.0, 1.0);
    d = std::min(d, (aq - t * ab).norm());
  }
  return d;
}

bool Shape::contains_local(const Eigen::Vector3d& q) const {
  switch (kind_) {
    case Kind::disc:
      return q.head<2>().norm() < r_out_ - tol_;
    case Kind::sphere:
      return q.norm() < r_out_ - tol_;
    case Kind::annulus: {
      const double r = q.head<2>().norm();
      return r > r_in_ + tol_ && r < r_out_ - tol_;
    }
    case Kind::rectangle:
      return std::abs(q[0]) < half_extent_[0] - tol_ && std::abs(q[1]) < half_extent_[1] - tol_;
    case Kind::box:
      return (q.cwiseAbs() - half_extent_).maxCoeff() < -tol_;
    case Kind::polygon:
      return point_in_polygon(local_vertices_, q[0], q[1]) && edge_distance(q) > tol_;
    case Kind::mesh:
      return (*inside_)(to_world(q));
  }
  return false;
}

}  // namespace sim
