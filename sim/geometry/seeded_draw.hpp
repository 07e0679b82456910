#pragma once
// Seeded draws that give the same numbers with every standard library: std::mt19937_64's output is
// fixed by the standard, but std::uniform_real_distribution's use of it is not.
#include <cstdint>
#include <random>

namespace sim {

/// Uniform in [0, 1): the top 53 bits of one mt19937_64 output.
inline double unit_draw(std::mt19937_64& rng) { return static_cast<double>(rng() >> 11) * 0x1.0p-53; }

}  // namespace sim
