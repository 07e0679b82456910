#include "sim/geometry/lattice.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

#include "sim/geometry/shapes.hpp"

namespace sim {
namespace {

constexpr double two_pi = 2.0 * std::numbers::pi;

// A regular lattice in the body frame: spacing per axis, offset (in spacings) per axis, and a shift
// of odd rows along x (in x spacings) for the triangular lattice.
struct Grid {
  Eigen::Vector3d step;
  Eigen::Vector3d phase = Eigen::Vector3d::Zero();
  double odd_row_shift = 0.0;
};

// Offset that centres round(length/step) cells on a side: 1/2 for an even count, 0 for odd.
double centred_phase(double length, double step) {
  const long n = std::lround(length / step);
  return n % 2 == 0 ? 0.5 : 0.0;
}

Grid make_grid(const Shape& shape, const std::string& lattice, int dimension, double dx) {
  Grid g;
  if (lattice == "hexagonal") {
    const double a = dx * std::sqrt(2.0 / std::sqrt(3.0));  // a * (a sqrt3/2) = dx^2
    g.step = {a, a * std::sqrt(3.0) / 2.0, 0.0};
    g.odd_row_shift = 0.5;
  } else {
    g.step = Eigen::Vector3d::Constant(dx);
  }
  if (dimension == 2) g.step[2] = 0.0;
  for (int d = 0; d < dimension; ++d) g.phase[d] = centred_phase(2.0 * shape.half_extent()[d], g.step[d]);
  return g;
}

std::vector<Eigen::Vector3d> fill_grid(const Shape& shape, const Grid& g, int dimension) {
  std::array<long, 3> n{0, 0, 0};
  for (int d = 0; d < dimension; ++d)
    n[d] = static_cast<long>(std::ceil(shape.half_extent()[d] / g.step[d])) + 1;
  std::vector<Eigen::Vector3d> out;
  for (long k = -n[2]; k <= n[2]; ++k)
    for (long j = -n[1]; j <= n[1]; ++j) {
      const double shift = (j % 2 != 0) ? g.odd_row_shift : 0.0;
      for (long i = -n[0] - 1; i <= n[0]; ++i) {
        const Eigen::Vector3d q =
            shape.box_centre() + Eigen::Vector3d((i + g.phase[0] + shift) * g.step[0],
                                                 (j + g.phase[1]) * g.step[1], (k + g.phase[2]) * g.step[2]);
        if (shape.contains_local(q)) out.push_back(shape.to_world(q));
      }
    }
  return out;
}

// One ring of particles of radius r whose cells span a radial width d; staggered on odd rings so
// particles do not line up along a radius.
void add_ring(const Eigen::Vector3d& c, double r, double d, double dx, int index,
              std::vector<Eigen::Vector3d>& out) {
  const long count = std::max(1L, std::lround(two_pi * r * d / (dx * dx)));
  const double offset = (index % 2 != 0) ? 0.5 : 0.0;
  for (long j = 0; j < count; ++j) {
    const double t = two_pi * (j + offset) / count;
    out.emplace_back(c[0] + r * std::cos(t), c[1] + r * std::sin(t), 0.0);
  }
}

std::vector<Eigen::Vector3d> fill_rings(const BodyConfig& body, double dx) {
  const Eigen::Vector3d c(body.center[0], body.center[1], 0.0);
  std::vector<Eigen::Vector3d> out;
  if (body.shape == "disc") {
    // Centre cell of radius d/2, then rings at k d: the last cell edge is at (K + 1/2) d = R.
    const long rings = std::max(0L, std::lround(body.radius / dx - 0.5));
    out.push_back(c);
    const double d = body.radius / (rings + 0.5);
    for (long k = 1; k <= rings; ++k) add_ring(c, k * d, d, dx, static_cast<int>(k), out);
  } else {
    const double width = body.outer_radius - body.inner_radius;
    const long rings = std::lround(width / dx);
    if (rings <= 0) return out;
    const double d = width / rings;
    for (long k = 0; k < rings; ++k)
      add_ring(c, body.inner_radius + (k + 0.5) * d, d, dx, static_cast<int>(k), out);
  }
  return out;
}

}  // namespace

std::vector<std::string> allowed_lattices(const std::string& shape, int dimension) {
  if (dimension == 3 && (shape == "sphere" || shape == "box" || shape == "mesh")) return {"cubic"};
  if (dimension != 2) return {};
  if (shape == "disc" || shape == "annulus") return {"square", "hexagonal", "rings"};
  if (shape == "rectangle" || shape == "polygon") return {"square", "hexagonal"};
  return {};
}

std::vector<Eigen::Vector3d> fill_body(const BodyConfig& body, int dimension, double dx) {
  if (!(dx > 0.0)) throw std::invalid_argument("fill_body: spacing must be positive");
  const Shape shape(body, dimension);  // throws for an unknown shape
  const auto allowed = allowed_lattices(body.shape, dimension);
  if (std::find(allowed.begin(), allowed.end(), body.lattice) == allowed.end())
    throw std::invalid_argument("fill_body: lattice \"" + body.lattice + "\" not available for shape \"" +
                                body.shape + "\"");
  if (body.lattice == "rings") return fill_rings(body, dx);
  return fill_grid(shape, make_grid(shape, body.lattice, dimension, dx), dimension);
}

}  // namespace sim
