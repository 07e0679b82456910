#include "analysis/statistics/seed_interval.hpp"

#include <boost/math/distributions/students_t.hpp>
#include <cmath>
#include <stdexcept>

#include "analysis/convergence/order.hpp"

namespace analysis {

double student_t(double confidence, double dof) {
  const boost::math::students_t dist(dof);
  return boost::math::quantile(dist, 0.5 + confidence / 2);
}

MeanInterval mean_interval(const std::vector<double>& v, double confidence) {
  if (v.empty()) throw std::invalid_argument("mean_interval of no values");
  const auto ms = convergence::mean_spread(v);
  MeanInterval m;
  m.mean = ms.mean;
  m.n = v.size();
  m.sd = ms.spread;
  if (m.sd) m.half_width = student_t(confidence, double(m.n - 1)) * *m.sd / std::sqrt(double(m.n));
  return m;
}

Difference welch_difference(const std::vector<double>& a, const std::vector<double>& b, double confidence) {
  const MeanInterval ma = mean_interval(a), mb = mean_interval(b);
  Difference d;
  d.value = mb.mean - ma.mean;
  if (!ma.sd || !mb.sd) return d;
  const double va = *ma.sd * *ma.sd / double(ma.n), vb = *mb.sd * *mb.sd / double(mb.n);
  if (va + vb == 0) {
    d.half_width = 0.0;
    return d;
  }
  d.dof = (va + vb) * (va + vb) / (va * va / double(ma.n - 1) + vb * vb / double(mb.n - 1));
  d.half_width = student_t(confidence, *d.dof) * std::sqrt(va + vb);
  return d;
}

}  // namespace analysis
