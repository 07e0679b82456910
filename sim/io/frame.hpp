#pragma once
// What the solver hands to an output writer: named fields, no solver types. A writer reads a
// FrameSource a block of rows at a time, so that no copy of the whole frame is ever made (issue 14:
// the copy was 167 B a particle, 13 % of a 2D run's heap); a Frame holds its values (tests, and a
// process's block of a run spread over processes) and is read through source_of.
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <span>
#include <string>
#include <utility>
#include <vector>

namespace sim::io {

/// One particle field, row-major: data.size() == n * components.
struct FrameField {
  std::string name;    ///< e.g. "position", "velocity", "density", "stress", "damage"
  int components = 1;  ///< 1 scalar, 3 vector (z = 0 in 2D), 6 symmetric tensor (xx yy zz xy yz xz)
  std::vector<double> data;
};

struct Frame {
  double time = 0.0;                ///< physical time since the start of the run (s)
  double time_since_contact = 0.0;  ///< time since first plate contact (s); = time if no plate
  std::int64_t step = 0;
  std::vector<std::int64_t> id;    ///< stable particle ids, one per particle
  std::vector<FrameField> fields;  ///< must contain "position" (3 components)
};

/// One particle field as a writer reads it: rows [begin, end) at a time.
struct FieldSource {
  std::string name;
  int components = 1;
  /// Writes rows [begin, end) into `out`, row-major: (end - begin) * components values.
  std::function<void(std::size_t begin, std::size_t end, double* out)> fill;
};

/// A frame as a writer reads it. It refers to the arrays it was made from (the solver's
/// particles, a Frame): use it before they change.
struct FrameSource {
  double time = 0.0;
  double time_since_contact = 0.0;
  std::int64_t step = 0;
  std::span<const std::int64_t> id;  ///< one per particle: the rows of every field
  std::vector<FieldSource> fields;   ///< must contain "position" (3 components)
};

/// `frame` read in place. A field shorter than frame.id.size() rows must be refused before
/// (frame_problem).
inline FrameSource source_of(const Frame& frame) {
  FrameSource s{frame.time, frame.time_since_contact, frame.step, frame.id, {}};
  for (const FrameField& f : frame.fields)
    s.fields.push_back({f.name, f.components, [&f](std::size_t begin, std::size_t end, double* out) {
                          std::copy(f.data.begin() + begin * f.components,
                                    f.data.begin() + end * f.components, out);
                        }});
  return s;
}
FrameSource source_of(const Frame&&) = delete;  // the source would outlive the frame it reads

/// One row of the run's time series; column names and order are fixed by the first row.
using TimeSeriesRow = std::vector<std::pair<std::string, double>>;

/// Metadata stored with a run.
struct RunInfo {
  std::string scene_toml;  ///< resolved scene text
  std::string scene_file;
  int dimension = 2;
  double spacing = 0.0;
  double smoothing_length = 0.0;
  std::uint64_t seed = 0;
  std::string version;                     ///< sphfrac version and git commit
  std::vector<std::string> limiter_names;  ///< code -> name for the "dt_limiter" column
};

}  // namespace sim::io
