// TOML -> Scene. Layout: typed readers (Section), one converter per TOML section, cross-section
// checks, spacing resolution, output-directory probe, then the --set override machinery. Every
// failure is a SceneError naming the dotted key (the same spelling --set uses).
#include "sim/scene/scene_toml.hpp"

#include <fmt/format.h>
#include <toml++/toml.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <optional>
#include <sstream>

#include "sim/geometry/lattice.hpp"
#include "sim/geometry/mesh_shape.hpp"
#include "sim/geometry/outlines.hpp"
#include "sim/geometry/shapes.hpp"
#include "sim/scene/plausibility.hpp"

namespace sim {
namespace {

using Names = std::vector<std::string>;

/// A body this much larger than the spacing would exhaust memory; almost always a typo in spacing.
/// The fuzz build (fuzz/CMakeLists.txt) lowers it so that every input is checked in milliseconds.
#ifndef SPHFRAC_MAX_PARTICLES
#define SPHFRAC_MAX_PARTICLES 2e8
#endif
constexpr double kMaxParticlesPerBody = SPHFRAC_MAX_PARTICLES;
/// target_count is met when the count is within this fraction of it.
constexpr double kTargetCountTolerance = 0.01;
/// More frames than this (time.end / output.every) would fill any disk; almost always a typo in every.
constexpr double kMaxFrames = 1e6;
/// h / dx beyond this gives every particle thousands of neighbours (~pi (2 f)^2 in 2D, ~4/3 pi (2 f)^3
/// in 3D) and exhausts memory; SPH uses 1.2-2.
constexpr double kMaxSmoothingFactor = 10.0;
/// A polygon body with more vertices than this is generated data gone wrong (the simplicity check is
/// quadratic in the count).
constexpr std::size_t kMaxPolygonVertices = 10000;
/// Random points for a rock or a convex polyhedron: more is generated data gone wrong.
constexpr long long kMaxShapePoints = 100000;
/// A scene file is a short text; anything this large is the wrong file.
constexpr std::uintmax_t kMaxSceneBytes = 16u << 20;

std::string join(const std::string& path, std::string_view key) {
  return path.empty() ? std::string(key) : path + "." + std::string(key);
}

std::string list(const Names& names) {
  std::string out;
  for (const auto& n : names) out += (out.empty() ? "" : ", ") + n;
  return out;
}

bool contains(const Names& names, const std::string& n) {
  return std::find(names.begin(), names.end(), n) != names.end();
}

std::string type_name(const toml::node& n) {
  switch (n.type()) {
    case toml::node_type::table:
      return "table";
    case toml::node_type::array:
      return "array";
    case toml::node_type::string:
      return "string";
    case toml::node_type::integer:
      return "integer";
    case toml::node_type::floating_point:
      return "float";
    case toml::node_type::boolean:
      return "boolean";
    default:
      return "date/time";
  }
}

// The node as TOML text, on one line and short enough for an error message.
std::string text(const toml::node& n) {
  std::ostringstream os;
  n.visit([&](const auto& x) { os << x; });
  std::string s = os.str();
  std::replace(s.begin(), s.end(), '\n', ' ');
  return s.size() > 120 ? s.substr(0, 117) + "..." : s;
}

std::string num(double v) { return fmt::format("{}", v); }

struct Ctx {
  std::string file;
  int dim = 2;
  [[noreturn]] void fail(const std::string& key, const std::string& value, const std::string& reason) const {
    throw SceneError(file, key, value, reason);
  }
};

// ---------------------------------------------------------------------------------------------
// Typed readers on one TOML table. Each read names the full dotted key in its error.

double to_number(const Ctx& c, const toml::node& n, const std::string& key) {
  double v = 0.0;
  if (auto i = n.value_exact<int64_t>())
    v = static_cast<double>(*i);
  else if (auto f = n.value_exact<double>())
    v = *f;
  else
    c.fail(key, text(n), "expected a number, got " + type_name(n));
  if (!std::isfinite(v)) c.fail(key, text(n), "must be a finite number");
  return v;
}

// A 2D/3D vector: in 2D two numbers (padded with z = 0) or three with z = 0; in 3D exactly three.
std::array<double, 3> to_vector(const Ctx& c, const toml::node& n, const std::string& key) {
  const auto* a = n.as_array();
  const std::string want = c.dim == 2 ? "2 numbers (or 3 with z = 0) in 2D" : "3 numbers in 3D";
  if (!a) c.fail(key, text(n), "expected an array of " + want + ", got " + type_name(n));
  if (a->size() != 3 && !(c.dim == 2 && a->size() == 2))
    c.fail(key, text(n), fmt::format("expected {}, got {} elements", want, a->size()));
  std::array<double, 3> v{};
  for (std::size_t i = 0; i < a->size(); ++i) v[i] = to_number(c, *a->get(i), key);
  if (c.dim == 2 && v[2] != 0.0) c.fail(key, text(n), "z component must be 0 in 2D");
  return v;
}

class Section {
 public:
  Section(const Ctx& c, const toml::table& t, std::string path) : c_(c), t_(t), path_(std::move(path)) {}

  const Ctx& ctx() const { return c_; }
  const std::string& path() const { return path_; }
  std::string key(std::string_view k) const { return join(path_, k); }
  const toml::node* node(std::string_view k) const { return t_.get(k); }
  bool has(std::string_view k) const { return node(k) != nullptr; }

  [[noreturn]] void fail(std::string_view k, const std::string& reason) const {
    c_.fail(key(k), has(k) ? text(*node(k)) : "", reason);
  }
  [[noreturn]] void missing(std::string_view k, const std::string& hint = "") const {
    c_.fail(key(k), "", "missing required key" + (hint.empty() ? "" : "; " + hint));
  }

  // Unknown keys: `allowed` here; `elsewhere` are valid only in another variant (e.g. another shape).
  void allow(const Names& allowed, const Names& elsewhere = {}, const std::string& why = "") const {
    for (const auto& [k, v] : t_) {
      const std::string name(k.str());
      if (contains(allowed, name)) continue;
      const std::string reason = contains(elsewhere, name) ? why : "unknown key";
      c_.fail(key(name), text(v), reason + "; allowed keys: " + list(allowed));
    }
  }

  std::optional<double> number(std::string_view k) const {
    if (const auto* n = node(k)) return to_number(c_, *n, key(k));
    return std::nullopt;
  }
  double number(std::string_view k, double def) const { return number(k).value_or(def); }
  double required(std::string_view k) const {
    if (auto v = number(k)) return *v;
    missing(k);
  }
  double positive(std::string_view k, std::optional<double> def = std::nullopt) const {
    const std::optional<double> v = has(k) ? number(k) : def;
    if (!v) missing(k);
    if (!(*v > 0.0)) fail(k, "must be > 0");
    return *v;
  }
  double non_negative(std::string_view k, double def) const {
    const double v = number(k, def);
    if (v < 0.0) fail(k, "must be >= 0");
    return v;
  }

  std::optional<long long> integer(std::string_view k) const {
    const auto* n = node(k);
    if (!n) return std::nullopt;
    if (auto i = n->value_exact<int64_t>()) return *i;
    // Accept integral floats so that --set target_count=1e5 works.
    if (auto f = n->value_exact<double>();
        f && std::isfinite(*f) && std::trunc(*f) == *f && std::abs(*f) < 9e18)
      return static_cast<long long>(*f);
    fail(k, "expected an integer, got " + type_name(*n));
  }
  std::optional<bool> boolean(std::string_view k) const {
    const auto* n = node(k);
    if (!n) return std::nullopt;
    if (auto b = n->value_exact<bool>()) return *b;
    fail(k, "expected true or false, got " + type_name(*n));
  }
  std::optional<std::string> string(std::string_view k) const {
    const auto* n = node(k);
    if (!n) return std::nullopt;
    if (auto s = n->value_exact<std::string>()) return *s;
    fail(k, "expected a string, got " + type_name(*n));
  }
  std::string choice(std::string_view k, const std::string& def, const Names& allowed) const {
    const std::string v = string(k).value_or(def);
    if (!contains(allowed, v)) fail(k, "must be one of: " + list(allowed));
    return v;
  }
  std::optional<std::array<double, 3>> vector(std::string_view k) const {
    if (const auto* n = node(k)) return to_vector(c_, *n, key(k));
    return std::nullopt;
  }
  const toml::array& array(std::string_view k) const {
    const auto* n = node(k);
    if (!n->is_array()) fail(k, "expected an array, got " + type_name(*n));
    return *n->as_array();
  }
  std::vector<double> numbers(std::string_view k) const {
    std::vector<double> out;
    if (has(k))
      for (const auto& e : array(k)) out.push_back(to_number(c_, e, key(k)));
    return out;
  }
  Names strings(std::string_view k) const {
    Names out;
    if (!has(k)) return out;
    for (const auto& e : array(k)) {
      if (!e.is_string()) fail(k, "expected an array of strings, found " + type_name(e) + " " + text(e));
      out.push_back(*e.value<std::string>());
    }
    return out;
  }
  std::optional<Section> table(std::string_view k) const {
    const auto* n = node(k);
    if (!n) return std::nullopt;
    if (!n->is_table()) fail(k, "expected a table, got " + type_name(*n));
    return Section(c_, *n->as_table(), key(k));
  }

 private:
  const Ctx& c_;
  const toml::table& t_;
  std::string path_;
};

// Every listed name is in `known` and appears once.
void check_names(const Section& s, std::string_view k, const Names& names, const Names& known,
                 const std::string& what) {
  for (std::size_t i = 0; i < names.size(); ++i) {
    if (!contains(known, names[i]))
      s.ctx().fail(s.key(k), "\"" + names[i] + "\"", "unknown " + what + "; known: " + list(known));
    if (std::find(names.begin(), names.begin() + i, names[i]) != names.begin() + i)
      s.ctx().fail(s.key(k), "\"" + names[i] + "\"", what + " listed twice");
  }
}

// ---------------------------------------------------------------------------------------------
// One converter per section.

FlawConfig read_flaws(const Section& s) {
  s.allow({"k", "m", "k_unit", "mode", "volume_rule_2d", "depth"});
  FlawConfig f;
  f.k = s.positive("k");
  f.m = s.positive("m");
  f.k_unit = s.choice("k_unit", f.k_unit, {"m^-3", "cm^-3"});
  f.mode = s.choice("mode", f.mode, {"threshold", "weibull"});
  f.volume_rule_2d = s.choice("volume_rule_2d", f.volume_rule_2d, {"dx^3", "dx^2*depth"});
  f.depth = s.positive("depth", f.depth);
  return f;
}

MaterialConfig read_material(const Section& s, const std::string& name) {
  s.allow({"density", "bulk_modulus", "shear_modulus", "eos", "murnaghan_n", "flaws"});
  MaterialConfig m;
  m.name = name;
  m.density = s.positive("density");
  m.bulk_modulus = s.positive("bulk_modulus");
  const double K = m.bulk_modulus, G = s.required("shear_modulus");
  const double nu = (3 * K - 2 * G) / (2 * (3 * K + G));
  if (!(G > 0.0))
    s.fail("shear_modulus", fmt::format("must be > 0 (it gives Poisson ratio nu = {:.4g})", nu));
  // Also catches ratios that round to the limit when K and G differ by many orders of magnitude.
  if (!(nu > -1.0 && nu < 0.5))
    s.ctx().fail(s.path(), fmt::format("nu = {}", nu),
                 "Poisson ratio nu = (3K - 2G) / (2(3K + G)) must lie in (-1, 0.5); check bulk_modulus "
                 "and shear_modulus");
  m.shear_modulus = G;
  m.eos = s.choice("eos", m.eos, {"linear", "murnaghan"});
  m.murnaghan_n = s.positive("murnaghan_n", m.murnaghan_n);
  if (auto f = s.table("flaws")) m.flaws = read_flaws(*f);
  return m;
}

std::vector<MaterialConfig> read_materials(const Section& top) {
  auto mats = top.table("materials");
  if (!mats) top.missing("materials", "define at least one [materials.<name>] table");
  std::vector<MaterialConfig> out;
  // Iterate the raw table for the names; each entry must itself be a table.
  const toml::table& t = *top.node("materials")->as_table();
  for (const auto& [k, v] : t) {
    const std::string name(k.str());
    auto m = mats->table(name);
    out.push_back(read_material(*m, name));
  }
  if (out.empty()) top.fail("materials", "no materials defined; add a [materials.<name>] table");
  return out;
}

BoxRegion read_clamp_box(const Section& s) {
  s.allow({"min", "max"});
  BoxRegion r;
  if (!s.has("min")) s.missing("min");
  if (!s.has("max")) s.missing("max");
  r.min = *s.vector("min");
  r.max = *s.vector("max");
  for (int d = 0; d < s.ctx().dim; ++d)
    if (!(r.max[d] > r.min[d])) s.fail("max", "must exceed min on every axis");
  return r;
}

// The checks every polygon body passes, whatever made its vertices; `key` names their source.
void check_polygon(const Section& s, std::string_view key, const Polygon2& v) {
  if (v.size() < 3) s.fail(key, fmt::format("a polygon needs at least 3 vertices, got {}", v.size()));
  if (v.size() > kMaxPolygonVertices)
    s.fail(key, fmt::format("{} vertices is more than the {} a polygon body may have", v.size(),
                            kMaxPolygonVertices));
  if (!polygon_is_simple(v))
    s.fail(key, "polygon is self-intersecting or has a repeated vertex (do not repeat the first vertex)");
  const double area = polygon_signed_area(v);
  if (area < 0.0) s.fail(key, "vertices run clockwise; list them counter-clockwise");
  if (!(area > 0.0)) s.fail(key, "polygon has zero area");
}

Polygon2 read_vertices(const Section& s) {
  Polygon2 v;
  for (const auto& e : s.array("vertices")) {
    const auto* p = e.as_array();
    if (!p || p->size() != 2) s.fail("vertices", "each vertex must be [x, y]; found " + text(e));
    v.push_back({to_number(s.ctx(), *p->get(0), s.key("vertices")),
                 to_number(s.ctx(), *p->get(1), s.key("vertices"))});
  }
  check_polygon(s, "vertices", v);
  return v;
}

// A file a scene names is found relative to the scene file's folder (absolute paths as they are).
std::string beside_scene(const Ctx& c, const std::string& path) {
  namespace fs = std::filesystem;
  const fs::path p(path);
  return p.is_absolute() ? path : (fs::path(c.file).parent_path() / p).lexically_normal().string();
}

// A string key naming a file; returns the path as opened.
std::string file_key(const Section& s, std::string_view k) {
  const std::string path = s.string(k).value_or("");
  if (!s.has(k)) s.missing(k);
  if (path.empty()) s.fail(k, "must name a file");
  return beside_scene(s.ctx(), path);
}

void read_polygon(const Section& s, BodyConfig& b) {
  if (s.has("vertices") && s.has("vertices_file"))
    s.fail("vertices_file", "give vertices or vertices_file, not both");
  if (!s.has("vertices") && !s.has("vertices_file"))
    s.missing("vertices", "give vertices = [[x, y], ...] or vertices_file = \"path\"");
  if (s.has("vertices")) {
    b.vertices = read_vertices(s);
    return;
  }
  b.shape_file = file_key(s, "vertices_file");
  try {
    b.vertices = read_vertex_file(b.shape_file);
  } catch (const OutlineFileError& e) {
    s.fail("vertices_file", e.what());
  }
  check_polygon(s, "vertices_file", b.vertices);
}

long long integer_in(const Section& s, std::string_view k, long long def, long long lo, long long hi) {
  const long long v = s.integer(k).value_or(def);
  if (v < lo || v > hi) s.fail(k, fmt::format("must be an integer in [{}, {}]", lo, hi));
  return v;
}

std::array<double, 2> centre_2d(const BodyConfig& b) { return {b.center[0], b.center[1]}; }

void read_regular_polygon(const Section& s, BodyConfig& b) {
  if (!s.has("sides")) s.missing("sides", "an integer >= 3");
  const auto sides =
      static_cast<int>(integer_in(s, "sides", 0, 3, static_cast<long long>(kMaxPolygonVertices)));
  // area wins over radius, so a study can turn a disc scene (which keeps its radius) into polygons
  // of a given area with --set alone.
  if (!s.has("area") && !s.has("radius")) s.missing("area", "give area (m^2) or radius (circumradius, m)");
  const double r =
      s.has("area") ? regular_polygon_circumradius(sides, s.positive("area")) : s.positive("radius");
  b.vertices = regular_polygon(sides, r, centre_2d(b));
  check_polygon(s, "sides", b.vertices);
}

void read_rock(const Section& s, BodyConfig& b) {
  RockOutline rock;
  rock.seed = static_cast<std::uint64_t>(integer_in(s, "seed", 1, 0, std::numeric_limits<long long>::max()));
  rock.points = static_cast<int>(integer_in(s, "points", rock.points, 3, kMaxShapePoints));
  rock.roughness = s.number("roughness", rock.roughness);
  if (!(rock.roughness >= 0.0 && rock.roughness < 1.0)) s.fail("roughness", "must lie in [0, 1)");
  rock.radius = s.positive("radius");
  try {
    b.vertices = rock_outline(rock, centre_2d(b));
  } catch (const std::invalid_argument& e) {
    s.fail("seed", e.what());
  }
  check_polygon(s, "seed", b.vertices);
}

// A surface is placed with its volume centroid at `center` when given, else left where it is.
void place_surface(const Section& s, BodyConfig& b, TriangleSurface surface) {
  const Eigen::Vector3d c = surface_centroid(surface);
  if (s.has("center"))
    surface = translated(std::move(surface), Eigen::Vector3d(b.center[0], b.center[1], b.center[2]) - c);
  else
    b.center = {c[0], c[1], c[2]};
  b.surface = std::move(surface);
}

void read_convex_polyhedron(const Section& s, BodyConfig& b) {
  const auto seed =
      static_cast<std::uint64_t>(integer_in(s, "seed", 1, 0, std::numeric_limits<long long>::max()));
  const auto points = static_cast<int>(integer_in(s, "points", 24, 4, kMaxShapePoints));
  const double radius = s.positive("radius");
  try {
    place_surface(s, b, random_convex_polyhedron(seed, points, radius));
  } catch (const MeshError& e) {
    s.fail("seed", e.what());
  }
}

void read_mesh(const Section& s, BodyConfig& b) {
  b.shape_file = file_key(s, "mesh_file");
  const double scale = s.positive("scale", 1.0);
  try {
    place_surface(s, b, read_surface_file(b.shape_file, scale));
  } catch (const MeshError& e) {
    s.fail("mesh_file", e.what());
  }
}

// Shape-specific keys, so that e.g. `radius` on a rectangle is reported rather than ignored.
Names shape_keys(const std::string& shape) {
  if (shape == "disc" || shape == "sphere") return {"center", "radius"};
  if (shape == "annulus") return {"center", "inner_radius", "outer_radius"};
  if (shape == "rectangle" || shape == "box") return {"center", "size", "rotation_deg"};
  if (shape == "polygon") return {"vertices", "vertices_file", "rotation_deg"};
  if (shape == "regular_polygon") return {"center", "sides", "area", "radius", "rotation_deg"};
  if (shape == "rock") return {"center", "seed", "points", "roughness", "radius", "rotation_deg"};
  if (shape == "convex_polyhedron") return {"center", "seed", "points", "radius"};
  if (shape == "mesh") return {"center", "mesh_file", "scale"};
  return {};
}

void read_shape(const Section& s, BodyConfig& b) {
  const int dim = s.ctx().dim;
  b.center = s.vector("center").value_or(b.center);
  if (b.shape == "disc" || b.shape == "sphere") {
    b.radius = s.positive("radius");
  } else if (b.shape == "annulus") {
    b.inner_radius = s.positive("inner_radius");
    b.outer_radius = s.positive("outer_radius");
    if (b.inner_radius >= b.outer_radius)
      s.fail("inner_radius", "must be smaller than outer_radius = " + num(b.outer_radius));
  } else if (b.shape == "rectangle" || b.shape == "box") {
    if (!s.has("size")) s.missing("size");
    b.size = *s.vector("size");
    for (int d = 0; d < dim; ++d)
      if (!(b.size[d] > 0.0)) s.fail("size", "every side must be > 0");
  } else if (b.shape == "polygon") {
    read_polygon(s, b);
  } else if (b.shape == "regular_polygon") {
    read_regular_polygon(s, b);
  } else if (b.shape == "rock") {
    read_rock(s, b);
  } else if (b.shape == "convex_polyhedron") {
    read_convex_polyhedron(s, b);
  } else if (b.shape == "mesh") {
    read_mesh(s, b);
  }
  b.rotation_deg = s.number("rotation_deg", b.rotation_deg);
  // Generated outlines and surfaces are built shapes from here on.
  if (b.shape == "regular_polygon" || b.shape == "rock") b.shape = "polygon";
  if (b.shape == "convex_polyhedron") b.shape = "mesh";
}

// The body centre an affine velocity field turns about by default: a polygon's area centroid.
std::array<double, 3> default_velocity_origin(const BodyConfig& b) {
  if (b.shape != "polygon") return b.center;
  const auto c = polygon_centroid(b.vertices);
  return {c[0], c[1], 0.0};
}

// initial_velocity_gradient: a dim x dim array of numbers, G[i][j] = dv_i/dx_j (1/s).
void read_affine_velocity(const Section& s, BodyConfig& b) {
  const int dim = s.ctx().dim;
  b.velocity_origin = s.vector("velocity_origin").value_or(default_velocity_origin(b));
  if (!s.has("initial_velocity_gradient")) {
    if (s.has("velocity_origin")) s.fail("velocity_origin", "needs initial_velocity_gradient");
    return;
  }
  const std::string want = fmt::format("expected {0} rows of {0} numbers, [[dvx/dx, dvx/dy{1}], ...] in 1/s",
                                       dim, dim == 3 ? ", dvx/dz" : "");
  const auto& rows = s.array("initial_velocity_gradient");
  if (rows.size() != static_cast<std::size_t>(dim)) s.fail("initial_velocity_gradient", want);
  for (int i = 0; i < dim; ++i) {
    const auto* row = rows.get(i)->as_array();
    if (!row || row->size() != static_cast<std::size_t>(dim)) s.fail("initial_velocity_gradient", want);
    for (int j = 0; j < dim; ++j)
      b.initial_velocity_gradient[i][j] =
          to_number(s.ctx(), *row->get(j), s.key("initial_velocity_gradient"));
  }
}

BodyConfig read_body(const Section& s, std::size_t index) {
  const int dim = s.ctx().dim;
  BodyConfig b;
  const Names& shapes = known_shapes(dim);
  b.shape = s.string("shape").value_or("");
  if (!s.has("shape")) s.missing("shape", "one of: " + list(shapes));
  if (!contains(shapes, b.shape))
    s.fail("shape", fmt::format("unknown shape in {}D; allowed: {}", dim, list(shapes)));

  Names allowed{"name",
                "material",
                "shape",
                "lattice",
                "velocity",
                "angular_velocity",
                "initial_velocity_gradient",
                "velocity_origin",
                "clamp_all",
                "clamp",
                "initial_damage"};
  for (const auto& k : shape_keys(b.shape)) allowed.push_back(k);
  s.allow(allowed,
          {"center", "radius", "inner_radius", "outer_radius", "size", "rotation_deg", "vertices",
           "vertices_file", "sides", "area", "seed", "points", "roughness", "mesh_file", "scale"},
          "not used by shape \"" + b.shape + "\"");

  b.name = s.string("name").value_or(fmt::format("body{}", index));
  b.material = s.string("material").value_or("");
  if (!s.has("material")) s.missing("material");
  const std::string given_shape = b.shape;  // read_shape may store it as "polygon" or "mesh"
  read_shape(s, b);
  const Names lattices = allowed_lattices(b.shape, dim);
  b.lattice = s.string("lattice").value_or(dim == 3 ? "cubic" : b.lattice);
  if (!contains(lattices, b.lattice))
    s.fail("lattice", fmt::format("not available for shape \"{}\" in {}D; allowed: {}", given_shape, dim,
                                  list(lattices)));
  b.velocity = s.vector("velocity").value_or(b.velocity);
  b.angular_velocity = s.number("angular_velocity", b.angular_velocity);
  read_affine_velocity(s, b);
  b.clamp_all = s.boolean("clamp_all").value_or(b.clamp_all);
  b.initial_damage = s.number("initial_damage", b.initial_damage);
  if (!(b.initial_damage >= 0.0 && b.initial_damage <= 1.0)) s.fail("initial_damage", "must lie in [0, 1]");
  if (s.has("clamp")) {
    const auto& boxes = s.array("clamp");
    for (std::size_t i = 0; i < boxes.size(); ++i) {
      const std::string k = fmt::format("clamp.{}", i);
      if (!boxes.get(i)->is_table())
        s.ctx().fail(s.key(k), text(*boxes.get(i)), "expected a table {min, max}");
      b.clamp.push_back(read_clamp_box(Section(s.ctx(), *boxes.get(i)->as_table(), s.key(k))));
    }
  }
  return b;
}

std::vector<BodyConfig> read_bodies(const Section& top) {
  if (!top.has("bodies")) top.missing("bodies", "add at least one [[bodies]] table");
  const auto& arr = top.array("bodies");
  if (arr.empty()) top.fail("bodies", "empty bodies list; add at least one [[bodies]] table");
  std::vector<BodyConfig> out;
  for (std::size_t i = 0; i < arr.size(); ++i) {
    const std::string key = fmt::format("bodies.{}", i);
    if (!arr.get(i)->is_table()) top.ctx().fail(key, text(*arr.get(i)), "expected a table [[bodies]]");
    out.push_back(read_body(Section(top.ctx(), *arr.get(i)->as_table(), key), i));
    for (std::size_t j = 0; j < i; ++j)
      if (out[j].name == out[i].name) top.ctx().fail(key + ".name", out[i].name, "body name used twice");
  }
  return out;
}

ElasticityConfig read_elasticity(const Section& s) {
  s.allow({"velocity_gradient"});
  ElasticityConfig e;
  e.velocity_gradient = s.choice("velocity_gradient", e.velocity_gradient, {"corrected", "standard"});
  return e;
}

ArtificialViscosityConfig read_viscosity(const Section& s) {
  s.allow({"alpha", "beta", "eta"});
  ArtificialViscosityConfig v;
  v.alpha = s.non_negative("alpha", v.alpha);
  v.beta = s.non_negative("beta", v.beta);
  v.eta = s.positive("eta", v.eta);
  return v;
}

ArtificialStressConfig read_artificial_stress(const Section& s) {
  s.allow({"epsilon", "n"});
  ArtificialStressConfig a;
  a.epsilon = s.non_negative("epsilon", a.epsilon);
  a.n = s.positive("n", a.n);
  return a;
}

DamageConfig read_damage(const Section& s) {
  s.allow({"crack_speed_factor", "strain_measure", "growth_law", "policy", "max_increment"});
  DamageConfig d;
  d.crack_speed_factor = s.positive("crack_speed_factor", d.crack_speed_factor);
  d.strain_measure = s.choice("strain_measure", d.strain_measure, {"melosh", "young"});
  d.growth_law = s.choice("growth_law", d.growth_law, {"grady_kipp", "benz_asphaug"});
  d.policy = s.choice("policy", d.policy, {"principal_tensile", "isotropic", "deviatoric_and_tension"});
  d.max_increment = s.positive("max_increment", d.max_increment);
  return d;
}

PlateConfig read_plate(const Section& s) {
  s.allow({"point", "normal", "stiffness_factor", "friction"});
  PlateConfig p;
  p.enabled = true;  // the section's presence turns the plate on
  p.point = s.vector("point").value_or(p.point);
  p.normal = s.vector("normal").value_or(p.normal);
  const double len =
      std::sqrt(p.normal[0] * p.normal[0] + p.normal[1] * p.normal[1] + p.normal[2] * p.normal[2]);
  if (!(len > 0.0)) s.fail("normal", "must be a non-zero vector");
  for (auto& x : p.normal) x /= len;  // stored as a unit vector
  p.stiffness_factor = s.positive("stiffness_factor", p.stiffness_factor);
  p.friction = s.non_negative("friction", p.friction);
  return p;
}

DomainConfig read_domain(const Section& s) {
  s.allow({"periodic", "min", "max", "escape_margin"});
  const int dim = s.ctx().dim;
  DomainConfig d;
  if (s.has("periodic")) {
    const auto& a = s.array("periodic");
    if (a.size() != 3 && !(dim == 2 && a.size() == 2))
      s.fail("periodic", fmt::format("expected {} booleans", dim == 2 ? "2 (or 3)" : "3"));
    for (std::size_t i = 0; i < a.size(); ++i) {
      auto b = a.get(i)->value_exact<bool>();
      if (!b) s.fail("periodic", "expected booleans, found " + type_name(*a.get(i)));
      d.periodic[i] = *b;
    }
    if (dim == 2 && d.periodic[2]) s.fail("periodic", "z cannot be periodic in 2D");
  }
  if (s.has("min") != s.has("max"))
    s.fail(s.has("min") ? "min" : "max", "give both domain.min and domain.max");
  d.min = s.vector("min").value_or(d.min);
  d.max = s.vector("max").value_or(d.max);
  if (s.has("min"))
    for (int a = 0; a < dim; ++a)
      if (!(d.max[a] > d.min[a])) s.fail("max", "must exceed min on every axis");
  static const char* axis = "xyz";
  for (int a = 0; a < dim; ++a)
    if (d.periodic[a] && !(d.max[a] > d.min[a]))
      s.fail("periodic",
             fmt::format("periodic axis {} needs domain.min and domain.max with max > min", axis[a]));
  d.escape_margin = s.positive("escape_margin", d.escape_margin);
  return d;
}

HealthConfig read_health(const Section& s) {
  s.allow({"dt_floor", "energy_growth", "penetration"});
  HealthConfig h;
  h.dt_floor = s.positive("dt_floor", h.dt_floor);
  if (!(h.dt_floor < 1.0)) s.fail("dt_floor", "must lie in (0, 1): a fraction of the first step's dt");
  h.energy_growth = s.positive("energy_growth", h.energy_growth);
  h.penetration = s.positive("penetration", h.penetration);
  return h;
}

TimeConfig read_time(const Section& top) {
  auto s = top.table("time");
  if (!s) top.missing("time", "a [time] table with at least end");
  s->allow({"end", "cfl", "force_factor", "max_dt"});
  TimeConfig t;
  t.end = s->positive("end");
  t.cfl = s->number("cfl", t.cfl);
  if (!(t.cfl > 0.0 && t.cfl <= 2.0)) s->fail("cfl", "must lie in (0, 2]");
  t.force_factor = s->positive("force_factor", t.force_factor);
  t.max_dt = s->positive("max_dt", t.max_dt);
  return t;
}

OutputConfig read_output(const Section& s, const std::string& default_name, double end) {
  s.allow({"dir", "name", "every", "times", "fields", "timeseries_every"});
  OutputConfig o;
  o.dir = s.string("dir").value_or(o.dir);
  if (o.dir.empty()) s.fail("dir", "must not be empty");
  o.name = s.string("name").value_or(default_name);
  if (o.name.empty()) s.fail("name", "must not be empty");
  o.every = s.non_negative("every", o.every);
  if (o.every > 0.0 && end / o.every > kMaxFrames)
    s.fail("every", fmt::format("gives {:.3g} frames up to time.end = {} s (at most {:g}); check every",
                                end / o.every, end, kMaxFrames));
  o.times = s.numbers("times");
  for (double t : o.times)
    if (t < 0.0) s.fail("times", "frame times must be >= 0");
  if (s.has("fields")) o.fields = s.strings("fields");
  check_names(s, "fields", o.fields, known_output_fields(), "output field");
  const long long every = s.integer("timeseries_every").value_or(o.timeseries_every);
  if (every < 1 || every > 1000000000) s.fail("timeseries_every", "must be an integer >= 1");
  o.timeseries_every = static_cast<int>(every);
  return o;
}

// ---------------------------------------------------------------------------------------------
// Checks across sections, then the work-free parts of setting up: spacing and output directory.

void check_references(const Ctx& c, const Scene& s) {
  Names names;
  for (const auto& m : s.materials) names.push_back(m.name);
  for (std::size_t i = 0; i < s.bodies.size(); ++i) {
    const auto& b = s.bodies[i];
    const int mi = s.material_index(b.material);
    if (mi < 0)
      c.fail(fmt::format("bodies.{}.material", i), b.material, "unknown material; defined: " + list(names));
    if (b.initial_damage > 0.0 && !s.has_term("damage"))
      c.fail(fmt::format("bodies.{}.initial_damage", i), num(b.initial_damage),
             "needs the \"damage\" term in terms (without it damage is not carried)");
    if (s.has_term("damage") && !s.materials[mi].flaws)
      c.fail(fmt::format("materials.{}.flaws", b.material), "",
             fmt::format("missing: the \"damage\" term needs [materials.{}.flaws] (used by body \"{}\")",
                         b.material, b.name));
  }
  if (s.plate.enabled && !s.has_term("plate_contact"))
    c.fail("plate", "", "a [plate] section needs \"plate_contact\" in terms");
  if (!s.plate.enabled && s.has_term("plate_contact"))
    c.fail("terms", "\"plate_contact\"", "the plate_contact term needs a [plate] section");
}

std::size_t count_particles(const BodyConfig& b, int dim, double dx) { return fill_body(b, dim, dx).size(); }

// Solve for the spacing that puts about target_count particles in bodies[0]. The count falls
// (in steps) as dx grows, so bracket and bisect in log dx, keeping the closest count seen.
double spacing_for_count(const Ctx& c, const Scene& s) {
  const BodyConfig& b = s.bodies.front();
  const double n = static_cast<double>(*s.target_count);
  double best_dx = 0.0, best_err = INFINITY;
  std::size_t best_count = 0;
  auto eval = [&](double dx) {
    const std::size_t k = count_particles(b, c.dim, dx);
    if (std::abs(k - n) < best_err) best_err = std::abs(k - n), best_dx = dx, best_count = k;
    return static_cast<double>(k);
  };
  const double guess = std::pow(body_area(b, c.dim) / n, 1.0 / c.dim);
  double lo = guess, hi = guess;
  for (int i = 0; i < 60 && eval(lo) < n; ++i) lo /= 1.25;
  for (int i = 0; i < 60 && eval(hi) >= n; ++i) hi *= 1.25;
  for (int i = 0; i < 60 && best_err > 0.0 && hi / lo > 1.0 + 1e-12; ++i) {
    const double mid = std::sqrt(lo * hi);
    (eval(mid) >= n ? lo : hi) = mid;
  }
  if (best_err > kTargetCountTolerance * n)
    c.fail(
        "target_count", fmt::format("{}", *s.target_count),
        fmt::format(
            "cannot be met within 1% by body \"{}\" on a {} lattice: closest is {} particles at spacing {} m",
            b.name, b.lattice, best_count, best_dx));
  return best_dx;
}

// Estimates first (cheap) for every body, then the fills: no huge fill before a clear refusal.
void check_particle_counts(const Ctx& c, const Scene& s) {
  double total = 0.0;
  for (std::size_t i = 0; i < s.bodies.size(); ++i) {
    const auto& b = s.bodies[i];
    const double estimate = body_area(b, c.dim) / std::pow(s.spacing, c.dim);
    total += estimate;
    const std::string key = fmt::format("bodies.{}", i);
    if (!(estimate <= kMaxParticlesPerBody))
      c.fail(key, b.name,
             fmt::format("would hold about {:.3g} particles at spacing {} m; check spacing", estimate,
                         s.spacing));
    if (total > kMaxParticlesPerBody)
      c.fail(
          key, b.name,
          fmt::format("bodies 0-{} would hold about {:.3g} particles at spacing {} m (at most {:g} in all)",
                      i, total, s.spacing, kMaxParticlesPerBody));
  }
  for (std::size_t i = 0; i < s.bodies.size(); ++i)
    if (!surely_holds_particles(s.bodies[i], c.dim, s.spacing) &&
        count_particles(s.bodies[i], c.dim, s.spacing) == 0)
      c.fail(fmt::format("bodies.{}", i), s.bodies[i].name,
             fmt::format("contains no particles at spacing {} m (body smaller than the spacing){}", s.spacing,
                         s.bodies[i].shape_file.empty() ? "" : "; shape from " + s.bodies[i].shape_file));
}

void check_output_dir(const Ctx& c, const std::string& dir) {
  namespace fs = std::filesystem;
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) c.fail("output.dir", dir, "cannot create directory: " + ec.message());
  if (!fs::is_directory(dir, ec)) c.fail("output.dir", dir, "exists but is not a directory");
  // Permissions bits do not tell the whole story (read-only mounts, ACLs, root): write a probe file.
  const fs::path probe = fs::path(dir) / fmt::format(".sphfrac-write-probe-{}", ::getpid());
  bool ok = false;
  {
    std::ofstream f(probe);
    ok = static_cast<bool>(f << "probe\n" << std::flush);
  }
  fs::remove(probe, ec);
  if (!ok) c.fail("output.dir", dir, "directory is not writable (cannot create a file in it)");
}

Scene convert(const Ctx& ctx0, const toml::table& root) {
  Ctx ctx = ctx0;
  Section top(ctx, root, "");
  top.allow({"dimension", "spacing", "target_count", "smoothing_factor", "kernel", "seed", "terms",
             "materials", "bodies", "elasticity", "artificial_viscosity", "artificial_stress", "damage",
             "plate", "domain", "health", "time", "output", "paper_case"});
  Scene s;
  const long long dim = top.integer("dimension").value_or(s.dimension);
  if (dim != 2 && dim != 3) top.fail("dimension", "must be 2 or 3");
  s.dimension = ctx.dim = static_cast<int>(dim);

  if (top.has("spacing") && top.has("target_count"))
    top.fail("spacing", "give either spacing or target_count, not both");
  if (!top.has("spacing") && !top.has("target_count"))
    top.missing("spacing", "give spacing (m) or target_count (particles in the first body)");
  if (top.has("spacing")) s.spacing = top.positive("spacing");
  if (auto n = top.integer("target_count")) {
    if (*n < 1 || *n > kMaxParticlesPerBody)
      top.fail("target_count", fmt::format("must lie in [1, {:g}]", kMaxParticlesPerBody));
    s.target_count = static_cast<long>(*n);
  }
  s.smoothing_factor = top.positive("smoothing_factor", s.smoothing_factor);
  if (s.smoothing_factor > kMaxSmoothingFactor)
    top.fail("smoothing_factor", fmt::format("must be <= {:g} (SPH uses 1.2-2)", kMaxSmoothingFactor));
  s.kernel = top.choice("kernel", s.kernel, {"wendland_c2", "cubic_spline"});
  const long long seed = top.integer("seed").value_or(static_cast<long long>(s.seed));
  if (seed < 0) top.fail("seed", "must be >= 0");
  s.seed = static_cast<std::uint64_t>(seed);
  // Read by the analysis only (sphfrac compare): the paper case whose numbers go beside the run's.
  top.choice("paper_case", "none", {"none", "disc", "annulus", "square"});
  if (!top.has("terms")) top.missing("terms", "known terms: " + list(known_terms()));
  s.terms = top.strings("terms");
  check_names(top, "terms", s.terms, known_terms(), "term");

  s.materials = read_materials(top);
  s.bodies = read_bodies(top);
  if (auto t = top.table("elasticity")) s.elasticity = read_elasticity(*t);
  if (auto t = top.table("artificial_viscosity")) s.viscosity = read_viscosity(*t);
  if (auto t = top.table("artificial_stress")) s.artificial_stress = read_artificial_stress(*t);
  if (auto t = top.table("damage")) s.damage = read_damage(*t);
  if (auto t = top.table("plate")) s.plate = read_plate(*t);
  if (auto t = top.table("domain")) s.domain = read_domain(*t);
  if (auto t = top.table("health")) s.health = read_health(*t);
  s.time = read_time(top);
  std::string stem = std::filesystem::path(ctx.file).stem().string();
  if (stem.empty()) stem = "scene";
  const toml::table empty;
  s.output = read_output(top.table("output").value_or(Section(ctx, empty, "output")), stem, s.time.end);

  check_references(ctx, s);
  if (s.target_count) s.spacing = spacing_for_count(ctx, s);
  check_particle_counts(ctx, s);
  check_plate_overlap(s, ctx.file);
  check_output_dir(ctx, s.output.dir);  // last: the only check with a side effect
  return s;
}

// ---------------------------------------------------------------------------------------------
// --set overrides: "a.b.0.c=value", applied to the parsed table before conversion.

std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t"), e = s.find_last_not_of(" \t");
  return b == std::string::npos ? "" : s.substr(b, e - b + 1);
}

// The value as TOML if it parses as exactly one value, else the raw text as a string.
toml::table parse_value(const std::string& value) {
  try {
    toml::table t = toml::parse("v = " + value);
    if (t.size() == 1 && t.contains("v")) return t;
  } catch (const toml::parse_error&) {
  }
  toml::table t;
  t.insert("v", value);
  return t;
}

std::optional<std::size_t> parse_index(const std::string& part) {
  if (part.empty() || part.size() > 9 || !std::all_of(part.begin(), part.end(), ::isdigit))
    return std::nullopt;
  return std::stoul(part);
}

void apply_override(const Ctx& c, toml::table& root, const std::string& assignment) {
  const auto eq = assignment.find('=');
  const std::string key = trim(assignment.substr(0, eq));
  if (eq == std::string::npos || key.empty()) c.fail(assignment, "", "override must look like key=value");
  const std::string value = trim(assignment.substr(eq + 1));
  Names parts;
  for (std::size_t b = 0;;) {
    const auto e = key.find('.', b);
    parts.push_back(key.substr(b, e == std::string::npos ? std::string::npos : e - b));
    if (e == std::string::npos) break;
    b = e + 1;
  }
  if (contains(parts, "")) c.fail(key, value, "malformed key (empty part between dots)");
  // The resolution is one choice: overriding spacing replaces target_count and vice versa, so
  // `--set spacing=0.001` works on a scene that gives a count (the last such override wins).
  if (key == "spacing" || key == "target_count") root.erase(key == "spacing" ? "target_count" : "spacing");

  const toml::table parsed = parse_value(value);
  toml::node* cur = &root;
  std::string path;
  for (std::size_t i = 0; i < parts.size(); ++i) {
    const std::string& p = parts[i];
    const bool last = i + 1 == parts.size();
    const std::string here = join(path, p);
    if (auto* t = cur->as_table()) {
      if (last) {
        t->insert_or_assign(p, parsed["v"]);
        return;
      }
      if (!t->contains(p)) t->insert(p, toml::table{});  // new tables are then validated like any other
      cur = t->get(p);
    } else if (auto* a = cur->as_array()) {
      const auto idx = parse_index(p);
      if (!idx) c.fail(here, value, path + " is an array; index it with a number");
      if (*idx >= a->size())
        c.fail(here, value, fmt::format("index out of range ({} has {} elements)", path, a->size()));
      if (last) {
        a->replace(a->cbegin() + static_cast<std::ptrdiff_t>(*idx), parsed["v"]);
        return;
      }
      cur = a->get(*idx);
    } else {
      c.fail(here, value, fmt::format("{} is a {}, not a table", path, type_name(*cur)));
    }
    path = here;
  }
}

}  // namespace

const std::vector<std::string>& known_output_fields() {
  static const Names f{"velocity", "density",          "pressure",     "stress", "von_mises",
                       "damage",   "effective_strain", "acceleration", "body",   "material"};
  return f;
}

Scene parse_scene(const std::string& toml_text, const std::string& source_name,
                  const std::vector<std::string>& overrides) {
  const Ctx ctx{source_name};
  toml::table root;
  try {
    root = toml::parse(toml_text, source_name);
  } catch (const toml::parse_error& e) {
    const auto& at = e.source().begin;
    ctx.fail(fmt::format("line {}, column {}", at.line, at.column), "",
             "TOML syntax error: " + std::string(e.description()));
  }
  for (const auto& o : overrides) apply_override(ctx, root, o);
  Scene s = convert(ctx, root);
  std::ostringstream os;
  os << root;
  s.toml_text = os.str();
  s.source = source_name;
  return s;
}

Scene load_scene(const std::string& path, const std::vector<std::string>& overrides) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (fs::exists(path, ec) && !fs::is_regular_file(path, ec))
    throw SceneError(path, "file", "", "not a regular file");
  if (const auto bytes = fs::file_size(path, ec); !ec && bytes > kMaxSceneBytes)
    throw SceneError(
        path, "file", "",
        fmt::format("{} bytes is too large for a scene file (at most {})", bytes, kMaxSceneBytes));
  std::ifstream in(path, std::ios::binary);
  if (!in) throw SceneError(path, "file", "", "cannot open scene file");
  std::ostringstream buf;
  buf << in.rdbuf();
  return parse_scene(buf.str(), path, overrides);
}

std::string toml_string(const std::string& s) {
  std::string q = "\"";
  for (unsigned char c : s) {
    if (c == '"' || c == '\\') q += '\\';
    if (c < 0x20 || c == 0x7f)
      q += fmt::format("\\u{:04x}", c);
    else
      q += static_cast<char>(c);
  }
  return q + "\"";
}

}  // namespace sim
