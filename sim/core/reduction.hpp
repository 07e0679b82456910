#pragma once
// Combines the values each process computed over its own particles into the value over all of them
// (sim/parallel implements it over MPI). Alone, a value is already the global one. Terms sum over
// their owned particles and reduce; sums that must not depend on the spread use
// reproducible_sum (sim/core/reproducible_sum.hpp).
namespace sim {

class Reduction {
 public:
  virtual ~Reduction() = default;
  virtual double sum(double local) const { return local; }
  virtual double min(double local) const { return local; }
  virtual double max(double local) const { return local; }
  /// The reduction of a run on one process.
  static const Reduction& alone() {
    static const Reduction r;
    return r;
  }
};

}  // namespace sim
