#pragma once
// A frame of a run spread over processes, as the processes write it together: process r of P takes
// the particles with ids [r N / P, (r+1) N / P), in id order (the rows of the frame file it
// writes), from whichever processes own them.
#include <algorithm>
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
inline FrameBlock frame_block(const Processes& processes, const io::FrameSource& mine, std::int64_t total) {
  // Every field of a particle in one record: one exchange for the frame.
  std::size_t width = 0;
  for (const auto& f : mine.fields) width += static_cast<std::size_t>(f.components);
  const std::size_t owned = mine.id.size();
  std::vector<double> mine_values(owned * width), field_values;
  std::size_t at = 0;  // each field made whole (one call), then placed in the records
  for (const auto& f : mine.fields) {
    const auto c = static_cast<std::size_t>(f.components);
    field_values.resize(owned * c);
    f.fill(0, owned, field_values.data());
    for (std::size_t i = 0; i < owned; ++i)
      std::copy_n(&field_values[i * c], c, &mine_values[i * width + at]);
    at += c;
  }
  const std::vector<std::int64_t> mine_ids(mine.id.begin(), mine.id.end());
  const Processes::IdBlock block = processes.block_by_id(mine_ids, mine_values, width, total);
  FrameBlock b;
  b.frame.time = mine.time;
  b.frame.time_since_contact = mine.time_since_contact;
  b.frame.step = mine.step;
  b.first_id = block.begin;
  const auto n = static_cast<std::size_t>(block.end - block.begin);
  b.frame.id.resize(n);
  std::iota(b.frame.id.begin(), b.frame.id.end(), block.begin);
  std::size_t offset = 0;
  for (const auto& f : mine.fields) {
    io::FrameField field{f.name, f.components, std::vector<double>(n * f.components)};
    for (std::size_t k = 0; k < n; ++k)
      for (int c = 0; c < f.components; ++c)
        field.data[k * f.components + c] = block.values[k * width + offset + c];
    offset += static_cast<std::size_t>(f.components);
    b.frame.fields.push_back(std::move(field));
  }
  return b;
}

}  // namespace sim
