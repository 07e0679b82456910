#pragma once
// The requested particle fields of a solver state as a writer-neutral FrameSource: each field is
// made from the particles a block of rows at a time, as the writer asks for it.
#include <string>
#include <vector>

#include "sim/io/frame.hpp"
#include "sim/solver.hpp"

namespace sim::io {

/// The owned particles of `solver`; it reads the solver's arrays, so write it before the next step.
template <int D>
FrameSource frame_source(const Solver<D>& solver, const std::vector<std::string>& fields,
                         double time_since_contact);

}  // namespace sim::io
