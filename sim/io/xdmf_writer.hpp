#pragma once
// XDMF (version 2) index for a run, so ParaView/VisIt can open the HDF5 frames as a temporal
// collection of particle (Polyvertex) grids. Only text generation lives here; the heavy data stays
// in the frame files, referenced by their paths relative to the .xdmf (RUN.frames/NNNNNN.h5).
#include <cstddef>
#include <filesystem>
#include <string>
#include <vector>

namespace sim::io {

struct XdmfField {
  std::string name;
  int components = 1;  ///< 1 Scalar, 3 Vector, 6 Tensor6 (xx yy zz xy yz xz), 9 Tensor, else Matrix
};

/// One frame as the XDMF sees it: where its datasets are and what it holds.
struct XdmfFrame {
  std::string file;   ///< HDF5 file relative to the .xdmf, e.g. "disc.frames/000003.h5"
  std::string group;  ///< group of the datasets in it: "" for the root ("/position")
  std::string name;   ///< grid name, e.g. "frame_000003"
  double time = 0.0;  ///< value shown on ParaView's time axis (s)
  std::size_t particles = 0;
  std::vector<XdmfField> fields;  ///< must include "position" (3 components): the geometry
};

/// One frame's <Grid> block of the XDMF document. A run writer keeps the blocks of the frames
/// written so far, so an update formats only the new frame (formatting every frame again at each
/// frame was more than half of a frame's cost at 150 frames).
std::string xdmf_grid_text(const XdmfFrame& frame);
/// The whole document around the concatenated grid blocks.
std::string xdmf_document(const std::string& grids);

/// Writes the document to `xdmf_path` via a temporary file, fsync and a rename, so a reader never
/// sees a half-written index. Throws OutputError.
void write_xdmf_document(const std::filesystem::path& xdmf_path, const std::string& document);

}  // namespace sim::io
