#pragma once
// A frame of a run spread over processes, as the processes write it together: process r of P takes
// the particles with ids [r N / P, (r+1) N / P), in id order (the rows of the frame file it
// writes), from whichever processes own them.
#include <cstdint>
#include <numeric>

#include "sim/io/frame.hpp"
#include "sim/parallel/halo.hpp"

namespace sim {

struct FrameBlock {
  io::Frame frame;  ///< this process's rows: ids [first_id, first_id + frame.id.size())
  std::int64_t first_id = 0;
};

/// From every process's frame of its owned particles, this process's block of `total` particles.
/// Collective.
inline FrameBlock frame_block(const Processes& processes, const io::Frame& mine, std::int64_t total) {
  FrameBlock b;
  b.frame.time = mine.time;
  b.frame.time_since_contact = mine.time_since_contact;
  b.frame.step = mine.step;
  Processes::IdBlock block;
  block.begin = block.end = 0;
  for (const auto& f : mine.fields) {
    block = processes.block_by_id(mine.id, f.data, static_cast<std::size_t>(f.components), total);
    b.frame.fields.push_back({f.name, f.components, std::move(block.values)});
  }
  b.first_id = block.begin;
  b.frame.id.resize(static_cast<std::size_t>(block.end - block.begin));
  std::iota(b.frame.id.begin(), b.frame.id.end(), block.begin);
  return b;
}

}  // namespace sim
