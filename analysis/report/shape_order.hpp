#pragma once
// Sentences about how shapes rank, derived from the numbers they speak of (never standing text):
// e.g. the paper's "KE lost" column read both as lost and as retained, against ours.
#include <optional>
#include <string>
#include <vector>

namespace analysis {

/// The names ordered by value, largest first, as "disc > annulus > square" (ties keep input
/// order); empty when a value is missing.
std::string rank(const std::vector<std::string>& names, const std::vector<std::optional<double>>& values);

/// The kinetic energy the shapes keep, ranked from ours (1 - lost) and from the paper's column
/// read both ways (as the fraction lost, and as the fraction retained), with whether each reading
/// gives our order. `ours_lost` and `paper_column` hold fractions, one per name.
std::string kinetic_order_sentence(const std::vector<std::string>& names,
                                   const std::vector<std::optional<double>>& ours_lost,
                                   const std::vector<std::optional<double>>& paper_column);

}  // namespace analysis
