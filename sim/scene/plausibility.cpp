#include "sim/scene/plausibility.hpp"

#include <fmt/format.h>
#include <toml++/toml.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <sstream>

#include "sim/geometry/lattice.hpp"
#include "sim/geometry/shapes.hpp"

namespace sim {
namespace {

// Peak resident memory of `sphfrac run` (the kernel's count, /usr/bin/time), measured on whole runs.
// 2D: docs/performance.md (regenerated at eb77536): the RSS a particle adds between the 2,029- and the
// 80,000-particle runs, 988 B, and 24.5 MiB at 2,029 particles, so about 23.7 MB before any particle.
constexpr double kBytesPerParticle2d = 988;
constexpr double kFixedBytes2d = 24.5 * 1048576 - 2029 * kBytesPerParticle2d;
// 3D: measured for this check (/usr/bin/time, peak RSS, one thread, bench/peers/sphere.toml: the paper
// disc's physics) on the code of the commit that wrote these numbers (after ba67808), on a sphere of
// radius 0.05 m at spacing 5 mm (4,224 particles) and 2.5 mm (33,552 particles), 3 us with a frame
// every 1 us: 31,556 KiB and 103,764 KiB, so about 2,520 B a particle over 20 MB (2,870 B while
// viscosity kept one Pi_ij a pair). A 3D particle has about four times the 2D neighbours
// (4/3 pi (2 f)^3 against pi (2 f)^2 at f = 1.5), hence the larger pair list.
constexpr double kBytesPerParticle3d = (103764.0 - 31556.0) * 1024 / (33552 - 4224);
constexpr double kFixedBytes3d = 31556.0 * 1024 - 4224 * kBytesPerParticle3d;

// Plausible ranges for rock, for warnings only (a value outside is almost always a unit slip).
// Densities: pumice about 1,000 (dry, porous) to ore minerals about 7,500 kg/m^3.
constexpr double kRockDensityMin = 1000, kRockDensityMax = 10000;  // kg/m^3
// Moduli: weak sedimentary rock about 0.1 GPa to diamond's 440 GPa bulk modulus.
constexpr double kRockModulusMin = 1e8, kRockModulusMax = 1e12;  // Pa
// Bodies: laboratory to boulder scale. A metre-scale typo (mm read as m) lands outside.
constexpr double kBodySizeMin = 1e-3, kBodySizeMax = 10;  // m
// A particle may start this fraction of its radius (dx/2) from the plate before the body counts as
// overlapping it (see check_plate_overlap).
constexpr double kContactSlack = 0.8;
// Fewer particles than this across a body resolve neither its stress field nor its fragments.
constexpr double kMinParticlesAcross = 10;

std::string bytes_text(double b) {
  if (b >= 1e9) return fmt::format("{:.3g} GB", b / 1e9);
  if (b >= 1e6) return fmt::format("{:.3g} MB", b / 1e6);
  return fmt::format("{:.3g} kB", b / 1e3);
}

std::string thousands(double v) {
  const std::string digits = fmt::format("{:.0f}", v);
  std::string out;
  for (std::size_t i = 0; i < digits.size(); ++i) {
    if (i > 0 && (digits.size() - i) % 3 == 0 && digits[i - 1] != '-') out.push_back(',');
    out.push_back(digits[i]);
  }
  return out;
}

double dot(const std::array<double, 3>& a, const Eigen::Vector3d& b) {
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

// The key that sets a body's size, for messages.
std::string size_key(const BodyConfig& b) {
  if (b.shape == "disc" || b.shape == "sphere") return "radius";
  if (b.shape == "annulus") return "outer_radius";
  if (b.shape == "polygon") return b.shape_file.empty() ? "vertices" : "vertices_file";
  if (b.shape == "mesh") return b.shape_file.empty() ? "radius" : "scale";
  return "size";
}

// Largest extent of the body's shape (m).
double body_extent(const BodyConfig& b, int dim) {
  const Shape shape(b, dim);
  return 2 * shape.half_extent().maxCoeff();
}

// Smallest extent, for the particles across the body.
double body_thickness(const BodyConfig& b, int dim) {
  if (b.shape == "annulus") return b.outer_radius - b.inner_radius;
  const Shape shape(b, dim);
  return 2 * shape.half_extent().head(dim).minCoeff();
}

double cells(const BodyConfig& b, int dim, double dx) { return body_area(b, dim) / std::pow(dx, dim); }

// The distance along the plate normal from the plate surface to the body's outline at its lowest.
double lowest_outline(const BodyConfig& b, int dim, const PlateConfig& plate) {
  const Eigen::Vector3d n(plate.normal[0], plate.normal[1], plate.normal[2]);
  const Eigen::Vector3d p(plate.point[0], plate.point[1], plate.point[2]);
  const Eigen::Vector3d c(b.center[0], b.center[1], b.center[2]);
  if (b.shape == "disc" || b.shape == "sphere") return n.dot(c - p) - b.radius;
  if (b.shape == "annulus") return n.dot(c - p) - b.outer_radius;
  double lowest = std::numeric_limits<double>::infinity();
  if (b.shape == "polygon") {
    const auto g = polygon_centroid(b.vertices);
    const double a = b.rotation_deg * 3.14159265358979323846 / 180.0;
    for (const auto& v : b.vertices) {
      const double x = v[0] - g[0], y = v[1] - g[1];
      const Eigen::Vector3d w(g[0] + std::cos(a) * x - std::sin(a) * y,
                              g[1] + std::sin(a) * x + std::cos(a) * y, 0);
      lowest = std::min(lowest, n.dot(w - p));
    }
    return lowest;
  }
  if (b.shape == "mesh") {
    for (const auto& v : b.surface.points)
      lowest = std::min(lowest, n.dot(Eigen::Vector3d(v[0], v[1], v[2]) - p));
    return lowest;
  }
  const Shape shape(b, dim);  // rectangle, box: the corners of the turned box
  const Eigen::Vector3d h = shape.half_extent();
  for (int k = 0; k < (dim == 3 ? 8 : 4); ++k) {
    const Eigen::Vector3d q((k & 1 ? 1 : -1) * h[0], (k & 2 ? 1 : -1) * h[1],
                            dim == 3 ? (k & 4 ? 1 : -1) * h[2] : 0.0);
    lowest = std::min(lowest, n.dot(shape.to_world(shape.box_centre() + q) - p));
  }
  return lowest;
}

bool seed_given(const Scene& s) {
  if (s.toml_text.empty()) return false;
  try {
    return toml::parse(s.toml_text).contains("seed");
  } catch (const toml::parse_error&) {
    return false;
  }
}

}  // namespace

bool surely_holds_particles(const BodyConfig& b, int dim, double dx) {
  if (b.shape == "polygon") return false;
  return cells(b, dim, dx) >= 1000 && body_thickness(b, dim) >= 2 * dx;
}

RunEstimate estimate_run(const Scene& scene) {
  RunEstimate e;
  e.spacing = scene.spacing;
  e.target_count = scene.target_count;
  double count = 0;
  for (const auto& b : scene.bodies) {
    const double estimate = cells(b, scene.dimension, scene.spacing);
    e.approximate |= estimate > kMaxCheckedFill;
    count += estimate > kMaxCheckedFill
                 ? std::round(estimate)
                 : static_cast<double>(fill_body(b, scene.dimension, scene.spacing).size());
  }
  e.particles = static_cast<std::size_t>(count);
  const bool two_d = scene.dimension == 2;
  e.bytes_per_particle = two_d ? kBytesPerParticle2d : kBytesPerParticle3d;
  e.fixed_bytes = two_d ? kFixedBytes2d : kFixedBytes3d;
  e.memory_bytes = e.fixed_bytes + static_cast<double>(e.particles) * e.bytes_per_particle;
  e.basis = two_d
                ? fmt::format("{:.0f} B a particle in 2D, docs/performance.md", kBytesPerParticle2d)
                : fmt::format("{:.0f} B a particle in 3D, measured on spheres of 4,224 and 33,552 particles",
                              kBytesPerParticle3d);
  // The first step's Courant bound, dt = cfl h / (c_L + |v|) with c_L = sqrt((K + 4G/3) / rho0)
  // (Solver::choose_time_step); later steps are shorter (contact, damage, force), never longer.
  double signal = 0;
  for (const auto& b : scene.bodies) {
    const MaterialConfig& m = scene.material(b.material);
    const double c = std::sqrt((m.bulk_modulus + 4.0 * m.shear_modulus / 3.0) / m.density);
    const double v = std::sqrt(b.velocity[0] * b.velocity[0] + b.velocity[1] * b.velocity[1] +
                               b.velocity[2] * b.velocity[2]);
    signal = std::max(signal, c + v);
  }
  // Frames: the start and the end, one every output.every, one at each output.times entry. Each
  // holds the id, position and mass of every particle and the chosen fields
  // (sim/io/frame_builder.cpp), 8 bytes a component.
  const auto& out = scene.output;
  e.frames = 2 + out.times.size() +
             (out.every > 0 ? static_cast<std::size_t>(scene.time.end / out.every + 1e-9) : std::size_t{0});
  double components = 1 + scene.dimension + 1;  // id, position, mass
  for (const auto& f : out.fields)
    components += f == "velocity" || f == "acceleration" ? scene.dimension : f == "stress" ? 6 : 1;
  e.output_bytes = static_cast<double>(e.frames) * static_cast<double>(e.particles) * components * 8;
  const double h = scene.smoothing_factor * scene.spacing;
  const double dt = std::min(scene.time.max_dt, signal > 0 ? scene.time.cfl * h / signal : scene.time.max_dt);
  e.min_steps = std::ceil(scene.time.end / dt);
  return e;
}

std::string describe(const RunEstimate& e) {
  const std::string solved =
      e.target_count ? fmt::format(" (solved for target_count = {})", *e.target_count) : std::string();
  return fmt::format(
      "{}{} particles at spacing dx = {:.6g} m{}; memory about {} ({}); at least {} steps (Courant bound); "
      "output about {} in {} frames",
      e.approximate ? "about " : "", thousands(static_cast<double>(e.particles)), e.spacing, solved,
      bytes_text(e.memory_bytes), e.basis, thousands(e.min_steps), bytes_text(e.output_bytes), e.frames);
}

std::optional<double> available_memory_bytes() {
  std::ifstream in("/proc/meminfo");
  for (std::string line; std::getline(in, line);) {
    std::istringstream is(line);
    std::string key;
    double kb = 0;
    if (is >> key >> kb && key == "MemAvailable:") return kb * 1024;
  }
  const long pages = ::sysconf(_SC_AVPHYS_PAGES), page = ::sysconf(_SC_PAGESIZE);
  if (pages > 0 && page > 0) return static_cast<double>(pages) * static_cast<double>(page);
  return std::nullopt;
}

std::string memory_refusal(const Scene& scene, const RunEstimate& e, double limit,
                           const std::string& limit_source) {
  if (e.memory_bytes <= limit) return {};
  return fmt::format(
      "{}: spacing = {:.6g} m: {} particles need about {} of memory ({}), more than the {} {}; check spacing "
      "(or target_count), or pass --ignore-memory-estimate to run anyway",
      scene.source, e.spacing, thousands(static_cast<double>(e.particles)), bytes_text(e.memory_bytes),
      e.basis, bytes_text(limit), limit_source);
}

void check_plate_overlap(const Scene& scene, const std::string& file) {
  if (!scene.plate.enabled) return;
  const double r0 = 0.5 * scene.spacing;  // a particle's radius in the contact model
  for (std::size_t i = 0; i < scene.bodies.size(); ++i) {
    const BodyConfig& b = scene.bodies[i];
    if (b.clamp_all) continue;  // held fixed: never moves into contact
    double nearest = std::numeric_limits<double>::infinity();
    if (cells(b, scene.dimension, scene.spacing) > kMaxCheckedFill) {
      // The outer particles sit about dx/2 inside the outline (docs: lattice cells).
      nearest = lowest_outline(b, scene.dimension, scene.plate) + r0;
    } else {
      for (const auto& x : fill_body(b, scene.dimension, scene.spacing)) {
        Eigen::Vector3d rel = x;
        for (int d = 0; d < 3; ++d) rel[d] -= scene.plate.point[d];
        nearest = std::min(nearest, dot(scene.plate.normal, rel));
      }
    }
    // A body whose edge just touches the plate is not overlapping it, but its edge lies only about
    // dx/2 beyond its outer particles: a ring lattice's radial spacing differs from dx by up to 5 %
    // for a body ten particles across, more for fewer. So a fifth of the radius is allowed.
    if (nearest >= kContactSlack * r0) continue;
    const std::string centre = scene.dimension == 2
                                   ? fmt::format("[{}, {}]", b.center[0], b.center[1])
                                   : fmt::format("[{}, {}, {}]", b.center[0], b.center[1], b.center[2]);
    throw SceneError(
        file, fmt::format("bodies.{}.center", i), centre,
        fmt::format(
            "body \"{}\" starts overlapping the plate by {:.3g} m ({:.3g} dx): its particle nearest the "
            "plate has its centre {:.3g} m from the plate surface, and a particle (radius dx/2 = {:.3g} m) "
            "must start clear of it; move the body at least {:.3g} m along plate.normal",
            b.name, r0 - nearest, (r0 - nearest) / scene.spacing, nearest, r0, r0 - nearest));
  }
}

std::vector<std::string> plausibility_warnings(const Scene& s) {
  std::vector<std::string> w;
  for (const auto& m : s.materials) {
    const std::string key = "materials." + m.name;
    if (m.density < kRockDensityMin || m.density > kRockDensityMax)
      w.push_back(
          fmt::format("{}.density = {:g}: outside {:g}-{:g} kg/m^3, the range for rock; density is in "
                      "kg/m^3 (2.3 g/cm^3 is 2300)",
                      key, m.density, kRockDensityMin, kRockDensityMax));
    for (const auto& [name, v] :
         {std::pair{"bulk_modulus", m.bulk_modulus}, std::pair{"shear_modulus", m.shear_modulus}})
      if (v < kRockModulusMin || v > kRockModulusMax)
        w.push_back(
            fmt::format("{}.{} = {:g}: outside {:g}-{:g} Pa, the range for rock; moduli are in Pa "
                        "(12.2 GPa is 12.2e9)",
                        key, name, v, kRockModulusMin, kRockModulusMax));
  }
  for (std::size_t i = 0; i < s.bodies.size(); ++i) {
    const BodyConfig& b = s.bodies[i];
    const std::string key = fmt::format("bodies.{}.{}", i, size_key(b));
    const double extent = body_extent(b, s.dimension);
    if (extent < kBodySizeMin || extent > kBodySizeMax)
      w.push_back(
          fmt::format("{}: body \"{}\" is {:.3g} m across, outside {:g}-{:g} m, the range of the rocks "
                      "this code is for; lengths are in m (50 mm is 0.05)",
                      key, b.name, extent, kBodySizeMin, kBodySizeMax));
    const double across = body_thickness(b, s.dimension) / s.spacing;
    if (across < kMinParticlesAcross)
      w.push_back(
          fmt::format("{}: body \"{}\" is only {:.3g} particles across at spacing {:g} m (fewer than {:g} "
                      "resolve neither its stress nor its fragments); spacing is in m",
                      key, b.name, across, s.spacing, kMinParticlesAcross));
  }
  if (s.plate.enabled) {
    bool approaching = false;
    for (const auto& b : s.bodies)
      if (!b.clamp_all &&
          dot(b.velocity, Eigen::Vector3d(s.plate.normal[0], s.plate.normal[1], s.plate.normal[2])) < 0)
        approaching = true;
    if (!approaching)
      w.push_back(fmt::format(
          "bodies.*.velocity: no body moves towards the plate (velocity . plate.normal >= 0 for every body, "
          "plate.normal = [{:g}, {:g}, {:g}] points away from it): nothing will hit it; velocities are in "
          "m/s",
          s.plate.normal[0], s.plate.normal[1], s.plate.normal[2]));
  }
  return w;
}

std::vector<std::string> plausibility_notes(const Scene& s) {
  std::vector<std::string> w;
  if (seed_given(s)) {
    bool draws = false;  // the seed draws flaws only in weibull mode (sim/build.cpp)
    for (const auto& b : s.bodies) {
      const auto& m = s.material(b.material);
      draws |= s.has_term("damage") && m.flaws && m.flaws->mode == "weibull";
    }
    if (!draws)
      w.push_back(
          fmt::format("seed = {}: changes nothing in this scene: the seed draws flaws only with "
                      "materials.*.flaws.mode = \"weibull\"; in \"threshold\" mode each particle's threshold "
                      "follows from its volume alone",
                      s.seed));
  }
  return w;
}

}  // namespace sim
