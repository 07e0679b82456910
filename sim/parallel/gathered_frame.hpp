#pragma once
// A frame of a run spread over processes, as one process writes it: every particle, in id order,
// the same arrays as the run alone would write.
#include "sim/io/frame.hpp"
#include "sim/parallel/halo.hpp"

namespace sim {

/// The frames of all processes (each of its owned particles) merged in id order at process 0;
/// an empty frame elsewhere. Collective.
inline io::Frame gathered(const Processes& processes, io::Frame mine) {
  io::Frame all;
  all.time = mine.time;
  all.time_since_contact = mine.time_since_contact;
  all.step = mine.step;
  for (auto& f : mine.fields) {
    io::FrameField g{f.name, f.components,
                     processes.gather_by_id(mine.id, f.data, static_cast<std::size_t>(f.components))};
    if (processes.root()) all.fields.push_back(std::move(g));
  }
  if (processes.root() && !all.fields.empty()) {
    all.id.resize(all.fields.front().data.size() / all.fields.front().components);
    for (std::size_t k = 0; k < all.id.size(); ++k) all.id[k] = static_cast<std::int64_t>(k);
  }
  return all;
}

}  // namespace sim
