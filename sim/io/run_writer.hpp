#pragma once
// Writes one run to an HDF5 file (layout: docs/file-format.md) plus an XDMF index beside it.
// The file is flushed after every frame, so it stays readable if the process dies between frames.
// Every failure, and every refused value (NaN, inf, inconsistent shapes), throws OutputError.
#include <filesystem>
#include <memory>

#include "sim/io/frame.hpp"
#include "sim/io/output_error.hpp"

namespace sim::io {

/// Call first in main(), before any HDF5 use. After a failed write (full disk) HDF5 1.10 cannot
/// close the file, and its exit-time clean-up then crashes on that half-closed file (SIGSEGV in
/// H5F__close_cb); without the clean-up the process ends with the exit code it chose. Every file
/// we write is flushed and closed explicitly, so the clean-up is not needed.
void disable_hdf5_exit_cleanup();

class RunWriter {
 public:
  /// Creates (truncates) `h5_path` and writes the run metadata; the XDMF goes to the same stem
  /// with extension ".xdmf".
  RunWriter(const std::filesystem::path& h5_path, const RunInfo& info);
  /// Opens an existing run file to append to it (a resumed run): the frames and time-series rows
  /// already in it stay, numbering and columns continue from them.
  static RunWriter reopen(const std::filesystem::path& h5_path);
  ~RunWriter();  ///< flushes and closes; never throws (a failure is logged)
  RunWriter(RunWriter&&) noexcept;
  RunWriter(const RunWriter&) = delete;
  RunWriter& operator=(const RunWriter&) = delete;
  RunWriter& operator=(RunWriter&&) = delete;

  /// Writes /frames/NNNNNN (NNNNNN = 0, 1, ... in call order), then flush(). The frame is checked
  /// first, so a refused frame leaves nothing in the file.
  void write_frame(const Frame& frame);

  /// Buffers one row; the first row fixes the column names and order, later rows must match.
  /// Buffered rows are written every kRowsPerWrite rows and by flush().
  void append_timeseries(const TimeSeriesRow& row);

  /// Writes buffered rows, flushes HDF5 to disk and rewrites the XDMF index.
  void flush();

  /// flush() and close the file; later calls throw. Use it to see errors the destructor would hide.
  void close();

  const std::filesystem::path& h5_path() const;
  const std::filesystem::path& xdmf_path() const;

  static constexpr std::size_t kRowsPerWrite = 256;

 private:
  RunWriter();
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace sim::io
