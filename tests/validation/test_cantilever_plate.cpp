// Oscillating cantilever plate (Gray, Monaghan & Swift 2001, CMAME 190, sec. 5.1).
//
// A plate of free length L = 0.2 m and thickness H = 0.02 m, clamped over x < 0, starts with the
// first bending mode of a clamped-free beam as its transverse velocity,
//   v_y(x) = V_f c0 [M (cos kx - cosh kx) - N (sin kx - sinh kx)] / Q,   kL = 1.875,
//   M = sin kL + sinh kL,  N = cos kL + cosh kL,  Q = 2 (cos kL sinh kL - sin kL cosh kL),
// (the tip velocity is then V_f c0), with c0 = sqrt(K / rho) the bulk sound speed (as in PySPH's
// port of this case). Thin-plate theory in plane strain (our 2D model: the plate
// is infinitely wide out of plane, so the bending stiffness is D = E H^3 / (12 (1 - nu^2))):
//   omega^2 = E H^2 k^4 / (12 rho (1 - nu^2)),   T = 2 pi / omega = 0.2541 s.
// Measured: the period from the zero crossings of the tip velocity at 10, 14 and 20 particles
// across H, its observed order of convergence and Richardson limit, and that the motion's energy
// never grows. The SPH plate is too soft at coarse resolution and converges at about first order
// (docs/validation.md): the 5 % bound holds at 20 particles across (4.3 %) and for the limit.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <filesystem>
#include <numbers>
#include <string>
#include <vector>

#include "sim/build.hpp"
#include "sim/scene/scene_toml.hpp"
#include "tests/support/particle_metrics.hpp"
#include "tests/support/tolerance.hpp"

namespace {
using namespace testing_support;

constexpr double kL = 0.2, kH = 0.02, kE = 2e6, kNu = 0.3975, kRho = 1000, kKL = 1.875;
constexpr double kVf = 0.01;  // tip velocity 0.57 m/s: amplitude v/omega = 2.3 cm = 0.12 L (0.05: 0.58 L)

double mode_shape(double x) {
  const double k = kKL / kL, s = std::sin(kKL), c = std::cos(kKL), sh = std::sinh(kKL), ch = std::cosh(kKL);
  const double M = s + sh, N = c + ch, Q = 2 * (c * sh - s * ch);
  return (M * (std::cos(k * x) - std::cosh(k * x)) - N * (std::sin(k * x) - std::sinh(k * x))) / Q;
}

std::vector<int> resolutions() {  // particles across H; SPHFRAC_CANTILEVER_ACROSS="10,14,20" overrides
  std::vector<int> n;
  const char* env = std::getenv("SPHFRAC_CANTILEVER_ACROSS");
  for (std::string s = env ? env : "10,14,20"; !s.empty();) {
    const auto c = s.find(',');
    n.push_back(std::atoi(s.substr(0, c).c_str()));
    s = c == std::string::npos ? "" : s.substr(c + 1);
  }
  return n;
}

struct PlateRun {
  int across = 0;
  std::size_t particles = 0;
  std::int64_t steps = 0;
  double cpu = 0;
  std::vector<double> zeros;                        // tip-velocity zero crossings (T/4, 3T/4)
  double period = 0;                                // 2 (z1 - z0)
  double tip_v0 = 0, tip_peak1 = 0, tip_peak2 = 0;  // |v_tip|: initial, max before z0, max between z0 and z1
  double ke0 = 0, ke_peak2 = 0;                     // kinetic energy: initial, max between z0 and z1
  double e0 = 0, e_max = 0;                         // kinetic + elastic (carried stress)
};

double theory_period() {
  const double k = kKL / kL;
  const double omega = std::sqrt(kE * kH * kH * std::pow(k, 4) / (12 * kRho * (1 - kNu * kNu)));
  return 2 * std::numbers::pi / omega;
}

PlateRun run_plate(int n) {
  const auto cpu0 = std::clock();
  const auto out = std::filesystem::temp_directory_path() / "sphfrac_validation_cantilever";
  sim::Scene scene =
      sim::load_scene(std::string(SPHFRAC_SOURCE_DIR) + "/cases/validation/cantilever_plate.toml",
                      {"output.dir=" + out.string()});
  // Geometry at this resolution: n rows across H, 5 clamped columns at x < 0 (more than 2h = 3 dx).
  const double dx = kH / n, clamp = 5 * dx;
  scene.spacing = dx;
  // Knobs for the comparisons in docs/validation.md (not used by ctest).
  if (const char* g = std::getenv("SPHFRAC_CANTILEVER_GRADIENT")) scene.elasticity.velocity_gradient = g;
  if (const char* t = std::getenv("SPHFRAC_CANTILEVER_TERMS")) {  // comma-separated term list
    scene.terms.clear();
    for (std::string s = t; !s.empty();) {
      const auto c = s.find(',');
      scene.terms.push_back(s.substr(0, c));
      s = c == std::string::npos ? "" : s.substr(c + 1);
    }
  }
  auto& body = scene.bodies.at(0);
  body.center = {(kL - clamp) / 2, 0, 0};
  body.size = {kL + clamp, kH, 0};
  body.clamp.at(0).min = {-2 * clamp, -kH, 0};
  body.clamp.at(0).max = {0, kH, 0};

  const sim::Material mat = sim::Material::from(scene.materials.at(0));
  EXPECT_TRUE(near_rel("E from K, G", mat.young(), kE, 1e-9));
  EXPECT_TRUE(near_rel("nu from K, G", mat.poisson(), kNu, 1e-9));
  const double c0 = std::sqrt(mat.bulk / mat.rho0);
  const double T_theory = theory_period();

  auto solver = sim::build_solver<2>(scene);
  auto& p = solver->particles();
  std::vector<std::size_t> tip;  // the last column of particles
  double x_max = -1;
  for (std::size_t i = 0; i < p.size(); ++i) x_max = std::max(x_max, p.x[i][0]);
  std::size_t clamped = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    clamped += p.clamped[i];
    if (p.x[i][0] > x_max - 0.5 * dx) tip.push_back(i);
    if (!p.clamped[i] && p.x[i][0] > 0) p.v[i][1] = kVf * c0 * mode_shape(p.x[i][0]);
  }
  EXPECT_EQ(tip.size(), static_cast<std::size_t>(n));
  EXPECT_EQ(clamped, static_cast<std::size_t>(5 * n));
  solver->evaluate_forces();

  PlateRun r;
  r.across = n;
  r.particles = p.size();
  r.tip_v0 = kVf * c0;  // mode_shape(L) = 1
  r.e0 = r.e_max = solver->energies().total();
  r.ke0 = solver->energies().kinetic;
  auto tip_velocity = [&] {
    double v = 0;
    for (std::size_t i : tip) v += solver->synchronized_velocity(i)[1];
    return v / tip.size();
  };
  // Hysteresis at a tenth of the initial tip speed: higher modes and noise cannot add crossings.
  ZeroCrossings crossings(0.1 * r.tip_v0);
  crossings.add(0, tip_velocity());
  const bool trace = std::getenv("SPHFRAC_CANTILEVER_TRACE") != nullptr;
  // Run to the second zero crossing (3T/4); give up at 1.2 T_theory (a plate 60 % too soft).
  while (crossings.times().size() < 2 && solver->time() < 1.2 * T_theory) {
    solver->step();
    const double v = tip_velocity(), t = solver->time();
    crossings.add(t, v);
    if (crossings.times().empty())
      r.tip_peak1 = std::max(r.tip_peak1, std::abs(v));
    else {
      r.tip_peak2 = std::max(r.tip_peak2, std::abs(v));
      // Near the velocity peak the plate passes its rest shape: the kinetic energy is the energy.
      if (std::abs(v) > 0.9 * r.tip_peak1) r.ke_peak2 = std::max(r.ke_peak2, solver->energies().kinetic);
    }
    if (solver->steps() % 200 == 0) r.e_max = std::max(r.e_max, solver->energies().total());
    if (trace && solver->steps() % 500 == 0) std::printf("t %.4f tip v %+.5f\n", t, v);
  }
  r.steps = solver->steps();
  r.zeros = crossings.times();
  r.period = r.zeros.size() >= 2 ? 2 * (r.zeros[1] - r.zeros[0]) : std::nan("");
  r.cpu = static_cast<double>(std::clock() - cpu0) / CLOCKS_PER_SEC;
  std::printf(
      "cantilever %2d across (dx = %.4g mm): %zu particles, %lld steps, %.1f s CPU\n"
      "  tip-velocity zeros %.5f %.5f s (theory T/4 %.5f, 3T/4 %.5f): period %.5f s = %.4f x theory %.5f s\n"
      "  |v_tip| initial %.4f, peak before T/4 %.4f, peak T/4..3T/4 %.4f m/s; KE there %.4f KE0; "
      "max (KE + elastic) %.4f E0\n",
      n, dx * 1e3, r.particles, static_cast<long long>(r.steps), r.cpu, r.zeros.size() > 0 ? r.zeros[0] : NAN,
      r.zeros.size() > 1 ? r.zeros[1] : NAN, T_theory / 4, 3 * T_theory / 4, r.period, r.period / T_theory,
      T_theory, r.tip_v0, r.tip_peak1, r.tip_peak2, r.ke_peak2 / r.ke0, r.e_max / r.e0);
  return r;
}

// Observed order p of T(h) = T_inf + C h^p from three resolutions (h = 1/n), by bisection on
// (T_a - T_b) / (T_b - T_c) = (h_a^p - h_b^p) / (h_b^p - h_c^p); NaN if not monotone.
double observed_order(double ha, double hb, double hc, double Ta, double Tb, double Tc) {
  const double target = (Ta - Tb) / (Tb - Tc);
  if (!(target > 0)) return std::nan("");
  auto ratio = [&](double q) {
    return (std::pow(ha, q) - std::pow(hb, q)) / (std::pow(hb, q) - std::pow(hc, q));
  };
  double lo = 0.05, hi = 6;  // ratio(q) increases with q
  if (target < ratio(lo) || target > ratio(hi)) return std::nan("");
  for (int it = 0; it < 200; ++it) (ratio(0.5 * (lo + hi)) < target ? lo : hi) = 0.5 * (lo + hi);
  return 0.5 * (lo + hi);
}

TEST(CantileverPlate, PeriodConvergesToThinPlateTheory) {
  const double T_theory = theory_period();
  std::vector<PlateRun> runs;
  for (int n : resolutions()) runs.push_back(run_plate(n));
  for (const auto& r : runs) {
    ASSERT_EQ(r.zeros.size(), 2u) << r.across << " across: tip velocity crossed zero " << r.zeros.size()
                                  << " times";
    // The amplitude does not grow: the tip's speed and the kinetic energy when the plate swings
    // back through its rest shape stay at or below their start (1 % for sampling and the
    // higher-mode content of the start; the viscosity only takes energy out).
    EXPECT_LE(r.tip_peak2, 1.01 * r.tip_peak1) << r.across << " across";
    EXPECT_LE(r.ke_peak2, 1.01 * r.ke0) << r.across << " across";
  }
  if (runs.size() < 3) return;  // a single-resolution run from the environment: print only
  const auto& a = runs[runs.size() - 3];
  const auto& b = runs[runs.size() - 2];
  const auto& c = runs[runs.size() - 1];
  // The period shortens toward the theory as the resolution rises ...
  EXPECT_GT(a.period, b.period);
  EXPECT_GT(b.period, c.period);
  const double p =
      observed_order(1.0 / a.across, 1.0 / b.across, 1.0 / c.across, a.period, b.period, c.period);
  const double C = (b.period - c.period) / (std::pow(1.0 / b.across, p) - std::pow(1.0 / c.across, p));
  const double T_inf = c.period - C * std::pow(1.0 / c.across, p);
  std::printf("cantilever: observed order %.3f, Richardson limit %.5f s = %.4f x thin-plate theory %.5f s\n",
              p, T_inf, T_inf / T_theory, T_theory);
  // ... and its limit is the thin-plate period within 5 %: theory itself is ~1 % high for
  // H/L = 0.1 (shear and rotary inertia), the amplitude 0.12 L changes it by well under 1 %, and
  // the three-point extrapolation carries a few per cent of its own.
  EXPECT_TRUE(std::isfinite(p)) << "periods not monotone in resolution";
  EXPECT_REL("Richardson-limit period / thin-plate theory", T_inf, T_theory, 0.05);
  // The finest run itself, at the resolution the bound is stated for (20 across by
  // default): within 5 % of thin-plate theory (measured 4.3 %; 6.3 % at 14 across, 9.5 % at 10).
  EXPECT_REL("period at the finest resolution / theory", c.period, T_theory, 0.05);
}

}  // namespace
