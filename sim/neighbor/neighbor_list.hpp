#pragma once
// A half neighbour list: each pair once (row i holds its neighbours j > i) with its kernel values
// W and (dW/dr)/r computed once per step, plus the transpose (for each i, the pairs of rows j < i
// that hold it). Sweeps see every neighbour through for_each_neighbor(): the transposed pairs
// first, then the row, i.e. all neighbours in ascending j (the canonical order), with the geometry
// of the i -> j direction. dx is not stored but recomputed from the positions the list was built
// for (D doubles per pair fetched either way, and the pair arrays are most of the memory); grad W is
// dx (dW/dr)/r, as the search computes it. x_i - x_j = -(x_j - x_i) exactly, so every sum comes
// out bit for bit as over a full list with stored geometry, and no sweep writes to another
// particle (no race, no reduction).
#include <cassert>
#include <cstdint>
#include <type_traits>
#include <vector>

#include "sim/core/balanced_range.hpp"
#include "sim/core/types.hpp"
#include "sim/neighbor/periodic_box.hpp"

namespace sim {

/// One neighbour j of particle i as a sweep sees it.
template <int D>
struct PairView {
  std::uint32_t j;
  std::uint32_t k;  ///< the pair's index in the row arrays (for per-pair values a sweep keeps)
  Vec<D> dx;        ///< x_i - x_j (minimum image on periodic axes)
  double w;         ///< W(r, h), r = |x_i - x_j|
  Vec<D> grad_w;    ///< grad_i W_ij = dW/dr * dx / r
};

template <int D>
struct NeighborList {
  std::vector<std::uint32_t> offset;  ///< the pairs of row i are [offset[i], offset[i+1])
  std::vector<std::uint32_t> j;       ///< the row's neighbour, j > i
  std::vector<double> w;              ///< W(r, h)
  std::vector<double> dw_over_r;      ///< (dW/dr) / r: grad_i W_ij = (x_i - x_j) dw_over_r
  // Transpose: particle j's neighbours i < j are lower_i[lower_offset[j] .. lower_offset[j+1]),
  // ascending, and their pair is lower_pair[...] (an index into the row arrays).
  std::vector<std::uint32_t> lower_offset, lower_i, lower_pair;
  std::vector<std::uint32_t> cursor;  ///< scratch of build_transpose (kept: no allocation per step)

  std::size_t particles() const { return offset.empty() ? 0 : offset.size() - 1; }
  /// Pairs counted in both directions (the neighbour count summed over particles).
  std::size_t pairs() const { return 2 * j.size(); }
  std::uint32_t neighbors(std::size_t i) const {
    return offset[i + 1] - offset[i] + lower_offset[i + 1] - lower_offset[i];
  }
  /// Rows [first, last) of `thread` of `threads` among particles [0, n): of about equal neighbour
  /// counts, the work of a pass (balanced_range).
  std::pair<std::size_t, std::size_t> rows_of(int thread, int threads, std::size_t n) const {
    return balanced_range(n, thread, threads,
                          [this](std::size_t i) { return std::uint64_t{offset[i]} + lower_offset[i] + i; });
  }
  /// Calls f(PairView) for every neighbour of i, in ascending j.
  template <class F>
  [[gnu::always_inline]] void for_each_neighbor(std::size_t i, F&& f) const {
    on_box([&](auto periodic) { visit<decltype(periodic)::value>(i, f); });
  }
  /// Calls f(j, k, dx) for the pairs of row i only (each pair once: for per-pair values).
  template <class F>
  [[gnu::always_inline]] void for_each_row_pair(std::size_t i, F&& f) const {
    on_box([&](auto periodic) { rows<decltype(periodic)::value>(i, f); });
  }
  /// Calls f(i, k, dx) for the neighbours i < j of particle j only (the transpose; dx = x_j - x_i).
  template <class F>
  void for_each_lower_pair(std::size_t j, F&& f) const {
    on_box([&](auto periodic) {
      const Vec<D> xj = x_[j];
      for (std::uint32_t q = lower_offset[j]; q < lower_offset[j + 1]; ++q)
        f(lower_i[q], lower_pair[q], separation<decltype(periodic)::value>(xj, lower_i[q]));
    });
  }
  /// Record the positions and box the pairs are for (every search calls this). The list reads
  /// the positions through this pointer: they must stay alive and unchanged until the next
  /// build (the solver moves particles only between builds).
  void attach(const std::vector<Vec<D>>& positions, const PeriodicBox<D>& b) {
    x_ = positions.data();
    box_ = b;
    periodic_ = b.any();
  }
  /// Bytes held (for the memory report).
  std::size_t bytes() const {
    return (offset.capacity() + j.capacity() + lower_offset.capacity() + lower_i.capacity() +
            lower_pair.capacity() + cursor.capacity()) *
               sizeof(std::uint32_t) +
           (w.capacity() + dw_over_r.capacity()) * sizeof(double);
  }

 private:
  /// Runs body(std::true_type) on a periodic box, body(std::false_type) otherwise: the test is made
  /// once per particle, not per pair (a per-pair branch made the sweeps 20 % slower). The walk is
  /// inlined by force into each pass, so that its sums stay in registers (pair_pass.hpp).
  template <class Body>
  [[gnu::always_inline]] void on_box(Body&& body) const {
    if (periodic_)
      body(std::true_type{});
    else
      body(std::false_type{});
  }
  /// x_i - x_j, minimum image on periodic axes (as the search computed it).
  template <bool Periodic>
  Vec<D> separation(const Vec<D>& xi, std::uint32_t other) const {
    const Vec<D> d = xi - x_[other];
    if constexpr (Periodic) return box_.wrap(d);
    return d;
  }
  template <bool Periodic, class F>
  [[gnu::always_inline]] void visit(std::size_t i, F& f) const {
    assert(x_ && "NeighborList read before a search attached its positions");
    const Vec<D> xi = x_[i];
    auto view = [&](std::uint32_t other, std::uint32_t k) {
      const Vec<D> d = separation<Periodic>(xi, other);
      return PairView<D>{other, k, d, w[k], d * dw_over_r[k]};
    };
    for (std::uint32_t q = lower_offset[i]; q < lower_offset[i + 1]; ++q) f(view(lower_i[q], lower_pair[q]));
    for (std::uint32_t k = offset[i]; k < offset[i + 1]; ++k) f(view(j[k], k));
  }
  template <bool Periodic, class F>
  [[gnu::always_inline]] void rows(std::size_t i, F& f) const {
    assert(x_ && "NeighborList read before a search attached its positions");
    const Vec<D> xi = x_[i];
    for (std::uint32_t k = offset[i]; k < offset[i + 1]; ++k) f(j[k], k, separation<Periodic>(xi, j[k]));
  }
  const Vec<D>* x_ = nullptr;  ///< the positions the list was built for (see attach())
  PeriodicBox<D> box_;         ///< the box their separations wrap in
  bool periodic_ = false;
};

/// resize() for the pair arrays and their scratch, whose every element the caller then overwrites.
/// They are most of the memory, so when n outgrows the capacity the old storage is released before
/// the new one is taken (no copy, and no moment holding both: that moment was the run's peak), and
/// the new capacity leaves a slack of 1/32 (an eighth left up to 12 % of them unused; the library's
/// doubling, up to half) for a pair count that creeps up during a run.
template <class V>
void fit(V& v, std::size_t n) {
  if (n > v.capacity()) {
    V().swap(v);
    v.reserve(n + n / 32);
  }
  v.resize(n);
}

}  // namespace sim
