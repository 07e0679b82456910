#include "analysis/graph/fragment_graph.hpp"

#include <algorithm>
#include <boost/graph/incremental_components.hpp>
#include <cmath>
#include <numeric>
#include <stdexcept>
#include <utility>

#include "analysis/graph/cell_grid.hpp"
#include "analysis/graph/nearest_neighbor.hpp"

namespace analysis {
namespace {

std::int64_t id_of(const ParticleSet& p, std::size_t i) {
  return p.id.size() == p.size() ? p.id[i] : std::int64_t(i);
}

// Renumbers raw component ids into the order documented in the header.
void relabel(const ParticleSet& p, const std::vector<int>& component, int n_components, FragmentLabels& out) {
  struct Info {
    std::size_t count = 0;
    std::int64_t min_id = 0;
  };
  std::vector<Info> info(n_components);
  for (std::size_t i = 0; i < p.size(); ++i) {
    const int c = component[i];
    if (c < 0) continue;
    Info& f = info[c];
    f.min_id = f.count == 0 ? id_of(p, i) : std::min(f.min_id, id_of(p, i));
    ++f.count;
  }
  std::vector<int> order(n_components);
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](int a, int b) {
    if (info[a].count != info[b].count) return info[a].count > info[b].count;
    return info[a].min_id < info[b].min_id;
  });
  std::vector<int> new_label(n_components);
  for (int k = 0; k < n_components; ++k) new_label[order[k]] = k;

  out.count = n_components;
  out.label.assign(p.size(), kDebris);
  out.offsets.assign(n_components + 1, 0);
  for (std::size_t i = 0; i < p.size(); ++i)
    if (component[i] >= 0) {
      out.label[i] = new_label[component[i]];
      ++out.offsets[out.label[i] + 1];
    }
  std::partial_sum(out.offsets.begin(), out.offsets.end(), out.offsets.begin());
  // Members sorted by id within each fragment: an order-free listing.
  std::vector<std::size_t> by_id(p.size());
  std::iota(by_id.begin(), by_id.end(), 0);
  std::sort(by_id.begin(), by_id.end(),
            [&](std::size_t a, std::size_t b) { return id_of(p, a) < id_of(p, b); });
  out.members.resize(out.offsets.back());
  std::vector<std::size_t> fill(out.offsets.begin(), out.offsets.end() - 1);
  for (std::size_t i : by_id)
    if (out.label[i] != kDebris) out.members[fill[out.label[i]]++] = i;
}

}  // namespace

FragmentLabels label_fragments(const ParticleSet& p, const LinkOptions& options) {
  if (p.mass.size() != p.size() || p.damage.size() != p.size())
    throw std::invalid_argument("label_fragments: mass and damage must have one value per particle");
  FragmentLabels out;
  out.damage_threshold = options.damage_threshold;
  if (p.spacing && *p.spacing > 0.0) {
    out.spacing = *p.spacing;
  } else {
    out.spacing = median_nearest_neighbor_distance(p.x, p.id, p.dim);
    out.spacing_estimated = true;
  }
  out.link_length = options.link_length ? *options.link_length : options.link_factor * out.spacing;

  const auto intact = [&](std::size_t i) { return p.damage[i] < options.damage_threshold; };
  // The connected components of the graph whose edges link intact particles closer than the link
  // length, grown edge by edge (Boost.Graph's incremental components: union-find with union by
  // rank and path compression), so that the edges are never stored: two words a particle.
  std::vector<std::uint32_t> rank(p.size()), parent(p.size());
  boost::disjoint_sets<std::uint32_t*, std::uint32_t*> sets(rank.data(), parent.data());
  for (std::size_t i = 0; i < p.size(); ++i) sets.make_set(std::uint32_t(i));
  if (out.link_length > 0.0 && p.size() > 1) {
    CellGrid grid(p.x, p.dim, out.link_length);
    grid.for_each_pair_within(out.link_length, [&](std::uint32_t i, std::uint32_t j) {
      if (intact(i) && intact(j)) sets.union_set(i, j);
    });
  }
  std::vector<int> component(p.size());
  for (std::size_t i = 0; i < p.size(); ++i) component[i] = int(sets.find_set(std::uint32_t(i)));

  // Debris vertices are isolated components in the graph; drop them and compact the rest.
  std::vector<int> remap(p.size(), -1);
  int n = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (!intact(i)) {
      component[i] = -1;
      continue;
    }
    int& r = remap[component[i]];
    if (r < 0) r = n++;
    component[i] = r;
  }
  relabel(p, component, n, out);
  return out;
}

}  // namespace analysis
