#pragma once
// Seed statistics of a study: the mean of replicate runs with its 95 % interval (Student t), and
// the difference of two means with its interval (Welch's unequal-variance t). The replicates are
// runs that differ only in their flaw seed, so the interval is the seed scatter's, not the
// discretisation error's.
#include <cstddef>
#include <optional>
#include <vector>

namespace analysis {

inline constexpr double kStudyConfidence = 0.95;

struct MeanInterval {
  double mean = 0.0;
  std::size_t n = 0;
  std::optional<double> sd;          ///< sample standard deviation (n - 1), n >= 2
  std::optional<double> half_width;  ///< t_{0.975, n-1} sd / sqrt(n); none for one run: "no interval"
};

/// Throws std::invalid_argument for no values.
MeanInterval mean_interval(const std::vector<double>& values, double confidence = kStudyConfidence);

struct Difference {
  double value = 0.0;                ///< mean(b) - mean(a)
  std::optional<double> half_width;  ///< Welch: t_{0.975, nu} sqrt(s_a^2/n_a + s_b^2/n_b)
  std::optional<double> dof;         ///< Welch-Satterthwaite nu
  /// The interval excludes 0: the difference exceeds the seed scatter.
  bool exceeds_scatter() const { return half_width && (value - *half_width > 0 || value + *half_width < 0); }
};

/// b - a. The interval needs two values on each side; when both spreads are 0 the interval is 0
/// wide (identical replicates: any non-zero difference exceeds the scatter).
Difference welch_difference(const std::vector<double>& a, const std::vector<double>& b,
                            double confidence = kStudyConfidence);

/// The two-sided Student t quantile t_{(1+confidence)/2, dof}.
double student_t(double confidence, double dof);

}  // namespace analysis
