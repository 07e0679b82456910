#include "analysis/report/shape_order.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <numeric>

namespace analysis {

std::string rank(const std::vector<std::string>& names, const std::vector<std::optional<double>>& values) {
  if (names.size() != values.size() || names.empty()) return "";
  for (const auto& v : values)
    if (!v) return "";
  std::vector<std::size_t> order(names.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return *values[a] > *values[b]; });
  std::string s;
  for (std::size_t k : order) s += (s.empty() ? "" : " > ") + names[k];
  return s;
}

namespace {
std::vector<std::optional<double>> complement(const std::vector<std::optional<double>>& v) {
  std::vector<std::optional<double>> out;
  for (const auto& x : v) out.push_back(x ? std::optional<double>(1.0 - *x) : std::nullopt);
  return out;
}
std::string percents(const std::vector<std::optional<double>>& v) {
  std::string s;
  for (const auto& x : v) s += (s.empty() ? "" : " / ") + (x ? fmt::format("{:.1f}", 100 * *x) : "n/a");
  return s + " %";
}
}  // namespace

std::string kinetic_order_sentence(const std::vector<std::string>& names,
                                   const std::vector<std::optional<double>>& ours_lost,
                                   const std::vector<std::optional<double>>& paper_column) {
  const auto ours_kept = complement(ours_lost);
  const std::string ours = rank(names, ours_kept);
  if (ours.empty() || names.size() < 2) return "";
  auto reading = [&](const char* how, const std::vector<std::optional<double>>& kept) {
    const std::string r = rank(names, kept);
    if (r.empty()) return std::string();
    return fmt::format("read as the energy {}, the paper's column ranks them {} ({} kept): {}", how, r,
                       percents(kept), r == ours ? "our order" : "not our order");
  };
  const std::string as_lost = reading("lost", complement(paper_column));
  const std::string as_kept = reading("retained", paper_column);
  std::string s = fmt::format("Ranked by the kinetic energy they keep, ours give {} ({} kept)", ours,
                              percents(ours_kept));
  if (!as_lost.empty()) s += "; " + as_lost;
  if (!as_kept.empty()) s += "; " + as_kept;
  return s + ".";
}

}  // namespace analysis
