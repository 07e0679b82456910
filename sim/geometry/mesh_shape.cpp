#include "sim/geometry/mesh_shape.hpp"

#include <CGAL/AABB_face_graph_triangle_primitive.h>
#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/IO/polygon_mesh_io.h>
#include <CGAL/Polygon_mesh_processing/measure.h>
#include <CGAL/Polygon_mesh_processing/orientation.h>
#include <CGAL/Polygon_mesh_processing/self_intersections.h>
#include <CGAL/Polygon_mesh_processing/triangulate_faces.h>
#include <CGAL/Side_of_triangle_mesh.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/helpers.h>
#include <CGAL/convex_hull_3.h>
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <numbers>
#include <numeric>
#include <random>

#include "sim/geometry/seeded_draw.hpp"

namespace sim {
namespace {

namespace PMP = CGAL::Polygon_mesh_processing;
using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Mesh = CGAL::Surface_mesh<K::Point_3>;

// Points sorted, each triangle starting at its smallest index (orientation kept), triangles
// sorted: CGAL's hull comes out in an order that can change from run to run, and the volume (so
// the particle mass) is summed in this order, so one surface must always give the same bits.
TriangleSurface canonical(const TriangleSurface& in) {
  std::vector<std::uint32_t> order(in.points.size());
  std::iota(order.begin(), order.end(), 0u);
  std::sort(order.begin(), order.end(), [&](auto a, auto b) { return in.points[a] < in.points[b]; });
  TriangleSurface out;
  std::vector<std::uint32_t> new_index(in.points.size());
  for (std::uint32_t k = 0; k < order.size(); ++k) {
    new_index[order[k]] = k;
    out.points.push_back(in.points[order[k]]);
  }
  for (const auto& t : in.triangles) {
    std::array<std::uint32_t, 3> u{new_index[t[0]], new_index[t[1]], new_index[t[2]]};
    std::rotate(u.begin(), std::min_element(u.begin(), u.end()), u.end());
    out.triangles.push_back(u);
  }
  std::sort(out.triangles.begin(), out.triangles.end());
  return out;
}

TriangleSurface to_surface(const Mesh& m) {
  TriangleSurface s;
  std::vector<std::uint32_t> index(m.num_vertices(), 0);  // num_vertices counts removed slots too
  for (const auto v : m.vertices()) {
    index[v.idx()] = static_cast<std::uint32_t>(s.points.size());
    const auto& p = m.point(v);
    s.points.push_back({p.x(), p.y(), p.z()});
  }
  for (const auto f : m.faces()) {
    std::array<std::uint32_t, 3> t{};
    int k = 0;
    for (const auto v : CGAL::vertices_around_face(m.halfedge(f), m)) t[k++] = index[v.idx()];
    s.triangles.push_back(t);
  }
  return canonical(s);
}

Mesh to_mesh(const TriangleSurface& s) {
  Mesh m;
  std::vector<Mesh::Vertex_index> v;
  v.reserve(s.points.size());
  for (const auto& p : s.points) v.push_back(m.add_vertex(K::Point_3(p[0], p[1], p[2])));
  for (const auto& t : s.triangles) m.add_face(v[t[0]], v[t[1]], v[t[2]]);
  return m;
}

}  // namespace

TriangleSurface read_surface_file(const std::string& path, double scale) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) throw MeshError(path + ": no such file");
  Mesh m;
  // The PMP reader merges the duplicate points of an STL triangle soup and orients the faces.
  if (!PMP::IO::read_polygon_mesh(path, m) || m.is_empty())
    throw MeshError(path +
                    ": cannot be read as a polygon mesh (OFF, STL, PLY or OBJ; faces must form a "
                    "manifold surface)");
  if (!CGAL::is_triangle_mesh(m) && !PMP::triangulate_faces(m))
    throw MeshError(path + ": a face cannot be triangulated");
  if (!CGAL::is_closed(m)) throw MeshError(path + ": the surface is not closed (it has boundary edges)");
  if (PMP::does_self_intersect(m)) throw MeshError(path + ": the surface intersects itself");
  for (auto v : m.vertices()) {
    const auto& p = m.point(v);
    m.point(v) = K::Point_3(scale * p.x(), scale * p.y(), scale * p.z());
  }
  const double volume = PMP::volume(m);
  if (!(std::abs(volume) > 0.0)) throw MeshError(path + ": the surface encloses no volume");
  if (volume < 0.0) PMP::reverse_face_orientations(m);  // faces listed clockwise: turn them outwards
  return to_surface(m);
}

TriangleSurface random_convex_polyhedron(std::uint64_t seed, int points, double radius) {
  if (points < 4) throw MeshError("a convex polyhedron needs at least 4 points");
  if (!(radius > 0.0)) throw MeshError("radius must be > 0");
  std::mt19937_64 rng(seed);
  std::vector<K::Point_3> in;
  // Uniform in the ball: direction from the cosine of the polar angle, radius from the cube root.
  for (int i = 0; i < points; ++i) {
    const double z = 2.0 * unit_draw(rng) - 1.0, t = 2.0 * std::numbers::pi * unit_draw(rng);
    const double r = radius * std::cbrt(unit_draw(rng)), s = std::sqrt(1.0 - z * z);
    in.emplace_back(r * s * std::cos(t), r * s * std::sin(t), r * z);
  }
  Mesh m;
  CGAL::convex_hull_3(in.begin(), in.end(), m);
  if (m.number_of_faces() < 4 || !(PMP::volume(m) > 0.0))
    throw MeshError("the random points are coplanar; try another seed or more points");
  return to_surface(m);
}

double surface_volume(const TriangleSurface& s) { return PMP::volume(to_mesh(s)); }

Eigen::Vector3d surface_centroid(const TriangleSurface& s) {
  const auto c = PMP::centroid(to_mesh(s));
  return {c.x(), c.y(), c.z()};
}

TriangleSurface translated(TriangleSurface s, const Eigen::Vector3d& shift) {
  for (auto& p : s.points)
    for (int a = 0; a < 3; ++a) p[a] += shift[a];
  return s;
}

struct SurfaceInside::Impl {
  explicit Impl(const TriangleSurface& s) : mesh(to_mesh(s)), side(mesh) {}
  Mesh mesh;
  CGAL::Side_of_triangle_mesh<Mesh, K> side;
};

SurfaceInside::SurfaceInside(const TriangleSurface& s) : impl_(std::make_unique<Impl>(s)) {}
SurfaceInside::~SurfaceInside() = default;

bool SurfaceInside::operator()(const Eigen::Vector3d& p) const {
  return impl_->side(K::Point_3(p[0], p[1], p[2])) == CGAL::ON_BOUNDED_SIDE;
}

}  // namespace sim
