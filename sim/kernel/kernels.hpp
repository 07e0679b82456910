#pragma once
// SPH smoothing kernels. Both have compact support 2h; q = r / h.
// w(r, h) is the kernel value, dw(r, h) = dW/dr (<= 0). Normalisation constants per dimension.
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

namespace sim {

/// Wendland C2 (Wendland 1995; Dehnen & Aly 2012 form), support 2h. Defined for D = 2, 3.
template <int D>
struct WendlandC2 {
  static constexpr double support_factor = 2.0;
  static constexpr double norm(double h) {
    if constexpr (D == 2)
      return 7.0 / (4.0 * std::numbers::pi * h * h);
    else
      return 21.0 / (16.0 * std::numbers::pi * h * h * h);
  }
  double w(double r, double h) const {
    const double q = r / h;
    if (q >= 2.0) return 0.0;
    const double t = 1.0 - 0.5 * q;
    return norm(h) * t * t * t * t * (2.0 * q + 1.0);
  }
  double dw(double r, double h) const {
    const double q = r / h;
    if (q >= 2.0) return 0.0;
    const double t = 1.0 - 0.5 * q;
    return norm(h) / h * (-5.0 * q) * t * t * t;
  }
};

/// Cubic B-spline (Monaghan & Lattanzio 1985), support 2h; Gray et al. 2001 use it.
template <int D>
struct CubicSpline {
  static constexpr double support_factor = 2.0;
  static constexpr double norm(double h) {
    if constexpr (D == 2)
      return 10.0 / (7.0 * std::numbers::pi * h * h);
    else
      return 1.0 / (std::numbers::pi * h * h * h);
  }
  double w(double r, double h) const {
    const double q = r / h;
    if (q >= 2.0) return 0.0;
    if (q < 1.0) return norm(h) * (1.0 - 1.5 * q * q + 0.75 * q * q * q);
    const double t = 2.0 - q;
    return norm(h) * 0.25 * t * t * t;
  }
  double dw(double r, double h) const {
    const double q = r / h;
    if (q >= 2.0) return 0.0;
    if (q < 1.0) return norm(h) / h * (-3.0 * q + 2.25 * q * q);
    const double t = 2.0 - q;
    return norm(h) / h * (-0.75 * t * t);
  }
};

/// Runtime-chosen kernel with h fixed at set-up; normalisation and 1/h are precomputed because the
/// neighbour build evaluates w and dw for every pair of every step.
template <int D>
struct Kernel {
  enum class Kind { wendland_c2, cubic_spline } kind = Kind::wendland_c2;
  double h = 0.0;

  static Kernel make(const std::string& name, double h) {
    Kernel k;
    k.h = h;
    k.inv_h_ = 1.0 / h;
    if (name == "wendland_c2") {
      k.kind = Kind::wendland_c2;
      k.norm_ = WendlandC2<D>::norm(h);
    } else if (name == "cubic_spline") {
      k.kind = Kind::cubic_spline;
      k.norm_ = CubicSpline<D>::norm(h);
    } else {
      throw std::invalid_argument("unknown kernel " + name);
    }
    return k;
  }
  double support() const { return 2.0 * h; }
  double w(double r) const {
    const double q = r * inv_h_;
    if (q >= 2.0) return 0.0;
    if (kind == Kind::wendland_c2) {
      const double t = 1.0 - 0.5 * q, t2 = t * t;
      return norm_ * t2 * t2 * (2.0 * q + 1.0);
    }
    if (q < 1.0) return norm_ * (1.0 - 1.5 * q * q + 0.75 * q * q * q);
    const double t = 2.0 - q;
    return norm_ * 0.25 * t * t * t;
  }
  double dw(double r) const {
    const double q = r * inv_h_;
    if (q >= 2.0) return 0.0;
    if (kind == Kind::wendland_c2) {
      const double t = 1.0 - 0.5 * q;
      return norm_ * inv_h_ * (-5.0 * q) * t * t * t;
    }
    if (q < 1.0) return norm_ * inv_h_ * (-3.0 * q + 2.25 * q * q);
    const double t = 2.0 - q;
    return norm_ * inv_h_ * (-0.75 * t * t);
  }
  /// W(r) and (dW/dr) / r together, for the pair geometry grad W = (dW/dr / r) dx. In the inner
  /// branch the 1/r cancels (no division, finite at r = 0).
  void w_and_dw_over_r(double r, double& w, double& dw_over_r) const {
    const double q = r * inv_h_;
    if (q >= 2.0) {
      w = dw_over_r = 0.0;
      return;
    }
    if (kind == Kind::wendland_c2)
      wendland(q, norm_, inv_h_, w, dw_over_r);
    else if (q < 1.0)
      cubic_inner(q, norm_, inv_h_, w, dw_over_r);
    else
      cubic_outer(q, r, norm_, inv_h_, w, dw_over_r);
  }
  /// w_and_dw_over_r() of n pairs from their squared distances, which w holds on entry: the same
  /// bits, with the branches as selects so that the loop runs in the vector units (the neighbour
  /// search evaluates it for every pair of every step). The constants are taken into locals: a
  /// store into w could otherwise alias them.
  void w_and_dw_over_r_of_squares(double* w, double* dw_over_r, std::size_t n) const {
    const double norm = norm_, inv_h = inv_h_;
    for (std::size_t k = 0; k < n; ++k) {
      const double r = std::sqrt(w[k]), q = r * inv_h;
      double w_in, dw_in, w_out = 0, dw_out = 0;
      if (kind == Kind::wendland_c2) {  // the same each pair: GCC takes it out of the loop
        wendland(q, norm, inv_h, w_in, dw_in);
      } else {
        cubic_inner(q, norm, inv_h, w_in, dw_in);
        cubic_outer(q, r, norm, inv_h, w_out, dw_out);
        const bool inner = q < 1.0;
        w_in = inner ? w_in : w_out;
        dw_in = inner ? dw_in : dw_out;
      }
      const bool outside = q >= 2.0;  // not q < 2: a NaN stays NaN, as in w_and_dw_over_r
      w[k] = outside ? 0.0 : w_in;
      dw_over_r[k] = outside ? 0.0 : dw_in;
    }
  }

 private:
  // Each branch's formula once, for the pair evaluation and its block form.
  static void wendland(double q, double norm, double inv_h, double& w, double& dw_over_r) {
    const double t = 1.0 - 0.5 * q, t3 = t * t * t;
    w = norm * t3 * t * (2.0 * q + 1.0);
    dw_over_r = -5.0 * norm * inv_h * inv_h * t3;
  }
  /// q < 1; the 1/r cancels (no division, finite at r = 0).
  static void cubic_inner(double q, double norm, double inv_h, double& w, double& dw_over_r) {
    w = norm * (1.0 - 1.5 * q * q + 0.75 * q * q * q);
    dw_over_r = norm * inv_h * inv_h * (-3.0 + 2.25 * q);
  }
  static void cubic_outer(double q, double r, double norm, double inv_h, double& w, double& dw_over_r) {
    const double t = 2.0 - q;
    w = norm * 0.25 * t * t * t;
    dw_over_r = norm * inv_h * (-0.75 * t * t) / r;
  }
  double norm_ = 0.0, inv_h_ = 0.0;
};

}  // namespace sim
