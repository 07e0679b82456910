#pragma once
// The work of the step's three neighbour passes with all of the paper's physics on (2D and 3D), for
// the roofline of docs/performance.md: floating-point operations and compulsory bytes per step.
//
// Flops are counted by hand from the pair functions (sim/terms/*.hpp); an add, multiply, divide,
// square root, min or max counts one. A visit is one neighbour j of one particle i (each pair is
// visited from both sides); a row pair is each pair once. Making the PairView (dx = x_i - x_j,
// grad W = dx (dW/dr)/r) is 4 flops a visit.
//
// Compulsory bytes are what the pass must move if every array it touches streams through the
// memory once (each neighbour's particle data then comes from cache, as it does on a lattice in
// row order: a particle's neighbours are its neighbours' neighbours). They are a lower bound on the
// memory traffic; with them a pass's arithmetic intensity is an upper bound.
#include <string>
#include <vector>

#include "sim/solver.hpp"

namespace bench {

struct PassWork {
  std::string part;  ///< the name in Solver::time_by_part()
  double flops = 0;  ///< per step
  double bytes = 0;  ///< compulsory, per step
};

/// Counted flops of one visit or one particle, per pass and dimension (see the file comment).
template <int D>
struct PassCounts;
template <>
struct PassCounts<2> {
  // B_i: m_j dx (2), outer product (4), sum (4); per particle the division by rho (4), the
  // smallest singular value (13) and the inverse (7).
  static constexpr double b_visit = 4 + 10, b_particle = 24;
  // Pi_ij once per row pair: dx (2), r (4), v_ij . dx (5, with the test), mu (4), c_ij and rho_ij
  // (4), Pi (6), mu_max (1). Counted as if every pair approached: receding pairs stop after the
  // test (an upper bound; about half the pairs recede in an impact).
  static constexpr double pi_pair = 26;
  // Momentum m_j ((s_i + s_j) grad W) (4 + 6 + 2 + 2), viscosity - m_j Pi_ij grad W (1 + 2 + 2),
  // artificial stress m_j f^n ((R_i + R_j) grad W), f = W / W(dx) (1 + 2 + 4 + 6 + 1 + 2 + 2).
  static constexpr double forces_visit = 4 + 14 + 5 + 18;
  // Continuity m_j (v_i - v_j) . grad W (2 + 3 + 1 + 1), velocity gradient m_j (v_j - v_i) (x)
  // grad W (2 + 2 + 4 + 4); per particle grad v / rho B (4 + 12), the Jaumann rate (about 60) and
  // S += dt dS/dt (18).
  static constexpr double rates_visit = 4 + 7 + 12, rates_particle = 94;
};
template <>
struct PassCounts<3> {
  // B_i: 3 + 9 + 9 a visit; per particle /rho (9), the smallest singular value (M^T M 45 and the
  // closed-form eigenvalues, about 60) and the inverse (about 45).
  static constexpr double b_visit = 6 + 21, b_particle = 159;
  static constexpr double pi_pair = 33;  // as in 2D with 3-vectors
  // Momentum 9 + 15 + 3 + 3, viscosity 1 + 3 + 3, artificial stress 1 + 2 + 9 + 15 + 1 + 3 + 3.
  static constexpr double forces_visit = 6 + 30 + 7 + 34;
  // Continuity 3 + 5 + 1 + 1, velocity gradient 3 + 3 + 9 + 9; per particle grad v / rho B
  // (9 + 45), the Jaumann rate (about 160), S += dt dS/dt (18).
  static constexpr double rates_visit = 6 + 10 + 24, rates_particle = 232;
};

template <int D>
std::vector<PassWork> pass_work(const sim::Solver<D>& solver) {
  using C = PassCounts<D>;
  const auto& nl = solver.pairs();
  const double n = double(solver.particles().size());
  const double rows = double(nl.j.size());  // pairs, each once
  const double visits = 2 * rows;
  // The neighbour list a full walk reads: row j, W, dW/dr / r (4 + 8 + 8 B a pair), the transpose's
  // lower_i and lower_pair (4 + 4 B a pair), both offset arrays (8 B a particle).
  const double walk_bytes = 28 * rows + 8 * n;
  // Bytes of a vector, a D x D matrix, the stored S (sim::StressTensor: 5 numbers in 2D) and a double.
  const double vec = 8 * D, matd = 8 * D * D, stress = double(sizeof(sim::StressTensor<D>)), scalar = 8;
  return {
      // reads x, m, rho; writes B
      {"elasticity", visits * C::b_visit + n * C::b_particle, walk_bytes + n * (vec + 2 * scalar + matd)},
      // Pi_ij formed once a pair in the pass (a block of rows just before the block is walked, the
      // values kept in a ring that stays in cache); reads x, m, s, R and, for Pi, v, rho, c; writes a
      {"forces pass", visits * C::forces_visit + rows * C::pi_pair,
       walk_bytes + n * (vec + scalar + matd + matd + vec) + n * (vec + 2 * scalar)},
      // reads x, v, m, rho, B, S; writes drho, S
      {"rates pass", visits * C::rates_visit + n * C::rates_particle,
       walk_bytes + n * (2 * vec + 2 * scalar + matd + 2 * stress + scalar)},
  };
}

}  // namespace bench
