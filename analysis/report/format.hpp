#pragma once
// Number formatting shared by the Markdown and CSV writers: unknown values print as "n/a".
#include <fmt/format.h>

#include <cmath>
#include <optional>
#include <string>

namespace analysis::format {

inline std::string num(double v, int digits = 4) {
  return std::isfinite(v) ? fmt::format("{:.{}g}", v, digits) : std::string("n/a");
}
inline std::string num(const std::optional<double>& v, int digits = 4) { return v ? num(*v, digits) : "n/a"; }
inline std::string percent(const std::optional<double>& v) {
  return v && std::isfinite(*v) ? fmt::format("{:.1f} %", 100.0 * *v) : std::string("n/a");
}

/// A CSV field in double quotes (quotes doubled), and a number for CSV (empty when unknown).
inline std::string csv_quote(const std::string& s) {
  std::string q = "\"";
  for (char c : s) q += c == '"' ? std::string("\"\"") : std::string(1, c);
  return q + "\"";
}
inline std::string csv_num(const std::optional<double>& v) { return v ? fmt::format("{:.10g}", *v) : ""; }

}  // namespace analysis::format
