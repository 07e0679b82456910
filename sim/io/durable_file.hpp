#pragma once
// Crash-consistent file replacement: a file is written under a temporary name in its folder,
// fsync'ed, renamed into place and the folder fsync'ed. After a kill or a power loss a reader sees
// the old file or the complete new one, never part of one; a file is never modified after its
// rename. Every failure throws OutputError naming the file.
#include <filesystem>
#include <string>

namespace sim::io {

/// "<final>.tmp" in the same folder (a rename across file systems is not atomic).
std::filesystem::path temp_path_for(const std::filesystem::path& final_path);

/// fsync a file's data and metadata.
void fsync_file(const std::filesystem::path& path);
/// fsync a folder, so that a rename or an unlink in it survives a power loss.
void fsync_dir(const std::filesystem::path& dir);

/// fsync `tmp`, rename it to `final_path`, fsync the folder.
void commit_file(const std::filesystem::path& tmp, const std::filesystem::path& final_path);

/// Writes `text` to `final_path` through temp_path_for(final_path) and commit_file().
void write_text_durably(const std::filesystem::path& final_path, const std::string& text);

/// Removes a file (if present) and fsyncs its folder.
void remove_durably(const std::filesystem::path& path);

}  // namespace sim::io
