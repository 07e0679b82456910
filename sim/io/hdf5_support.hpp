#pragma once
// Small RAII and error helpers for the HDF5 C API, shared by the run writer and the restart file.
#include <hdf5.h>

#include <algorithm>
#include <array>
#include <string>
#include <utility>
#include <vector>

namespace sim::io {

constexpr hid_t kInvalidHid = -1;

// Owns one HDF5 identifier and closes it with the matching H5?close.
class Hid {
 public:
  using Closer = herr_t (*)(hid_t);
  Hid() = default;
  Hid(hid_t id, Closer close) : id_(id), close_(close) {}
  Hid(Hid&& o) noexcept : id_(std::exchange(o.id_, kInvalidHid)), close_(o.close_) {}
  Hid& operator=(Hid&& o) noexcept {
    if (this != &o) {
      reset();
      id_ = std::exchange(o.id_, kInvalidHid);
      close_ = o.close_;
    }
    return *this;
  }
  ~Hid() { reset(); }
  void reset() {
    if (id_ >= 0 && close_) close_(id_);
    id_ = kInvalidHid;
  }
  hid_t release() { return std::exchange(id_, kInvalidHid); }
  bool valid() const { return id_ >= 0; }
  operator hid_t() const { return id_; }

 private:
  hid_t id_ = kInvalidHid;
  Closer close_ = nullptr;
};

// HDF5 prints its error stack to stderr by default; we report failures as exceptions instead.
class SilenceHdf5 {
 public:
  SilenceHdf5() {
    H5Eget_auto2(H5E_DEFAULT, &func_, &data_);
    H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
  }
  ~SilenceHdf5() { H5Eset_auto2(H5E_DEFAULT, func_, data_); }
  SilenceHdf5(const SilenceHdf5&) = delete;
  SilenceHdf5& operator=(const SilenceHdf5&) = delete;

 private:
  H5E_auto2_t func_ = nullptr;
  void* data_ = nullptr;
};

// The outermost and innermost entries of HDF5's error stack: what failed and the root cause
// (which carries errno and the OS message for file errors). A checksum failure anywhere on the
// stack (Fletcher32 on a dataset's data, or HDF5's own metadata checksum on an object header,
// which covers its attributes) starts the text with "checksum mismatch", the words readers and
// users look for: the bytes on disk are not the bytes that were written.
inline std::string hdf5_reason() {
  std::vector<std::string> msgs;
  H5Ewalk2(
      H5E_DEFAULT, H5E_WALK_DOWNWARD,
      [](unsigned, const H5E_error2_t* e, void* out) -> herr_t {
        static_cast<std::vector<std::string>*>(out)->emplace_back(e->desc ? e->desc : "");
        return 0;
      },
      &msgs);
  H5Eclear2(H5E_DEFAULT);
  if (msgs.empty()) return "unknown HDF5 error";
  const bool checksum = std::any_of(msgs.begin(), msgs.end(), [](const std::string& m) {
    return m.find("checksum") != std::string::npos || m.find("Fletcher32") != std::string::npos;
  });
  const std::string text = msgs.size() == 1 ? msgs.front() : msgs.front() + " (" + msgs.back() + ")";
  return checksum ? "checksum mismatch: the stored bytes were damaged after they were written (" + text + ")"
                  : text;
}

// Every file sphfrac writes uses the 1.8 file format: version-2 superblock and object headers,
// both with HDF5's metadata checksum (so every attribute, stored in its object's header, is
// covered), and groups that keep links in the header instead of a local heap.
inline hid_t make_file_access() {
  const hid_t fapl = H5Pcreate(H5P_FILE_ACCESS);
  if (fapl < 0) return fapl;
  // No file lock: ParaView or `sphfrac analyze` may read the files of a run in progress. The run
  // holds its own lock (sim/io/run_lock.hpp).
  H5Pset_file_locking(fapl, false, true);
  H5Pset_libver_bounds(fapl, H5F_LIBVER_V110, H5F_LIBVER_V110);
  return fapl;
}

/// Rows per chunk of a checksummed dataset: at most this many values of the first dimension.
/// 8,192 rows of 3 doubles are 192 KiB, of one double 64 KiB (measured: docs/file-format.md).
constexpr hsize_t kChunkRowsMax = 8192;

// Dataset creation properties: chunked along the first dimension (a dataset of no rows gets an
// unlimited extent, as HDF5 wants chunks of at least one row) with the Fletcher32 checksum filter.
// `dims` must have `rank` entries; `maxdims` is filled in.
inline hid_t make_checksummed_dcpl(int rank, const hsize_t* dims, hsize_t* maxdims,
                                   hsize_t chunk_rows = kChunkRowsMax) {
  const hid_t dcpl = H5Pcreate(H5P_DATASET_CREATE);
  if (dcpl < 0) return dcpl;
  std::array<hsize_t, 4> chunk{};
  for (int k = 0; k < rank; ++k) {
    maxdims[k] = dims[k];
    chunk[k] = std::max<hsize_t>(1, dims[k]);
  }
  chunk[0] = std::max<hsize_t>(1, std::min(dims[0], chunk_rows));
  if (dims[0] == 0) maxdims[0] = H5S_UNLIMITED;
  if (H5Pset_chunk(dcpl, rank, chunk.data()) < 0 || H5Pset_fletcher32(dcpl) < 0) {
    H5Pclose(dcpl);
    return -1;
  }
  return dcpl;
}

// Fixed-length, NUL-padded UTF-8 strings, packed into one buffer. Not variable-length on purpose:
// those are read through HDF5's global heap, where libhdf5 1.10 crashes on a corrupted file
// instead of returning an error.
struct PackedStrings {
  Hid type;
  std::vector<char> bytes;
};

inline PackedStrings pack(const std::vector<std::string>& values) {
  std::size_t size = 1;  // HDF5 string types cannot have size 0
  for (const std::string& v : values) size = std::max(size, v.size());
  PackedStrings p{Hid(H5Tcopy(H5T_C_S1), H5Tclose), std::vector<char>(size * values.size(), '\0')};
  H5Tset_size(p.type, size);
  H5Tset_strpad(p.type, H5T_STR_NULLPAD);
  H5Tset_cset(p.type, H5T_CSET_UTF8);
  for (std::size_t k = 0; k < values.size(); ++k)
    std::copy(values[k].begin(), values[k].end(), &p.bytes[k * size]);
  return p;
}

// Reads a 1-D (or scalar) fixed-length string attribute or dataset payload written by pack().
inline std::vector<std::string> unpack(const std::vector<char>& bytes, std::size_t size) {
  std::vector<std::string> out;
  for (std::size_t k = 0; size > 0 && k + size <= bytes.size(); k += size) {
    std::string s(&bytes[k], size);
    s.erase(s.find_last_not_of('\0') + 1);
    out.push_back(std::move(s));
  }
  return out;
}

}  // namespace sim::io
