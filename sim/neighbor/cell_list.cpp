#include "sim/neighbor/cell_list.hpp"

#include <omp.h>

#include <algorithm>
#include <array>
#include <limits>
#include <stdexcept>

namespace sim {
namespace {

/// Rows whose kernel values fill_pairs evaluates in one vector loop (about 830 pairs, 13 KB, in 2D).
constexpr std::size_t kFillBlock = 64;

template <int D>
void resize_pairs(NeighborList<D>& out, std::size_t n) {
  fit(out.j, n);
  fit(out.w, n);
  fit(out.dw_over_r, n);
}

}  // namespace

template <int D>
void build_transpose(NeighborList<D>& out, const std::vector<std::uint32_t>& row_order) {
  const std::size_t n = out.particles();
  const std::size_t pairs = out.j.size();
  out.lower_offset.assign(n + 1, 0);
  fit(out.lower_i, pairs);
  fit(out.lower_pair, pairs);
  // A counting sort by j, in parallel over contiguous blocks of rows: each block counts its pairs per
  // j, and its cursors start after the earlier blocks' pairs. Within each j the pairs then come in
  // ascending row order, whatever the number of blocks.
  // At most 8 blocks: the scratch is blocks x n counters and their prefix is serial, so more
  // blocks would cost memory and serial time on a many-core machine for little gain.
  const int blocks = n >= kMinParallelParticles ? std::min(omp_get_max_threads(), 8) : 1;
  fit(out.cursor, static_cast<std::size_t>(blocks) * n);
#pragma omp parallel num_threads(blocks)
  {
    const std::size_t b = static_cast<std::size_t>(omp_get_thread_num()),
                      used = static_cast<std::size_t>(omp_get_num_threads());
    // Blocks of about equal pair counts (balanced_rows); in id order (ghosts), of equal row counts.
    const bool reordered = !row_order.empty();
    auto row = [&](std::size_t pos) -> std::size_t { return reordered ? row_order[pos] : pos; };
    const auto [lo, hi] =
        reordered ? std::pair<std::size_t, std::size_t>(n * b / used, n * (b + 1) / used)
                  : balanced_rows(out.offset.data(), n, static_cast<int>(b), static_cast<int>(used));
    std::uint32_t* cursor = out.cursor.data() + b * n;
    std::fill(cursor, cursor + n, 0u);  // each block clears its own counters
    for (std::size_t pos = lo; pos < hi; ++pos)
      for (std::uint32_t k = out.offset[row(pos)]; k < out.offset[row(pos) + 1]; ++k) ++cursor[out.j[k]];
#pragma omp barrier
#pragma omp single
    {  // serial, n x blocks additions: cheaper than the two barriers a parallel version needs
      std::uint32_t next = 0;
      for (std::size_t j = 0; j < n; ++j) {
        out.lower_offset[j] = next;
        for (std::size_t c = 0; c < used; ++c) {
          const std::uint32_t count = out.cursor[c * n + j];
          out.cursor[c * n + j] = next;
          next += count;
        }
      }
      out.lower_offset[n] = next;
    }
    for (std::size_t pos = lo; pos < hi; ++pos) {
      const std::size_t i = row(pos);
      for (std::uint32_t k = out.offset[i]; k < out.offset[i + 1]; ++k) {
        const std::uint32_t at = cursor[out.j[k]]++;
        out.lower_i[at] = static_cast<std::uint32_t>(i);
        out.lower_pair[at] = k;
      }
    }
  }
}

template <int D>
void CellList<D>::find(const std::vector<Vec<D>>& x, double radius, PairIndex& out,
                       const GhostLayout& layout) {
  const std::size_t n = x.size();
  out.offset.assign(n + 1, 0);
  out.key.clear();
  out.by_key.clear();
  if (n == 0) {
    out.j.clear();
    return;
  }
  // With ghosts, the id order (a sort: it runs only when the candidates are searched).
  const bool by_id = layout.any(n);
  const std::size_t owned = by_id ? layout.owned : n;
  if (by_id) {
    out.by_key.resize(n);
    for (std::size_t i = 0; i < n; ++i) out.by_key[i] = static_cast<std::uint32_t>(i);
    std::sort(out.by_key.begin(), out.by_key.end(),
              [&](std::uint32_t a, std::uint32_t b) { return layout.id[a] < layout.id[b]; });
    out.key.resize(n);
    for (std::size_t r = 0; r < n; ++r) out.key[out.by_key[r]] = static_cast<std::uint32_t>(r);
  }
  // Each pair once, in the row of its lower index (lower id with ghosts; no pair of two ghosts).
  auto in_row_of = [&](std::size_t i, std::uint32_t j) {
    if (!by_id) return j > i;
    return out.key[j] > out.key[i] && (i < owned || j < owned);
  };

  // Grid: the periodic box on periodic axes, the particles' bounding box elsewhere.
  std::array<double, D> lo{}, cell{};
  std::array<long, D> ncell{};
  for (int a = 0; a < D; ++a) {
    double mn = std::numeric_limits<double>::max(), mx = -mn;
    for (const auto& p : x) {
      mn = std::min(mn, p[a]);
      mx = std::max(mx, p[a]);
    }
    if (box_.periodic[a]) {
      mn = box_.min[a];
      mx = box_.max[a];
    }
    const double extent = std::max(mx - mn, 0.0);
    // Minimum image needs every neighbour's nearest copy to be its only copy inside the radius.
    if (box_.periodic[a] && extent < 2.0 * radius)
      throw std::invalid_argument("periodic box axis " + std::to_string(a) + " is " + std::to_string(extent) +
                                  " m wide, less than twice the search radius " + std::to_string(radius) +
                                  " m");
    ncell[a] = std::max<long>(1, static_cast<long>(extent / radius));
    if (!box_.periodic[a]) ncell[a] = std::min<long>(ncell[a] + 1, 1 << 20);
    cell[a] = box_.periodic[a] ? extent / ncell[a] : radius;
    lo[a] = mn;
  }
  long total = 1;
  for (int a = 0; a < D; ++a) total *= ncell[a];
  if (total > static_cast<long>(64 * n + 1024))
    throw NeighborSearchError(
        "neighbour grid too large: the particles spread over " + std::to_string(total) + " cells of " +
        std::to_string(radius) + " m for " + std::to_string(n) +
        " particles (debris far from the body: a smaller domain.escape_margin stops such a run earlier)");

  auto cell_coord = [&](const Vec<D>& p, int a) {
    long c = static_cast<long>(std::floor((p[a] - lo[a]) / cell[a]));
    return std::clamp<long>(c, 0, ncell[a] - 1);
  };
  auto linear = [&](const std::array<long, D>& c) {
    long idx = 0;
    for (int a = D - 1; a >= 0; --a) idx = idx * ncell[a] + c[a];
    return idx;
  };

  // Counting sort of particles by cell (stable: index order within a cell).
  cell_of_.resize(n);
  cell_start_.assign(total + 1, 0);
  for (std::size_t i = 0; i < n; ++i) {
    std::array<long, D> c;
    for (int a = 0; a < D; ++a) c[a] = cell_coord(x[i], a);
    cell_of_[i] = static_cast<std::uint32_t>(linear(c));
    ++cell_start_[cell_of_[i] + 1];
  }
  for (long c = 0; c < total; ++c) cell_start_[c + 1] += cell_start_[c];
  sorted_.resize(n);
  {
    cursor_.assign(cell_start_.begin(), cell_start_.end() - 1);
    for (std::size_t i = 0; i < n; ++i) sorted_[cursor_[cell_of_[i]]++] = static_cast<std::uint32_t>(i);
  }

  // Neighbour cell offsets per axis, deduplicated when a periodic axis has fewer than 3 cells.
  auto for_each_candidate = [&](std::size_t i, auto&& visit) {
    std::array<long, D> c;
    for (int a = 0; a < D; ++a) c[a] = cell_coord(x[i], a);
    std::array<std::array<long, 3>, D> axis_cells;
    std::array<int, D> axis_count;
    for (int a = 0; a < D; ++a) {
      int k = 0;
      for (long o = -1; o <= 1; ++o) {
        long cc = c[a] + o;
        if (box_.periodic[a])
          cc = (cc % ncell[a] + ncell[a]) % ncell[a];
        else if (cc < 0 || cc >= ncell[a])
          continue;
        bool seen = false;
        for (int q = 0; q < k; ++q) seen |= axis_cells[a][q] == cc;
        if (!seen) axis_cells[a][k++] = cc;
      }
      axis_count[a] = k;
    }
    std::array<int, D> it{};
    while (true) {
      std::array<long, D> nc;
      for (int a = 0; a < D; ++a) nc[a] = axis_cells[a][it[a]];
      const long lin = linear(nc);
      for (std::uint32_t s = cell_start_[lin]; s < cell_start_[lin + 1]; ++s) {
        const std::uint32_t j = sorted_[s];
        if (in_row_of(i, j)) visit(j);
      }
      int a = 0;
      while (a < D && ++it[a] == axis_count[a]) it[a++] = 0;
      if (a == D) break;
    }
  };

  const double radius2 = radius * radius;
  // Pass 1: count.
#pragma omp parallel for schedule(static) if (n >= kMinParallelParticles)
  for (std::size_t i = 0; i < n; ++i) {
    std::uint32_t count = 0;
    for_each_candidate(i, [&](std::uint32_t j) {
      if (box_.wrap(x[i] - x[j]).squaredNorm() < radius2) ++count;
    });
    out.offset[i + 1] = count;
  }
  counts_to_offsets(out.offset);
  fit(out.j, out.offset[n]);
  // Pass 2: fill, then put each row (its neighbours j > i) in ascending order (the canonical order).
#pragma omp parallel for schedule(static) if (n >= kMinParallelParticles)
  for (std::size_t i = 0; i < n; ++i) {
    std::size_t k = out.offset[i];
    for_each_candidate(i, [&](std::uint32_t j) {
      if (box_.wrap(x[i] - x[j]).squaredNorm() < radius2) out.j[k++] = j;
    });
    if (by_id)
      std::sort(out.j.begin() + out.offset[i], out.j.begin() + out.offset[i + 1],
                [&](std::uint32_t a, std::uint32_t b) { return out.key[a] < out.key[b]; });
    else
      std::sort(out.j.begin() + out.offset[i], out.j.begin() + out.offset[i + 1]);
  }
}

template <int D>
void CellList<D>::build(const std::vector<Vec<D>>& x, const Kernel<D>& kernel, NeighborList<D>& out) {
  find(x, kernel.support(), index_, this->layout_);
  fill_pairs(x, kernel, box_, index_, out);
}

template <int D, bool Periodic>
void fill_pairs_impl(const std::vector<Vec<D>>& x, const Kernel<D>& kernel, const PeriodicBox<D>& box,
                     const PairIndex& candidates, NeighborList<D>& out) {
  const std::size_t n = x.size();
  const double support2 = kernel.support() * kernel.support();
  auto separation = [&](std::size_t i, std::uint32_t j) -> Vec<D> {
    if constexpr (Periodic)
      return box.wrap(x[i] - x[j]);
    else
      return x[i] - x[j];
  };
  out.offset.assign(n + 1, 0);
  // Both passes cut the rows by their candidates (balanced_rows), not by particles.
  // Pass 1: count the candidates inside the support.
#pragma omp parallel if (n >= kMinParallelParticles)
  {
    const auto [first, last] =
        balanced_rows(candidates.offset.data(), n, omp_get_thread_num(), omp_get_num_threads());
    for (std::size_t i = first; i < last; ++i) {
      std::uint32_t count = 0;
      for (std::uint32_t c = candidates.offset[i]; c < candidates.offset[i + 1]; ++c)
        count += separation(i, candidates.j[c]).squaredNorm() < support2;
      out.offset[i + 1] = count;
    }
  }
  counts_to_offsets(out.offset);
  resize_pairs(out, out.offset[n]);
  // Pass 2: their kernel values, computed once per pair and step for every sweep. The kernel and
  // the arrays are taken into locals: a store into W or j could otherwise alias the kernel's
  // constants or the candidates' bounds, which the loop then reloaded at every pair.
  const Kernel<D> local_kernel = kernel;
  std::uint32_t* pair_j = out.j.data();
  double* pair_w = out.w.data();
  double* pair_dw = out.dw_over_r.data();
#pragma omp parallel if (n >= kMinParallelParticles)
  {
    const auto [first, last] =
        balanced_rows(candidates.offset.data(), n, omp_get_thread_num(), omp_get_num_threads());
    // A block of rows at a time: their pairs and squared distances, then their kernel values from
    // those in one loop over contiguous pairs, still in the L1 cache, that runs in vector registers.
    for (std::size_t b = first; b < last; b += kFillBlock) {
      const std::size_t e = std::min<std::size_t>(last, b + kFillBlock);
      for (std::size_t i = b; i < e; ++i) {
        std::size_t k = out.offset[i];
        for (std::uint32_t c = candidates.offset[i]; c < candidates.offset[i + 1]; ++c) {
          const std::uint32_t j = candidates.j[c];
          const double r2 = separation(i, j).squaredNorm();
          if (r2 < support2) {
            pair_j[k] = j;
            pair_w[k] = r2;
            ++k;
          }
        }
      }
      local_kernel.w_and_dw_over_r_of_squares(pair_w + out.offset[b], pair_dw + out.offset[b],
                                              out.offset[e] - out.offset[b]);
    }
  }
  build_transpose(out, candidates.by_key);
  out.attach(x, box);
}

template <int D>
void fill_pairs(const std::vector<Vec<D>>& x, const Kernel<D>& kernel, const PeriodicBox<D>& box,
                const PairIndex& candidates, NeighborList<D>& out) {
  if (box.any())
    fill_pairs_impl<D, true>(x, kernel, box, candidates, out);
  else
    fill_pairs_impl<D, false>(x, kernel, box, candidates, out);
}

template <int D>
void brute_force_neighbors(const std::vector<Vec<D>>& x, const Kernel<D>& kernel, const PeriodicBox<D>& box,
                           NeighborList<D>& out) {
  const std::size_t n = x.size();
  const double support2 = kernel.support() * kernel.support();
  out.offset.assign(n + 1, 0);
  resize_pairs(out, 0);
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t j = i + 1; j < n; ++j) {
      const Vec<D> d = box.wrap(x[i] - x[j]);
      if (d.squaredNorm() >= support2) continue;
      double w = 0, dw_over_r = 0;  // the reference grows pair by pair (fit() does not keep contents)
      kernel.w_and_dw_over_r(d.norm(), w, dw_over_r);
      out.j.push_back(static_cast<std::uint32_t>(j));
      out.w.push_back(w);
      out.dw_over_r.push_back(dw_over_r);
    }
    out.offset[i + 1] = static_cast<std::uint32_t>(out.j.size());
  }
  build_transpose(out, {});
  out.attach(x, box);
}

template void build_transpose<2>(NeighborList<2>&, const std::vector<std::uint32_t>&);
template void build_transpose<3>(NeighborList<3>&, const std::vector<std::uint32_t>&);
template class CellList<2>;
template class CellList<3>;
template void fill_pairs<2>(const std::vector<Vec<2>>&, const Kernel<2>&, const PeriodicBox<2>&,
                            const PairIndex&, NeighborList<2>&);
template void fill_pairs<3>(const std::vector<Vec<3>>&, const Kernel<3>&, const PeriodicBox<3>&,
                            const PairIndex&, NeighborList<3>&);
template void brute_force_neighbors<2>(const std::vector<Vec<2>>&, const Kernel<2>&, const PeriodicBox<2>&,
                                       NeighborList<2>&);
template void brute_force_neighbors<3>(const std::vector<Vec<3>>&, const Kernel<3>&, const PeriodicBox<3>&,
                                       NeighborList<3>&);

}  // namespace sim
