#pragma once
// Contiguous ranges of rows of about equal work, one a thread. The pair loops' work is not even
// in the particles: where a body is compressed (the impact face) a particle has more neighbours.
// Cut into equal numbers of particles, the paper disc's first thread walked 17 % more instructions
// than the second (callgrind, 2 threads; docs/performance-notes.md, "Session of 2026-12-25"). A
// row's sum does not depend on which thread walks it, so the cut changes no bit.
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <ranges>
#include <utility>

namespace sim {

/// Rows [first, last) of `thread` of `threads` over rows [0, n), where before(i) is the work of
/// rows [0, i) (non-decreasing, before(0) = 0): the cuts are where the work before them first
/// reaches thread / threads of the whole.
template <class Before>
std::pair<std::size_t, std::size_t> balanced_range(std::size_t n, int thread, int threads, Before&& before) {
  if (n == 0) return {0, 0};
  const std::uint64_t total = before(n);
  auto cut = [&](int t) -> std::size_t {
    if (t <= 0) return 0;
    if (t >= threads) return n;
    const std::uint64_t target = total * static_cast<std::uint64_t>(t) / static_cast<std::uint64_t>(threads);
    // The first i with before(i) >= target.
    return *std::ranges::partition_point(std::views::iota(std::size_t{0}, n), [&](std::size_t i) {
      return static_cast<std::uint64_t>(before(i)) < target;
    });
  };
  return {cut(thread), cut(thread + 1)};
}

/// balanced_range() for rows of a CSR array (offset[i]: the entries of rows [0, i)), each row
/// counted one entry more for the work it has whatever its entries.
inline std::pair<std::size_t, std::size_t> balanced_rows(const std::uint32_t* offset, std::size_t n,
                                                         int thread, int threads) {
  return balanced_range(n, thread, threads, [offset](std::size_t i) { return std::uint64_t{offset[i]} + i; });
}

}  // namespace sim
