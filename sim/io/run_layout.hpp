#pragma once
// Where the files of one run live (docs/file-format.md), shared by the writer, the restart data,
// the lock and the readers. Every name derives from the head file RUN.h5:
//   RUN.h5            head: metadata and the scene, written once at the start
//   RUN.frames/N.h5   one file per frame (N = 000000, 000001, ...), with the rows since the last
//   RUN.end.h5        end record: how the run ended, and the rows after its last frame
//   RUN.restart.h5    restart data (solver state, pending rows, the loop's counters)
//   RUN.xdmf          index for ParaView / VisIt
//   RUN.lock          held (flock) by the run writing these files
#include <fmt/format.h>

#include <algorithm>
#include <filesystem>
#include <optional>
#include <string>
#include <system_error>
#include <utility>
#include <vector>

namespace sim::io {

inline std::filesystem::path sibling(const std::filesystem::path& run_h5, const std::string& suffix) {
  std::filesystem::path p = run_h5;
  return p.replace_extension(suffix);
}
inline std::filesystem::path frames_dir(const std::filesystem::path& run_h5) {
  return sibling(run_h5, ".frames");
}
inline std::filesystem::path end_record_path(const std::filesystem::path& run_h5) {
  return sibling(run_h5, ".end.h5");
}
inline std::filesystem::path lock_path(const std::filesystem::path& run_h5) {
  return sibling(run_h5, ".lock");
}
inline std::filesystem::path xdmf_path_of(const std::filesystem::path& run_h5) {
  return sibling(run_h5, ".xdmf");
}

/// "000003.h5": six digits, more past 999999.
inline std::string frame_file_name(std::size_t index) { return fmt::format("{:06d}.h5", index); }

/// Index of a frame file name ("000003.h5" -> 3); nullopt for anything else (".tmp" files left by
/// a kill, files a user put there).
inline std::optional<std::size_t> frame_index(const std::string& name) {
  if (name.size() < 4 || name.substr(name.size() - 3) != ".h5") return std::nullopt;
  const std::string digits = name.substr(0, name.size() - 3);
  if (digits.empty() || digits.size() > 15 || digits.find_first_not_of("0123456789") != std::string::npos)
    return std::nullopt;
  return static_cast<std::size_t>(std::stoull(digits));
}

/// The frame files in RUN.frames, in frame order: (index, path). A missing folder: none.
inline std::vector<std::pair<std::size_t, std::filesystem::path>> list_frame_files(
    const std::filesystem::path& run_h5) {
  std::vector<std::pair<std::size_t, std::filesystem::path>> out;
  std::error_code ec;
  for (std::filesystem::directory_iterator it(frames_dir(run_h5), ec), end; !ec && it != end;
       it.increment(ec))
    if (const auto k = frame_index(it->path().filename().string())) out.emplace_back(*k, it->path());
  std::sort(out.begin(), out.end());
  return out;
}

}  // namespace sim::io
