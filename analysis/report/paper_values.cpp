#include "analysis/report/paper_values.hpp"

#include <array>

namespace analysis {
namespace {

const std::array<PaperCase, 3> kCases{{
    {"disc", 0.7, 0.7, 0.06, 0.34, 0.16e-3, 0.02, 0.62, 0.79, 0.11e-3,
     "near vertical (about 20 deg to vertical)", "mostly vertical; upper pieces ~90 m/s", "moderate"},
    {"annulus", 0.6, 0.8, 0.48, 0.14, 0.19e-3, 0.11, 0.48, 0.69, 0.11e-3,
     "vertical and horizontal (side cracks about 45 deg toward contact)",
     "mostly horizontal; upper large pieces ~110 m/s, debris to 160 m/s", "much, with tertiary fracture"},
    {"square", 0.4, 0.82, 0.16, 0.72, 0.25e-3, 0.09, 0.20, 0.45, 0.17e-3, "diagonal through contact vertex",
     "large pieces vertical, small ones horizontal", "little fine debris"},
}};

}  // namespace

std::optional<PaperCase> paper_case_named(const std::string& name) {
  for (const PaperCase& c : kCases)
    if (c.name == name) return c;
  return std::nullopt;
}

}  // namespace analysis
