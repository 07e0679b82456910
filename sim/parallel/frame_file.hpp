#pragma once
// Frame files written by all processes of a run at once, through parallel HDF5 (MPI-IO): process 0
// makes the file with its attributes and time-series rows and every particle dataset left
// unwritten (RunWriter::write_frame_shell), then every process writes its block of rows into it
// (collective), and process 0 publishes it. The file is the one a run alone writes, so analyze,
// snapshots, compare and ParaView read it unchanged; no process ever holds the whole frame.
#include <cstdint>
#include <filesystem>

#include "sim/parallel/communicator.hpp"
#include "sim/parallel/frame_block.hpp"

namespace sim::parallel {

/// Process 0's `path` on every process. Collective.
std::filesystem::path path_of_root(const Communicator& comm, const std::filesystem::path& path);

/// Writes the block's id and field rows into `file` (made for `total` particles), all processes
/// of the run at once (MPI_COMM_WORLD, Communicator's processes). Throws io::OutputError naming
/// the file. Collective.
void write_frame_block(const std::filesystem::path& file, const FrameBlock& block, std::int64_t total);

}  // namespace sim::parallel
