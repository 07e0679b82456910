#pragma once
// One neighbour walk for several terms (a fused pass), knowing no physics. A term's share of a
// pass is a small value type, its pair function, in the term's own file (as SWIFT's
// runner_iact_* functions):
//   struct Sum { ... };                          what particle i sums over its neighbours
//   void add(const Particles<D>&, std::size_t i, const PairView<D>&, Sum&)
//                                                one neighbour's contribution (reads only)
//   void store(Particles<D>&, std::size_t i, const Sum&)    writes particle i's result
// Every term reads the particles through the one reference the walk gives it, so that a
// neighbour's value two terms read (m_j, v_j) is loaded once: with a pointer in each term's
// struct the compiler cannot know they are the same arrays.
// Every term keeps its own Sum, and stores run in the order the terms are given: each particle's
// result is the same bits as when every term walked the neighbours alone, one pass per term.
// No pair function may read what a store of the same pass writes. Work that is symmetric in the
// pair (the viscous Pi_ij) is cheaper once per pair than twice inside the walk (formed on both
// sides, the paper disc's steps took 17 % longer; docs/performance-notes.md, "Session of
// 2026-12-18 (sixth)"): viscosity forms it for a block of rows just before the block is walked
// (before_rows below). Every add(), and the walk's lambdas, are inlined by force: in 3D GCC kept
// momentum's add() or the rates walk's body out of line, a call per visit
// (docs/performance-notes.md, 2026-12-18).
#include <omp.h>

#include <algorithm>
#include <optional>
#include <tuple>
#include <utility>
#include <variant>

#include "sim/core/types.hpp"
#include "sim/neighbor/neighbor_list.hpp"
#include "sim/particles/particles.hpp"

namespace sim {

/// Rows a thread walks as one block: a pair function's before_rows() runs on a block just before
/// the block's neighbours are walked, so what it forms is still in the L1 cache.
inline constexpr std::size_t kRowBlock = 64;

namespace detail {
/// A pair function may keep state for the rows one thread walks (viscosity keeps the Pi_ij it has
/// formed): each thread walks with its own copy, and calls begin(pairs, thread, first, last, p)
/// before its rows [first, last), before_rows(p, b, e) before the neighbours of each block of rows
/// [b, e) and end(thread) after its rows, where the type has them. (The copies also let the
/// compiler keep a pair function's members in registers: the rates pass ran 12 % fewer
/// instructions with them.)
template <int D, class T>
void begin_rows(T& t, const NeighborList<D>& pairs, int thread, std::size_t first, std::size_t last,
                const Particles<D>& p) {
  if constexpr (requires { t.begin(pairs, thread, first, last, p); }) t.begin(pairs, thread, first, last, p);
}
template <int D, class T>
void before_rows(T& t, const Particles<D>& p, std::size_t b, std::size_t e) {
  if constexpr (requires { t.before_rows(p, b, e); }) t.before_rows(p, b, e);
}
template <class T>
void end_rows(T& t, int thread) {
  if constexpr (requires { t.end(thread); }) t.end(thread);
}

template <int D, std::size_t... K, class... Terms>
void gather(const NeighborList<D>& pairs, Particles<D>& p, std::size_t n, std::index_sequence<K...>,
            const Terms&... terms) {
  const Particles<D>& in = p;
#pragma omp parallel if (n >= kMinParallelParticles)
  {
    // One contiguous range of rows a thread, of about equal neighbour counts.
    const int thread = omp_get_thread_num(), threads = omp_get_num_threads();
    const auto [first, last] = pairs.rows_of(thread, threads, n);
    std::tuple<Terms...> mine(terms...);
    (begin_rows<D>(std::get<K>(mine), pairs, thread, first, last, in), ...);
    for (std::size_t b = first; b < last; b += kRowBlock) {
      const std::size_t e = std::min(last, b + kRowBlock);
      (before_rows<D>(std::get<K>(mine), in, b, e), ...);
      for (std::size_t i = b; i < e; ++i) {
        std::tuple<typename Terms::Sum...> sums;
        pairs.for_each_neighbor(
            i, [&](const PairView<D>& q) __attribute__((always_inline)) {
              (std::get<K>(mine).add(in, i, q, std::get<K>(sums)), ...);
            });
        (std::get<K>(mine).store(p, i, std::get<K>(sums)), ...);
      }
    }
    (end_rows(std::get<K>(mine), thread), ...);
  }
}
}  // namespace detail

/// Walks the neighbours of particles [0, n) of p once, calling every term's add() for each
/// neighbour and then every term's store(), in argument order.
template <int D, class... Terms>
void gather(const NeighborList<D>& pairs, Particles<D>& p, std::size_t n, const Terms&... terms) {
  detail::gather<D>(pairs, p, n, std::index_sequence_for<Terms...>{}, terms...);
}

/// Calls f(terms...) with the pair function of every term the scene chose (an engaged optional),
/// in argument order. Each combination is its own instantiation, chosen once per pass: a term
/// left out costs nothing in the walk.
template <class F, class... Chosen>
void compose(F&& f, std::tuple<Chosen...> chosen) {
  std::apply(f, chosen);
}
template <class F, class... Chosen, class T, class... Rest>
void compose(F&& f, std::tuple<Chosen...> chosen, const std::optional<T>& next,
             const std::optional<Rest>&... rest) {
  if (next)
    compose(f, std::tuple_cat(chosen, std::tuple<T>(*next)), rest...);
  else
    compose(f, chosen, rest...);
}
/// A term whose pair function has several forms the scene chooses between (a variant, e.g. artificial
/// stress's f^n): each form is its own instantiation too, chosen here, once per pass.
template <class F, class... Chosen, class... Forms, class... Rest>
void compose(F&& f, std::tuple<Chosen...> chosen, const std::optional<std::variant<Forms...>>& next,
             const std::optional<Rest>&... rest) {
  if (!next) return compose(f, chosen, rest...);
  std::visit([&](const auto& form) { compose(f, std::tuple_cat(chosen, std::tuple(form)), rest...); }, *next);
}

}  // namespace sim
