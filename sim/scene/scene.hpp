#pragma once
// The scene: everything a run needs, as plain data. Parsed and validated from TOML by
// scene/scene_toml.cpp; the solver never sees TOML. All quantities SI.
#include <array>
#include <cstdint>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace sim {

/// Weibull flaw population and Grady-Kipp damage parameters of one material (paper eqs. 1-3).
struct FlawConfig {
  double k = 0.0;               ///< Weibull number density coefficient, in units of `k_unit`
  double m = 0.0;               ///< Weibull exponent
  std::string k_unit = "m^-3";  ///< "m^-3" or "cm^-3" (the paper does not say; see NOTES)
  std::string mode =
      "threshold";  ///< "threshold": eps_min=(kV)^(-1/m) per particle; "weibull": Benz-Asphaug flaws
  std::string volume_rule_2d = "dx^3";  ///< particle volume V in 2D: "dx^3" or "dx^2*depth"
  double depth = 1.0;                   ///< out-of-plane depth (m) for volume_rule_2d = "dx^2*depth"
};

struct MaterialConfig {
  std::string name;
  double density = 0.0;        ///< reference density rho0 (kg/m^3)
  double bulk_modulus = 0.0;   ///< K (Pa)
  double shear_modulus = 0.0;  ///< G (Pa)
  std::string eos = "linear";  ///< "linear": p = c0^2 (rho - rho0); "murnaghan": p = K/n ((rho/rho0)^n - 1)
  double murnaghan_n = 4.0;    ///< Murnaghan exponent K' (dimensionless)
  std::optional<FlawConfig> flaws;  ///< required when the "damage" term is on
};

/// An axis-aligned box region (used to clamp part of a body).
struct BoxRegion {
  std::array<double, 3> min{}, max{};
};

/// A closed, outward-oriented triangle surface in world coordinates (shape "mesh"). Plain data: the
/// CGAL types stay inside sim/geometry/mesh_shape.cpp.
struct TriangleSurface {
  std::vector<std::array<double, 3>> points;
  std::vector<std::array<std::uint32_t, 3>>
      triangles;  ///< indices into points, counter-clockwise seen from outside
};

struct BodyConfig {
  std::string name;
  std::string material;  ///< name of a MaterialConfig
  /// "disc", "annulus", "rectangle", "polygon" (2D); "sphere", "box", "mesh" (3D). The scene loader
  /// turns "regular_polygon" and "rock" into "polygon", "convex_polyhedron" into "mesh".
  std::string shape;
  std::array<double, 3> center{};  ///< centre (disc, annulus, rectangle, sphere, box); centroid (mesh)
  double radius = 0.0;             ///< disc, sphere
  double inner_radius = 0.0;       ///< annulus
  double outer_radius = 0.0;       ///< annulus
  std::array<double, 3> size{};    ///< rectangle (width, height), box (x, y, z)
  double rotation_deg = 0.0;       ///< rectangle/polygon rotation about its centre, counter-clockwise
  std::vector<std::array<double, 2>> vertices;  ///< polygon, counter-clockwise
  std::string lattice = "square";    ///< "square", "hexagonal", "rings" (disc/annulus only); 3D: "cubic"
  std::array<double, 3> velocity{};  ///< initial translation velocity
  double angular_velocity = 0.0;     ///< initial rigid rotation about the centre (rad/s, about z)
  /// Affine initial velocity: v(x) = velocity + G (x - velocity_origin) (+ the angular_velocity part).
  std::array<std::array<double, 3>, 3> initial_velocity_gradient{};
  std::array<double, 3> velocity_origin{};  ///< resolved by the loader; default the body centre (centroid)
  TriangleSurface surface;                  ///< "mesh"
  std::string shape_file;                   ///< vertices_file or mesh_file as opened (for messages)
  std::vector<BoxRegion> clamp;             ///< particles inside any region are held fixed
  bool clamp_all = false;                   ///< the whole body is held fixed
  double initial_damage = 0.0;  ///< damage D in [0, 1] the body starts with (needs the "damage" term)
};

struct ElasticityConfig {
  /// "corrected": velocity gradient with the kernel-gradient correction (exact for linear velocity
  /// fields, so rigid rotation gives no strain rate even at free surfaces); "standard": Gray et al. 2001.
  std::string velocity_gradient = "corrected";
};

struct ArtificialViscosityConfig {
  double alpha = 1.0;
  double beta = 1.0;
  double eta = 0.1;  ///< regulariser: mu = h v.r / (r^2 + eta^2 h^2)
};

struct ArtificialStressConfig {
  double epsilon = 0.3;  ///< Gray et al. 2001
  double n = 4.0;
};

struct DamageConfig {
  double crack_speed_factor = 0.4;  ///< C_g = factor * c_L (Benz & Asphaug)
  std::string strain_measure =
      "melosh";  ///< "melosh": sigma_max/(K+4G/3) (paper eq. 3); "young": sigma_max/E
  std::string growth_law = "grady_kipp";     ///< "grady_kipp" (eq. 1) or "benz_asphaug" (n_active c_g / R_s)
  std::string policy = "principal_tensile";  ///< "principal_tensile", "isotropic", "deviatoric_and_tension"
  double max_increment = 0.1;                ///< time-step limit: d(D^(1/3)) per step at most this
};

struct PlateConfig {
  bool enabled = false;
  std::array<double, 3> point{};          ///< a point on the plate surface
  std::array<double, 3> normal{0, 1, 0};  ///< outward normal (into the half-space particles live in)
  double stiffness_factor =
      1.0;                ///< penalty stiffness k = factor * (K+4G/3) * dx^(D-2): contact step ~ CFL step
  double friction = 0.0;  ///< Coulomb coefficient (0 = frictionless)
};

struct DomainConfig {
  std::array<bool, 3> periodic{false, false, false};
  std::array<double, 3> min{}, max{};  ///< box; required on periodic axes
  double escape_margin =
      10.0;  ///< particles farther than this many body sizes from the start box stop the run
};

/// The solver's own health checks, run every step (sim/solver.cpp check_health). A failed check
/// stops the run with a SolverError naming the check, the particle, the quantity and a likely cause.
struct HealthConfig {
  double dt_floor = 1e-3;       ///< stop when a criterion sets dt < dt_floor * (first step's dt)
  double energy_growth = 0.05;  ///< stop when (E - E_0 - W_external) / E_0 exceeds this (E_0 > 0 only)
  double penetration = 0.5;     ///< stop when a particle overlaps the plate by more than this many dx
                                ///< (0.5: its centre has reached the plate surface)
};

struct TimeConfig {
  double end = 0.0;            ///< physical end time (s), measured from the start of the run
  double cfl = 0.3;            ///< Courant number
  double force_factor = 0.25;  ///< dt <= force_factor * sqrt(h / |a|)
  double max_dt = 1.0;         ///< hard cap (s)
};

struct OutputConfig {
  std::string dir = "out";
  std::string name;    ///< file stem; defaults to the scene file stem
  double every = 0.0;  ///< frame interval (s); 0 = only start and end
  std::vector<double>
      times;  ///< extra frame times (s) measured from first contact if a plate is on, else from start
  std::vector<std::string> fields{"velocity", "density", "pressure", "stress", "von_mises"};
  int timeseries_every = 1;  ///< write a time-series row every N steps
};

struct Scene {
  std::string source;                  ///< file the scene came from (for messages)
  std::string toml_text;               ///< resolved scene (after --set), stored in the output
  int dimension = 2;                   ///< 2: plane strain; 3
  double spacing = 0.0;                ///< particle spacing dx (m); or derived from target_count
  std::optional<long> target_count;    ///< aim for about this many particles in the first body
  double smoothing_factor = 1.5;       ///< h = smoothing_factor * dx (Wendland C2 on a lattice: kernel moment
                                       ///< within 0.3 % of 1 at 1.5, 2.6 % off at 1.3)
  std::string kernel = "wendland_c2";  ///< "wendland_c2" or "cubic_spline"
  std::uint64_t seed = 1;
  std::vector<MaterialConfig> materials;
  std::vector<BodyConfig> bodies;
  std::vector<std::string> terms;  ///< physics terms in use, e.g. {"continuity","elasticity",...}
  ElasticityConfig elasticity;
  ArtificialViscosityConfig viscosity;
  ArtificialStressConfig artificial_stress;
  DamageConfig damage;
  PlateConfig plate;
  DomainConfig domain;
  HealthConfig health;
  TimeConfig time;
  OutputConfig output;

  bool has_term(const std::string& t) const {
    for (const auto& s : terms)
      if (s == t) return true;
    return false;
  }
  const MaterialConfig& material(const std::string& name) const {
    for (const auto& m : materials)
      if (m.name == name) return m;
    throw std::out_of_range("unknown material " + name);
  }
  int material_index(const std::string& name) const {
    for (std::size_t i = 0; i < materials.size(); ++i)
      if (materials[i].name == name) return static_cast<int>(i);
    return -1;
  }
};

/// Thrown for a scene that cannot run: carries file, key, value and reason. The CLI exits 2.
struct SceneError : std::runtime_error {
  SceneError(std::string file, std::string key, std::string value, std::string reason)
      : std::runtime_error(file + ": " + key + (value.empty() ? "" : " = " + value) + ": " + reason),
        file(std::move(file)),
        key(std::move(key)),
        value(std::move(value)),
        reason(std::move(reason)) {}
  std::string file, key, value, reason;
};

/// The terms a scene may list (in any order: sim/build.cpp orders them as the step needs, damage
/// first, since its phases change the stress the others read).
inline const std::vector<std::string>& known_terms() {
  static const std::vector<std::string> t{"continuity",        "elasticity", "artificial_viscosity",
                                          "artificial_stress", "damage",     "plate_contact"};
  return t;
}

}  // namespace sim
