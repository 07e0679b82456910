// Kernel normalisation (integral of W = 1) and gradient consistency (sum_j V_j (x_j - x_i) (x) grad W = -I)
// on lattices, for both kernels in 2D and 3D.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <cstring>
#include <string>
#include <vector>

#include "sim/kernel/kernels.hpp"
#include "tests/support/tolerance.hpp"

namespace {

template <int D>
void check_lattice_moments(const char* name, double hfac) {
  const double dx = 1.0, h = hfac * dx;
  const auto k = sim::Kernel<D>::make(name, h);
  double sum_w = 0;
  Eigen::Matrix<double, D, D> m = Eigen::Matrix<double, D, D>::Zero();
  const int n = 6;
  if constexpr (D == 2) {
    for (int a = -n; a <= n; ++a)
      for (int b = -n; b <= n; ++b) {
        Eigen::Vector2d r(a * dx, b * dx);
        const double rr = r.norm();
        sum_w += k.w(rr) * dx * dx;
        if (rr > 0) m -= dx * dx * r * (r / rr * k.dw(rr)).transpose();  // r = x_j - x_i
      }
  } else {
    for (int a = -n; a <= n; ++a)
      for (int b = -n; b <= n; ++b)
        for (int c = -n; c <= n; ++c) {
          Eigen::Vector3d r(a * dx, b * dx, c * dx);
          const double rr = r.norm();
          sum_w += k.w(rr) * dx * dx * dx;
          if (rr > 0) m -= dx * dx * dx * r * (r / rr * k.dw(rr)).transpose();
        }
  }
  // Lattice sums: at h = 1.5 dx both kernels reproduce 1 and the identity within 1.5 % on a square
  // lattice (Wendland C2: 0.3 % moments, 0.5 % sum; at 1.3 dx it is 2.6 % short, which is why 1.5 is the
  // default).
  const double tol = std::string(name) == "wendland_c2" ? 6e-3 : 1.5e-2;
  EXPECT_REL("sum V W", sum_w, 1.0, tol) << name << " D=" << D;
  for (int a = 0; a < D; ++a)
    for (int b = 0; b < D; ++b) EXPECT_NEAR(m(a, b), a == b ? 1.0 : 0.0, tol) << name << " moment " << a << b;
}

TEST(Kernel, WendlandNormalisedAndConsistent2D) { check_lattice_moments<2>("wendland_c2", 1.5); }
TEST(Kernel, CubicNormalisedAndConsistent2D) { check_lattice_moments<2>("cubic_spline", 1.5); }
TEST(Kernel, WendlandNormalisedAndConsistent3D) { check_lattice_moments<3>("wendland_c2", 1.5); }
TEST(Kernel, CubicNormalisedAndConsistent3D) { check_lattice_moments<3>("cubic_spline", 1.5); }

TEST(Kernel, DerivativeMatchesFiniteDifference) {
  for (const char* name : {"wendland_c2", "cubic_spline"}) {
    const auto k = sim::Kernel<2>::make(name, 0.7);
    for (double r = 0.05; r < 1.4; r += 0.1) {
      const double e = 1e-6, fd = (k.w(r + e) - k.w(r - e)) / (2 * e);
      EXPECT_NEAR(k.dw(r), fd, 1e-6 * std::abs(k.w(0))) << name << " r=" << r;
    }
    EXPECT_EQ(k.w(1.4), 0.0);
    EXPECT_EQ(k.dw(1.5), 0.0);
  }
}

TEST(Kernel, PairEvaluationMatchesTheSeparateOnes) {
  // The neighbour build uses w_and_dw_over_r; it must agree with w and dw / r on both branches.
  for (const char* name : {"wendland_c2", "cubic_spline"}) {
    const auto k = sim::Kernel<2>::make(name, 0.7);
    for (double r = 0.01; r < 1.5; r += 0.05) {
      double w, g;
      k.w_and_dw_over_r(r, w, g);
      EXPECT_NEAR(w, k.w(r), 1e-13 * k.w(0)) << name << " r=" << r;
      EXPECT_NEAR(g, k.dw(r) / r, 1e-12 * std::abs(k.dw(0.7) / 0.7)) << name << " r=" << r;
    }
  }
}

TEST(Kernel, ValuesFromSquaresAreThePairEvaluationBitForBit) {
  // The neighbour search's loop over a block of pairs (from r^2, the branches as selects) against
  // w_and_dw_over_r pair by pair: r = 0, the cubic spline's joint q = 1, just inside and at the
  // support (q = 2 gives 0), a NaN (NaN out), and a sweep. (The search's own build of it, vectorised, is
  // compared with this function in CellList.HalfListShowsEveryNeighbourWithItsOwnGeometry.)
  const double h = 0.7;
  std::vector<double> r = {0.0, h, std::nextafter(h, 0.0), std::nextafter(2 * h, 0.0), 2 * h, std::nan("")};
  for (double x = 0.013; x < 2 * h; x += 0.021) r.push_back(x);
  for (const char* name : {"wendland_c2", "cubic_spline"}) {
    const auto k = sim::Kernel<2>::make(name, h);
    std::vector<double> w(r.size()), dw(r.size());
    for (std::size_t q = 0; q < r.size(); ++q) w[q] = r[q] * r[q];
    k.w_and_dw_over_r_of_squares(w.data(), dw.data(), w.size());
    for (std::size_t q = 0; q < r.size(); ++q) {
      double w1, dw1;
      k.w_and_dw_over_r(std::sqrt(r[q] * r[q]), w1, dw1);
      EXPECT_EQ(std::memcmp(&w[q], &w1, sizeof(double)), 0) << name << " r=" << r[q];
      EXPECT_EQ(std::memcmp(&dw[q], &dw1, sizeof(double)), 0) << name << " r=" << r[q];
    }
    EXPECT_EQ(w[4], 0.0) << name << ": r = 2h is outside";
    EXPECT_EQ(dw[4], 0.0) << name;
    EXPECT_GT(w[3], 0.0) << name << ": just inside";
  }
}

TEST(Kernel, RadialIntegralIsOne) {
  // Continuous normalisation: 2 pi int_0^2h W r dr = 1 (2D), 4 pi int W r^2 dr = 1 (3D).
  for (const char* name : {"wendland_c2", "cubic_spline"}) {
    const auto k2 = sim::Kernel<2>::make(name, 1.0);
    const auto k3 = sim::Kernel<3>::make(name, 1.0);
    double s2 = 0, s3 = 0;
    const int n = 200000;
    const double dr = 2.0 / n;
    for (int i = 0; i < n; ++i) {
      const double r = (i + 0.5) * dr;
      s2 += 2 * M_PI * r * k2.w(r) * dr;
      s3 += 4 * M_PI * r * r * k3.w(r) * dr;
    }
    EXPECT_REL("2D integral", s2, 1.0, 1e-6) << name;
    EXPECT_REL("3D integral", s3, 1.0, 1e-6) << name;
  }
}

}  // namespace
