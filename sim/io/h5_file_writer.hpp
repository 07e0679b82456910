#pragma once
// Writes one HDF5 file of a run (head, frame, end record or restart data) the crash-consistent way:
// the file is built under "<name>.tmp" in its folder, closed, fsync'ed and renamed into place, and
// the folder fsync'ed (sim/io/durable_file.hpp); it is never opened for writing again. Every
// dataset is chunked with the Fletcher32 checksum; the 1.8 file format gives the superblock and
// every object header (so every attribute) HDF5's metadata checksum. Failures throw OutputError
// naming the final path; a writer destroyed before commit() removes its temporary file.
#include <hdf5.h>

#include <cstdint>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "sim/io/hdf5_support.hpp"

namespace sim::io {

class H5FileWriter {
 public:
  explicit H5FileWriter(std::filesystem::path final_path);
  ~H5FileWriter();
  H5FileWriter(const H5FileWriter&) = delete;
  H5FileWriter& operator=(const H5FileWriter&) = delete;

  hid_t root() const { return root_; }
  /// Creates the group `path` (absolute, e.g. "/timeseries"); the caller closes it.
  Hid create_group(const std::string& path) const;

  void attr_double(hid_t obj, const char* name, double v) const;
  void attr_int64(hid_t obj, const char* name, std::int64_t v) const;
  void attr_uint64(hid_t obj, const char* name, std::uint64_t v) const;
  void attr_string(hid_t obj, const char* name, const std::string& value) const;
  void attr_strings(hid_t obj, const char* name, const std::vector<std::string>& values) const;

  /// `n` values (rank 1) or n x components (rank 2), chunked, Fletcher32; `where` names it in errors.
  /// With data null the dataset is made and left unwritten (for write_rows, or commit's
  /// `before_publish`). Returns the open dataset; close it before commit().
  Hid dataset(hid_t obj, const std::string& name, hid_t file_type, hid_t mem_type, const void* data,
              std::size_t n, int components, const std::string& where) const;
  /// Writes rows [begin, end) of the open dataset `ds` (of `components` per row) from `data`.
  void write_rows(hid_t ds, hid_t mem_type, const void* data, std::size_t begin, std::size_t end,
                  int components, const std::string& where) const;
  void doubles(hid_t obj, const std::string& name, const std::vector<double>& values,
               const std::string& where) const {
    dataset(obj, name, H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, values.data(), values.size(), 1, where);
  }
  /// One fixed-length string as a 1-element dataset (chunked, Fletcher32: the scene text).
  void string_dataset(hid_t obj, const std::string& name, const std::string& value,
                      const std::string& where) const;

  /// Closes the file, fsyncs it, renames it into place and fsyncs the folder. `before_publish`, if
  /// given, runs between the close and the fsync, with the temporary file's path (the processes of
  /// a run write their particles into it there).
  void commit(const std::function<void(const std::filesystem::path&)>& before_publish = {});

  const std::filesystem::path& path() const { return final_; }

 private:
  [[noreturn]] void fail(const std::string& what) const;
  hid_t make(hid_t id, const std::string& what) const;
  void ok(herr_t status, const std::string& what) const;
  void attr_number(hid_t obj, const char* name, hid_t file_type, hid_t mem_type, const void* value) const;
  void write_strings(hid_t obj, const char* name, const std::vector<std::string>& values, bool scalar) const;

  std::filesystem::path final_, tmp_;
  SilenceHdf5 silence_;
  Hid file_, root_;
  bool committed_ = false;
};

}  // namespace sim::io
