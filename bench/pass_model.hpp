#pragma once
// The work of the step's four neighbour passes on the paper disc (2D, all of its physics on), for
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

inline std::vector<PassWork> pass_work(const sim::Solver<2>& solver) {
  const auto& nl = solver.pairs();
  const double n = double(solver.particles().size());
  const double rows = double(nl.j.size());  // pairs, each once
  const double visits = 2 * rows;
  // The neighbour list a full walk reads: row j, W, dW/dr / r (4 + 8 + 8 B a pair), the transpose's
  // lower_i and lower_pair (4 + 4 B a pair), both offset arrays (8 B a particle).
  const double walk_bytes = 28 * rows + 8 * n;
  const double vec = 16, mat2 = 32, mat3 = 72, scalar = 8;  // bytes of a 2-vector, 2x2, 3x3, double
  return {
      // B_i = (sum_j m_j (x_j - x_i) (x) grad W / rho_i)^-1: m_j dx (2), outer product (4), sum (4);
      // per particle the division by rho (4), the smallest singular value (13) and the inverse (7).
      {"elasticity", visits * (4 + 10) + n * 24, walk_bytes + n * (vec + 2 * scalar + mat2)},
      // Pi_ij once per row pair: dx (2), r (4), v_ij . dx (5, with the min), mu (4), c_ij and
      // rho_ij (4), Pi (6), mu_max (1). Reads the row j and writes Pi (8 B a pair).
      {"artificial_viscosity", rows * 26, rows * (4 + 8) + 4 * n + n * (2 * vec + 2 * scalar)},
      // Momentum m_j ((s_i + s_j) grad W) (4 + 6 + 2 + 2), viscosity - m_j Pi_ij grad W (1 + 2 + 2),
      // artificial stress m_j f^n ((R_i + R_j) grad W), f = W / W(dx) (1 + 2 + 4 + 6 + 1 + 2 + 2).
      // Reads Pi (8 B a pair), x, m, s, R; writes a.
      {"forces pass", visits * (4 + 14 + 5 + 18),
       walk_bytes + 8 * rows + n * (vec + scalar + mat2 + mat2 + vec)},
      // Continuity m_j (v_i - v_j) . grad W (2 + 3 + 1 + 1), velocity gradient
      // m_j (v_j - v_i) (x) grad W (2 + 2 + 4 + 4); per particle grad v / rho B (4 + 12), the
      // Jaumann rate (about 60) and S += dt dS/dt (18). Reads x, v, m, rho, B, S; writes drho, S.
      {"rates pass", visits * (4 + 7 + 12) + n * 94,
       walk_bytes + n * (2 * vec + 2 * scalar + mat2 + 2 * mat3 + scalar)},
  };
}

}  // namespace bench
