#include "sim/geometry/outlines.hpp"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/convex_hull_2.h>
#include <fmt/format.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <fstream>
#include <numbers>

#include "sim/geometry/seeded_draw.hpp"

namespace sim {
namespace {

using K = CGAL::Exact_predicates_inexact_constructions_kernel;
constexpr double two_pi = 2.0 * std::numbers::pi;
/// Each hull edge of a rough rock is split into this many parts; the inner points are jittered.
constexpr int kRockEdgeSplits = 4;

Polygon2 shifted_to_centroid(Polygon2 v, const std::array<double, 2>& center) {
  const auto c = polygon_centroid(v);
  for (auto& p : v) p = {p[0] - c[0] + center[0], p[1] - c[1] + center[1]};
  return v;
}

// One line of a vertex file: nothing (blank or comment), a vertex, or the reason it is neither.
struct VertexLine {
  bool blank = true;
  std::array<double, 2> xy{};
  std::string error;
};

VertexLine parse_vertex_line(std::string line) {
  if (const auto hash = line.find('#'); hash != std::string::npos) line.erase(hash);
  for (char& ch : line)
    if (ch == ',' || ch == '\t' || ch == '\r') ch = ' ';
  VertexLine out;
  const char* at = line.data();
  const char* end = at + line.size();
  int count = 0;
  while (true) {
    while (at < end && *at == ' ') ++at;
    if (at == end) break;
    double v = 0.0;
    const auto [next, ec] = std::from_chars(at, end, v);
    if (ec != std::errc() || (next < end && *next != ' ')) {
      out.error = fmt::format("\"{}\" is not a number", std::string(at, std::find(at, end, ' ')));
      return out;
    }
    if (!std::isfinite(v)) out.error = "coordinates must be finite";
    if (count < 2) out.xy[count] = v;
    ++count;
    at = next;
  }
  out.blank = count == 0;
  if (!out.blank && count != 2) out.error = fmt::format("expected two numbers \"x y\", found {}", count);
  return out;
}

}  // namespace

double regular_polygon_circumradius(int sides, double area) {
  return std::sqrt(2.0 * area / (sides * std::sin(two_pi / sides)));
}

Polygon2 regular_polygon(int sides, double circumradius, const std::array<double, 2>& center) {
  if (sides < 3) throw std::invalid_argument("a regular polygon needs at least 3 sides");
  Polygon2 v;
  for (int k = 0; k < sides; ++k) {
    const double t = 0.5 * std::numbers::pi + two_pi * k / sides;  // first vertex along +y
    v.push_back({center[0] + circumradius * std::cos(t), center[1] + circumradius * std::sin(t)});
  }
  return v;
}

Polygon2 rock_outline(const RockOutline& rock, const std::array<double, 2>& center) {
  if (rock.points < 3) throw std::invalid_argument("a rock needs at least 3 points");
  if (!(rock.roughness >= 0.0 && rock.roughness < 1.0))
    throw std::invalid_argument("roughness must lie in [0, 1)");
  if (!(rock.radius > 0.0)) throw std::invalid_argument("radius must be > 0");
  std::mt19937_64 rng(rock.seed);
  std::vector<K::Point_2> in, hull;
  for (int i = 0; i < rock.points; ++i) {
    const double r = rock.radius * std::sqrt(unit_draw(rng)), t = two_pi * unit_draw(rng);
    in.emplace_back(r * std::cos(t), r * std::sin(t));
  }
  CGAL::convex_hull_2(in.begin(), in.end(), std::back_inserter(hull));  // counter-clockwise
  if (hull.size() < 3) throw std::invalid_argument("the random points are collinear; try another seed");
  Polygon2 base;
  for (const auto& p : hull) base.push_back({p.x(), p.y()});
  const auto c = polygon_centroid(base);
  Polygon2 v;
  for (std::size_t i = 0; i < base.size(); ++i) {
    const auto& a = base[i];
    const auto& b = base[(i + 1) % base.size()];
    v.push_back(a);
    if (rock.roughness == 0.0) continue;
    // Radial moves about the centroid of a convex outline keep the angular order: still simple.
    for (int k = 1; k < kRockEdgeSplits; ++k) {
      const double s = static_cast<double>(k) / kRockEdgeSplits;
      const double f = 1.0 + rock.roughness * (unit_draw(rng) - 0.5);
      const double x = a[0] + s * (b[0] - a[0]) - c[0], y = a[1] + s * (b[1] - a[1]) - c[1];
      v.push_back({c[0] + f * x, c[1] + f * y});
    }
  }
  if (!polygon_is_simple(v) || !(polygon_signed_area(v) > 0.0))
    throw std::invalid_argument("the roughened outline is not simple; lower roughness or change seed");
  return shifted_to_centroid(std::move(v), center);
}

Polygon2 read_vertex_file(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw OutlineFileError(path + ": cannot open the vertex file");
  Polygon2 v;
  std::string line;
  for (int number = 1; std::getline(in, line); ++number) {
    const VertexLine parsed = parse_vertex_line(line);
    if (!parsed.error.empty()) throw OutlineFileError(fmt::format("{}:{}: {}", path, number, parsed.error));
    if (!parsed.blank) v.push_back(parsed.xy);
  }
  if (in.bad()) throw OutlineFileError(path + ": read error");
  return v;
}

}  // namespace sim
