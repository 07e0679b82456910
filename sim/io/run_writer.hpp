#pragma once
// Writes one run (layout: docs/file-format.md, paths: sim/io/run_layout.hpp): the head file RUN.h5
// once at the start, one file per frame in RUN.frames/ (with the time-series rows recorded since
// the previous frame), the end record RUN.end.h5 when the run ends, and the XDMF index RUN.xdmf
// after every frame. Each file is written under a temporary name, fsync'ed and renamed into place
// and never modified afterwards, so a kill or power loss at any moment leaves every file complete
// or absent. Every failure, and every refused value (NaN, inf, inconsistent shapes), throws
// OutputError.
#include <cstdint>
#include <filesystem>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "sim/io/frame.hpp"
#include "sim/io/output_error.hpp"

namespace sim::io {

/// Call first in main(), before any HDF5 use. After a failed write (full disk) HDF5 1.10 cannot
/// close the file, and its exit-time clean-up then crashes on that half-closed file (SIGSEGV in
/// H5F__close_cb); without the clean-up the process ends with the exit code it chose. Every file
/// we write is closed explicitly, so the clean-up is not needed.
void disable_hdf5_exit_cleanup();

/// How a run ended: the end record RUN.end.h5. No end record: killed, or still running.
struct RunEnd {
  std::string status;   ///< "completed", "stopped" (a health check) or "interrupted" (a signal)
  std::string reason;   ///< the health check or the signal ("SIGTERM"); empty when completed
  std::string message;  ///< the health check's message, if any
  double time = 0.0;    ///< physical time reached (s)
  std::int64_t step = 0;
};

/// Why a frame must be refused (a field of the wrong length, a value not finite, a repeated id,
/// no position), or "" if it is fine. write_frame refuses such a frame with nothing published.
std::string frame_problem(const Frame& frame);

/// Rows of a frame made and written at a time: one chunk of its datasets (hdf5_support.hpp), so
/// that each write fills whole chunks.
constexpr std::size_t kFrameBlockRows = 8192;

/// Time-series rows not yet in a frame file: the column names and, per column, the values.
struct PendingRows {
  std::vector<std::string> columns;
  std::vector<std::vector<double>> values;
};

class RunWriter {
 public:
  /// A new run: removes the files of an earlier run of the same name (end record, frames, index),
  /// then writes the head file `h5_path`. Take the run's lock (sim/io/run_lock.hpp) first.
  RunWriter(const std::filesystem::path& h5_path, const RunInfo& info);
  /// Continues the run of `h5_path` (a resume) after its first `frames` frames: later frame files
  /// and the end record are removed, numbering goes on from `frames`, and `pending` (the rows
  /// recorded after frame frames-1, from the restart data) go into the next frame file.
  static RunWriter reopen(const std::filesystem::path& h5_path, std::size_t frames, PendingRows pending);
  ~RunWriter();
  RunWriter(RunWriter&&) noexcept;
  RunWriter(const RunWriter&) = delete;
  RunWriter& operator=(const RunWriter&) = delete;
  RunWriter& operator=(RunWriter&&) = delete;

  /// Writes RUN.frames/NNNNNN.h5 (NNNNNN = 0, 1, ... in call order) with the pending rows, then
  /// the XDMF index. Each field is made and written `block_rows` rows at a time (a multiple of the
  /// datasets' chunk rows, kFrameBlockRows, or each block rewrites the chunks it shares); its ids,
  /// names and shape are checked before the file is begun and each block's values before it is
  /// written (so a bad value on a full disk is reported as the disk's), and a refused frame
  /// (OutputError) leaves nothing published, no temporary file behind and the pending rows for the
  /// next frame. Every field must fill as many rows as `frame.id` has: the source is trusted.
  void write_frame(const FrameSource& frame, std::size_t block_rows = kFrameBlockRows);
  void write_frame(const Frame& frame);

  /// The same file when processes write the particle values together (sim/parallel/frame_block.hpp):
  /// `shape` has the frame's time, step and fields (names, components) but no particles; this
  /// writes the attributes, the pending rows and `particles` rows of every particle dataset left
  /// unwritten, closes the file, lets `fill(temporary path)` write the values, then publishes the
  /// file and the XDMF index as write_frame does.
  using FrameFill = std::function<void(const std::filesystem::path& temporary)>;
  void write_frame_shell(const Frame& shape, std::size_t particles, const FrameFill& fill);

  /// Buffers one row for the next frame file; the first row fixes the column names and order,
  /// later rows must match.
  void append_timeseries(const TimeSeriesRow& row);

  /// The rows recorded since the last frame (for the restart data).
  const PendingRows& pending_rows() const;
  std::size_t frames() const;

  /// Writes the end record (with the rows recorded after the last frame) and closes the writer.
  void finish(const RunEnd& end);

  /// Closes without an end record (the rows after the last frame are dropped); later writes throw.
  void close();

  const std::filesystem::path& h5_path() const;
  const std::filesystem::path& xdmf_path() const;

 private:
  RunWriter();
  void write_frame_file(const FrameSource& frame, std::size_t particles, std::size_t block_rows,
                        const FrameFill& fill);
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace sim::io
