#pragma once
// The files of one run as tests reach into them (layout: docs/file-format.md): frame files, raw
// dataset bytes for bit-for-bit comparison, and a logical name ("/frames/000001/position") turned
// into the frame file and dataset that hold it.
#include <hdf5.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <utility>
#include <vector>

#include "sim/io/run_layout.hpp"

namespace testing_support {

/// RUN.frames/NNNNNN.h5 of the run RUN.h5.
inline std::filesystem::path frame_file(const std::filesystem::path& run_h5, std::size_t k) {
  return sim::io::frames_dir(run_h5) / sim::io::frame_file_name(k);
}

/// The last frame file of a run ("" if it has none).
inline std::filesystem::path last_frame_file(const std::filesystem::path& run_h5) {
  const auto files = sim::io::list_frame_files(run_h5);
  return files.empty() ? std::filesystem::path() : files.back().second;
}

/// "/frames/000001/position" of RUN.h5 -> (RUN.frames/000001.h5, "/position"); "/frames/000001"
/// -> (that file, "/"); anything else stays in RUN.h5.
inline std::pair<std::string, std::string> locate(const std::string& run_h5, const std::string& logical) {
  const std::string prefix = "/frames/";
  if (logical.rfind(prefix, 0) != 0) return {run_h5, logical};
  const std::string rest = logical.substr(prefix.size());
  const auto slash = rest.find('/');
  const std::size_t k = std::stoul(rest.substr(0, slash));
  return {frame_file(run_h5, k).string(), slash == std::string::npos ? "/" : rest.substr(slash)};
}

/// Every dataset directly in `group` of `file` (raw bytes, in name order), for exact comparison.
inline std::vector<std::pair<std::string, std::vector<char>>> datasets(const std::filesystem::path& file,
                                                                       const std::string& group) {
  std::vector<std::pair<std::string, std::vector<char>>> out;
  const hid_t f = H5Fopen(file.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  if (f < 0) return out;
  const hid_t g = H5Gopen2(f, group.c_str(), H5P_DEFAULT);
  H5G_info_t info{};
  H5Gget_info(g, &info);
  for (hsize_t k = 0; k < info.nlinks; ++k) {
    char name[256] = {};
    H5Lget_name_by_idx(g, ".", H5_INDEX_NAME, H5_ITER_INC, k, name, sizeof name, H5P_DEFAULT);
    H5O_info_t oinfo{};
    if (H5Oget_info_by_name(g, name, &oinfo, H5P_DEFAULT) < 0 || oinfo.type != H5O_TYPE_DATASET) continue;
    const hid_t ds = H5Dopen2(g, name, H5P_DEFAULT);
    const hid_t type = H5Dget_type(ds);
    const hid_t space = H5Dget_space(ds);
    std::vector<char> bytes(H5Tget_size(type) *
                            static_cast<std::size_t>(H5Sget_simple_extent_npoints(space)));
    if (!bytes.empty()) H5Dread(ds, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, bytes.data());
    out.emplace_back(name, std::move(bytes));
    H5Sclose(space);
    H5Tclose(type);
    H5Dclose(ds);
  }
  H5Gclose(g);
  H5Fclose(f);
  return out;
}

inline std::string read_bytes(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

}  // namespace testing_support
