// Snapshot readers. Sections: shared helpers and validation, sphfrac HDF5, CSV, LAMMPS dump.
#include "analysis/io/read_particles.hpp"

#include <fmt/format.h>
#include <hdf5.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <limits>
#include <mutex>
#include <new>
#include <numeric>
#include <set>
#include <stdexcept>
#include <type_traits>
#include <utility>

#include "sim/io/hdf5_support.hpp"
#include "sim/io/run_layout.hpp"

namespace analysis {
namespace {

// ---------------------------------------------------------------- shared helpers and validation

std::string trim(std::string_view s) {
  const auto b = s.find_first_not_of(" \t\r\n");
  if (b == s.npos) return {};
  return std::string(s.substr(b, s.find_last_not_of(" \t\r\n") - b + 1));
}

std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return std::tolower(c); });
  return s;
}

std::vector<std::string> split(const std::string& s, char sep) {
  std::vector<std::string> out;
  std::size_t start = 0;
  while (true) {
    const auto end = s.find(sep, start);
    out.push_back(trim(std::string_view(s).substr(start, end == s.npos ? s.npos : end - start)));
    if (end == s.npos) return out;
    start = end + 1;
  }
}

std::vector<std::string> split_ws(const std::string& s) {
  std::vector<std::string> out;
  std::size_t i = 0;
  while (true) {
    i = s.find_first_not_of(" \t\r", i);
    if (i == s.npos) return out;
    const auto end = s.find_first_of(" \t\r", i);
    out.push_back(s.substr(i, end == s.npos ? s.npos : end - i));
    i = end;
  }
}

// Whole-field parses; nullopt if the field is not exactly one number. "nan"/"inf" parse, and are
// rejected later by validate() with the quantity's name.
std::optional<double> to_double(std::string_view s) {
  if (!s.empty() && s.front() == '+') s.remove_prefix(1);
  double v = 0.0;
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (s.empty() || ec != std::errc() || end != s.data() + s.size()) return std::nullopt;
  return v;
}

// A field as it may appear in a message: control bytes escaped, long fields cut.
std::string shown(std::string_view s) {
  std::string out;
  for (unsigned char c : s.substr(0, 40))
    out += std::isprint(c) ? std::string(1, char(c)) : fmt::format("\\x{:02x}", c);
  return s.size() > 40 ? out + "..." : out;
}

std::optional<std::int64_t> to_int(std::string_view s) {
  if (!s.empty() && s.front() == '+') s.remove_prefix(1);
  std::int64_t v = 0;
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (s.empty() || ec != std::errc() || end != s.data() + s.size()) return std::nullopt;
  return v;
}

using WhereFn = std::function<std::string(std::size_t)>;  // particle index -> "line 12" etc.

/// Largest |coordinate|, |velocity component| and mass accepted. Far beyond any snapshot in any
/// unit system, and small enough that the analysis' squares, products (m v^2) and sums stay finite
/// (sqrt(DBL_MAX) ~ 1.3e154): larger values are corrupt data, not physics.
constexpr double kMaxMagnitude = 1e100;
/// Deflate, the usual HDF5 filter, compresses at most about 1032:1; a filtered dataset declaring
/// more data than this many times the file's size is corrupt (and would exhaust memory).
constexpr double kMaxCompressionRatio = 1100.0;

// The checks every reader shares, so all formats reject the same bad input the same way.
void validate(const ParticleSet& p, const WhereFn& where) {
  if (p.size() == 0) throw InputError(p.source, "", "empty particle set (no particles)");
  if (!std::isfinite(p.time))
    throw InputError(p.source, "", fmt::format("snapshot time {} is not finite", p.time));
  auto finite3 = [](const Eigen::Vector3d& a) { return a.allFinite(); };
  auto huge3 = [](const Eigen::Vector3d& a) { return a.cwiseAbs().maxCoeff() > kMaxMagnitude; };
  for (std::size_t i = 0; i < p.size(); ++i) {
    auto bad = [&](const std::string& reason) { throw InputError(p.source, where(i), reason); };
    if (!finite3(p.x[i]))
      bad(fmt::format("position ({}, {}, {}) is not finite", p.x[i].x(), p.x[i].y(), p.x[i].z()));
    if (!finite3(p.v[i]))
      bad(fmt::format("velocity ({}, {}, {}) is not finite", p.v[i].x(), p.v[i].y(), p.v[i].z()));
    if (huge3(p.x[i]))
      bad(fmt::format("position ({}, {}, {}) is implausibly large (|component| > {:g})", p.x[i].x(),
                      p.x[i].y(), p.x[i].z(), kMaxMagnitude));
    if (huge3(p.v[i]))
      bad(fmt::format("velocity ({}, {}, {}) is implausibly large (|component| > {:g})", p.v[i].x(),
                      p.v[i].y(), p.v[i].z(), kMaxMagnitude));
    if (!std::isfinite(p.mass[i])) bad(fmt::format("mass {} is not finite", p.mass[i]));
    if (p.mass[i] <= 0.0) bad(fmt::format("mass {} is not positive", p.mass[i]));
    if (p.mass[i] > kMaxMagnitude)
      bad(fmt::format("mass {} is implausibly large (> {:g})", p.mass[i], kMaxMagnitude));
    if (!(p.damage[i] >= 0.0 && p.damage[i] <= 1.0))
      bad(fmt::format("damage {} is outside [0, 1]", p.damage[i]));
    if (!p.von_mises.empty() && !std::isfinite(p.von_mises[i]))
      bad(fmt::format("von_mises {} is not finite", p.von_mises[i]));
  }
  std::vector<std::size_t> order(p.size());
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](auto a, auto b) { return p.id[a] < p.id[b]; });
  for (std::size_t k = 1; k < order.size(); ++k)
    if (p.id[order[k]] == p.id[order[k - 1]])
      throw InputError(p.source, where(std::max(order[k], order[k - 1])),
                       fmt::format("duplicate id {} (also at {})", p.id[order[k]],
                                   where(std::min(order[k], order[k - 1]))));
}

// Snapshot index from opt.frame / opt.time; `times` empty means the snapshots carry no time.
std::size_t choose_snapshot(const std::string& file, std::size_t count, const std::vector<double>& times,
                            const ReadOptions& opt) {
  if (count == 0) throw InputError(file, "", "no snapshots in file");
  if (opt.frame && opt.time) throw InputError(file, "", "give a time or a frame index, not both");
  if (opt.frame) {
    const long long k = *opt.frame < 0 ? static_cast<long long>(count) + *opt.frame : *opt.frame;
    if (k < 0 || k >= static_cast<long long>(count))
      throw InputError(file, "",
                       fmt::format("frame {} out of range: the file has {} snapshots", *opt.frame, count));
    return static_cast<std::size_t>(k);
  }
  if (opt.time) {
    if (!std::isfinite(*opt.time)) throw InputError(file, "", "requested time is not finite");
    if (times.size() != count)
      throw InputError(file, "", "snapshots carry no time; select one by frame index");
    // A time outside the snapshots is an error, as a frame index is: the nearest snapshot of a time
    // beyond the run would silently be its last. Allowed: up to half the widest gap between
    // neighbouring snapshots (and a roundoff's width) past the first and the last.
    std::vector<double> sorted = times;
    std::sort(sorted.begin(), sorted.end());
    double gap = 0;
    for (std::size_t k = 1; k < count; ++k) gap = std::max(gap, sorted[k] - sorted[k - 1]);
    const double slack =
        0.5 * gap + 1e-9 * std::max({std::abs(sorted.front()), std::abs(sorted.back()), gap});
    if (*opt.time < sorted.front() - slack || *opt.time > sorted.back() + slack)
      throw InputError(
          file, "",
          fmt::format("time {:g} s is outside the file's snapshots, which span t = {:g} s to {:g} s",
                      *opt.time, sorted.front(), sorted.back()));
    std::size_t best = 0;
    for (std::size_t k = 1; k < count; ++k)
      if (std::abs(times[k] - *opt.time) < std::abs(times[best] - *opt.time)) best = k;
    return best;
  }
  return count - 1;
}

// ---------------------------------------------------------------- sphfrac HDF5 run file

// The HDF5 handle, silencer and error text shared with the run writer.
using sim::io::hdf5_reason;
using sim::io::Hid;
using sim::io::SilenceHdf5;

// One HDF5 file opened for reading, with the checked accessors every part of a run file uses.
// Errors name the file the user gave (`report_as`, e.g. the head RUN.h5) and, prefixed by `label`
// (e.g. "disc.frames/000003.h5:"), the dataset or attribute; a checksum failure says "checksum
// mismatch".
class H5In {
 public:
  explicit H5In(std::string path, std::string report_as = "", std::string label = "")
      : path_(std::move(path)),
        report_(report_as.empty() ? path_ : std::move(report_as)),
        label_(std::move(label)),
        file_(open()) {
    std::error_code ec;
    file_bytes_ = std::filesystem::file_size(path_, ec);
  }
  const std::string& path() const { return path_; }
  hid_t id() const { return file_; }

  [[noreturn]] void fail(const std::string& where, const std::string& reason) const {
    throw InputError(report_, label_.empty() ? where : label_ + (where.empty() ? "" : where), reason);
  }
  hid_t make(hid_t id, const std::string& where, const std::string& what) const {
    if (id < 0) fail(where, what + ": " + hdf5_reason());
    return id;
  }
  void ok(herr_t status, const std::string& where, const std::string& what) const {
    if (status < 0) fail(where, what + ": " + hdf5_reason());
  }

  Hid open() const {
    Hid fapl(H5Pcreate(H5P_FILE_ACCESS), H5Pclose);
    H5Pset_file_locking(fapl, false, true);  // the writer does not lock either: read a run in progress
    H5Eclear2(H5E_DEFAULT);
    return Hid(
        make(H5Fopen(path_.c_str(), H5F_ACC_RDONLY, fapl), "", "cannot open as HDF5 (truncated or corrupt?)"),
        H5Fclose);
  }

  // Absent or present; a header that fails its checksum is an error, not an absent attribute.
  bool has_attr(hid_t obj, const char* name) const {
    const htri_t e = H5Aexists(obj, name);
    if (e < 0) {
      const std::string why = hdf5_reason();
      if (why.find("checksum") != std::string::npos) fail(std::string("@") + name, why);
      return false;
    }
    return e > 0;
  }

  double finite(double v, const std::string& where) const {
    if (!std::isfinite(v)) fail(where, fmt::format("{} is not finite", v));
    return v;
  }
  double non_negative(double v, const std::string& where) const {
    if (!(finite(v, where) >= 0.0)) fail(where, fmt::format("{} is negative", v));
    return v;
  }

  // A scalar numeric attribute, converted by HDF5 to T (so int32/int64/float files all read).
  template <class T>
  T number(hid_t obj, const std::string& where, const char* name) const {
    const std::string w = where + (where == "/" ? "" : "/") + "@" + name;
    if (!has_attr(obj, name)) fail(w, "missing attribute");
    Hid attr(make(H5Aopen(obj, name, H5P_DEFAULT), w, "cannot open"), H5Aclose);
    Hid type(make(H5Aget_type(attr), w, "type"), H5Tclose);
    Hid space(make(H5Aget_space(attr), w, "dataspace"), H5Sclose);
    const H5T_class_t cls = H5Tget_class(type);
    if ((cls != H5T_INTEGER && cls != H5T_FLOAT) || H5Sget_simple_extent_npoints(space) != 1)
      fail(w, "expected one number");
    hid_t mem = std::is_same_v<T, double>          ? H5T_NATIVE_DOUBLE
                : std::is_same_v<T, std::uint64_t> ? H5T_NATIVE_UINT64
                                                   : H5T_NATIVE_INT64;
    T value{};
    ok(H5Aread(attr, mem, &value), w, "cannot read");
    return value;
  }

  std::string string_attr(hid_t obj, const std::string& where, const char* name) const {
    const std::string w = where + (where == "/" ? "" : "/") + "@" + name;
    if (!has_attr(obj, name)) fail(w, "missing attribute");
    const auto s = strings(obj, true, where, name);
    if (s.size() != 1) fail(w, "expected one string");
    return s.front();
  }

  // All strings of an attribute (is_attr) or of the dataset `obj`; variable or fixed length.
  std::vector<std::string> strings(hid_t obj, bool is_attr, const std::string& where,
                                   const char* name) const {
    const std::string w = is_attr ? where + (where == "/" ? "" : "/") + "@" + name : where;
    Hid attr(is_attr ? make(H5Aopen(obj, name, H5P_DEFAULT), w, "cannot open") : sim::io::kInvalidHid,
             H5Aclose);
    const hid_t src = is_attr ? hid_t(attr) : obj;
    Hid type(make(is_attr ? H5Aget_type(src) : H5Dget_type(src), w, "type"), H5Tclose);
    Hid space(make(is_attr ? H5Aget_space(src) : H5Dget_space(src), w, "dataspace"), H5Sclose);
    if (H5Tget_class(type) != H5T_STRING) fail(w, "expected a string");
    const hssize_t n = H5Sget_simple_extent_npoints(space);
    if (n < 0) fail(w, "bad dataspace");
    auto read = [&](hid_t mem, void* buf) {
      ok(is_attr ? H5Aread(src, mem, buf) : H5Dread(src, mem, H5S_ALL, H5S_ALL, H5P_DEFAULT, buf), w,
         "cannot read");
    };
    std::vector<std::string> out;
    if (n == 0) return out;
    if (H5Tis_variable_str(type) <= 0 && double(H5Tget_size(type)) * double(n) > double(file_bytes_))
      fail(w, fmt::format("{} strings of {} bytes do not fit in the file (truncated or corrupt)", n,
                          H5Tget_size(type)));
    if (H5Tis_variable_str(type) > 0) {
      Hid mem(make(H5Tcopy(H5T_C_S1), w, "type"), H5Tclose);
      H5Tset_size(mem, H5T_VARIABLE);
      H5Tset_cset(mem, H5Tget_cset(type));
      std::vector<char*> ptrs(static_cast<std::size_t>(n), nullptr);
      read(mem, ptrs.data());
      for (char* s : ptrs) {
        out.emplace_back(s ? s : "");
        H5free_memory(s);
      }
    } else {
      const std::size_t size = H5Tget_size(type);
      std::vector<char> buf(size * static_cast<std::size_t>(n));
      read(type, buf.data());
      for (hssize_t k = 0; k < n; ++k) {
        std::string s(buf.data() + k * size, size);
        s = s.substr(0, s.find('\0'));
        if (H5Tget_strpad(type) == H5T_STR_SPACEPAD) s = s.substr(0, s.find_last_not_of(' ') + 1);
        out.push_back(s);
      }
    }
    return out;
  }

  std::vector<std::string> link_names(hid_t group, const std::string& where) const {
    H5G_info_t info;
    ok(H5Gget_info(group, &info), where, "cannot list");
    std::vector<std::string> names;
    for (hsize_t k = 0; k < info.nlinks; ++k) {
      const ssize_t len =
          H5Lget_name_by_idx(group, ".", H5_INDEX_NAME, H5_ITER_INC, k, nullptr, 0, H5P_DEFAULT);
      if (len < 0) fail(where, "cannot list: " + hdf5_reason());
      std::string name(static_cast<std::size_t>(len) + 1, '\0');
      H5Lget_name_by_idx(group, ".", H5_INDEX_NAME, H5_ITER_INC, k, name.data(), name.size(), H5P_DEFAULT);
      name.resize(static_cast<std::size_t>(len));
      names.push_back(name);
    }
    return names;
  }

  std::vector<std::string> frame_groups() const {
    Hid frames(make(H5Gopen2(file_, "/frames", H5P_DEFAULT), "/frames", "missing"), H5Gclose);
    auto names = link_names(frames, "/frames");
    // Only complete frames: the writer builds a frame under a staging name ("writing") and links
    // it as its zero-padded decimal index when done; a crash can leave the staging group behind.
    std::erase_if(names, [](const std::string& n) {
      return n.empty() || n.find_first_not_of("0123456789") != std::string::npos;
    });
    // Numeric order even past 999999 frames (names are zero-padded decimal indices).
    std::sort(names.begin(), names.end(),
              [](const auto& a, const auto& b) { return std::pair(a.size(), a) < std::pair(b.size(), b); });
    for (auto& n : names) n = "/frames/" + n;
    return names;
  }

  // Absent or present; a link that cannot be looked up (a damaged header: checksum mismatch) is
  // an error, not an absent dataset.
  bool exists(const std::string& path) const {
    const htri_t e = H5Lexists(file_, path.c_str(), H5P_DEFAULT);
    if (e < 0) fail(path, "cannot look it up: " + hdf5_reason());
    return e > 0;
  }

  // Reads every dataset directly under the root (all of a frame's fields, also those the analysis
  // does not use), so that their checksums are checked: a frame file with any damaged field is
  // refused as a whole.
  void verify_root_datasets() const {
    for (const std::string& name : link_names(file_, "/")) {
      const std::string ds = "/" + name;
      H5O_info_t info{};
      ok(H5Oget_info_by_name(file_, ds.c_str(), &info, H5P_DEFAULT), ds, "cannot open");
      if (info.type != H5O_TYPE_DATASET) continue;
      Hid set(make(H5Dopen2(file_, ds.c_str(), H5P_DEFAULT), ds, "cannot open"), H5Dclose);
      Hid type(make(H5Dget_type(set), ds, "type"), H5Tclose);
      Hid space(make(H5Dget_space(set), ds, "dataspace"), H5Sclose);
      const hssize_t n = H5Sget_simple_extent_npoints(space);
      const double bytes = double(std::max<hssize_t>(n, 0)) * double(H5Tget_size(type));
      if (n < 0 || bytes > double(file_bytes_) * kMaxCompressionRatio)
        fail(ds, "does not fit in the file (truncated or corrupt)");
      if (H5Tget_class(type) == H5T_STRING && H5Tis_variable_str(type) > 0) continue;
      std::vector<char> buf(static_cast<std::size_t>(bytes));
      if (!buf.empty()) ok(H5Dread(set, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, buf.data()), ds, "cannot read");
    }
  }

  // n (x components) numbers; rank 1 for one component, else n x components. `n` nullopt: any
  // length (1-D). Missing optional dataset: empty vector.
  std::vector<double> doubles(const std::string& ds, std::optional<std::size_t> n, int components,
                              bool required) const {
    if (!exists(ds)) {
      if (required) fail(ds, "missing dataset");
      return {};
    }
    Hid set(make(H5Dopen2(file_, ds.c_str(), H5P_DEFAULT), ds, "cannot open"), H5Dclose);
    const std::size_t rows = check_shape(set, ds, n, components, {H5T_FLOAT, H5T_INTEGER});
    std::vector<double> out(rows * components);
    if (!out.empty())
      ok(H5Dread(set, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, out.data()), ds, "cannot read");
    return out;
  }

  std::vector<std::int64_t> ids(const std::string& ds) const {
    if (!exists(ds)) fail(ds, "missing dataset");
    Hid set(make(H5Dopen2(file_, ds.c_str(), H5P_DEFAULT), ds, "cannot open"), H5Dclose);
    std::vector<std::int64_t> out(check_shape(set, ds, std::nullopt, 1, {H5T_INTEGER}));
    if (!out.empty())
      ok(H5Dread(set, H5T_NATIVE_INT64, H5S_ALL, H5S_ALL, H5P_DEFAULT, out.data()), ds, "cannot read");
    return out;
  }

  std::size_t check_shape(hid_t set, const std::string& ds, std::optional<std::size_t> n, int components,
                          std::initializer_list<H5T_class_t> classes) const {
    Hid type(make(H5Dget_type(set), ds, "type"), H5Tclose);
    if (std::find(classes.begin(), classes.end(), H5Tget_class(type)) == classes.end())
      fail(ds, "not numeric");
    Hid space(make(H5Dget_space(set), ds, "dataspace"), H5Sclose);
    hsize_t dims[2] = {0, 0};
    const int rank = H5Sget_simple_extent_ndims(space);
    if (rank < 1 || rank > 2) fail(ds, fmt::format("rank {} (expected 1 or 2)", rank));
    H5Sget_simple_extent_dims(space, dims, nullptr);
    const bool shape_ok =
        components == 1 ? (rank == 1 || dims[1] == 1) : (rank == 2 && dims[1] == hsize_t(components));
    if (!shape_ok || (n && dims[0] != *n))
      fail(ds, fmt::format("shape {}{} (expected {} x {})", dims[0],
                           rank == 2 ? fmt::format(" x {}", dims[1]) : "", n ? fmt::format("{}", *n) : "N",
                           components));
    // A corrupt shape must fail here, not in a huge allocation: unfiltered data cannot be larger
    // than the file holding it.
    // Filtered (compressed) data can be larger, but not beyond any real compression ratio.
    // In doubles: dims come from the file and their product may overflow 64 bits.
    Hid dcpl(make(H5Dget_create_plist(set), ds, "properties"), H5Pclose);
    const double bytes = double(dims[0]) * components * double(H5Tget_size(type));
    const double limit = double(file_bytes_) * (H5Pget_nfilters(dcpl) == 0 ? 1.0 : kMaxCompressionRatio);
    if (bytes > limit)
      fail(ds,
           fmt::format("shape {} x {} does not fit in the file (truncated or corrupt)", dims[0], components));
    return static_cast<std::size_t>(dims[0]);
  }

  // von Mises from the symmetric stress (xx yy zz xy yz xz), when the run stored stress only.
  static std::vector<double> von_mises_from_stress(const std::vector<double>& s) {
    std::vector<double> out;
    for (std::size_t k = 0; k + 5 < s.size(); k += 6) {
      const double xx = s[k], yy = s[k + 1], zz = s[k + 2], xy = s[k + 3], yz = s[k + 4], xz = s[k + 5];
      out.push_back(std::sqrt(0.5 * ((xx - yy) * (xx - yy) + (yy - zz) * (yy - zz) + (zz - xx) * (zz - xx)) +
                              3.0 * (xy * xy + yz * yz + xz * xz)));
    }
    return out;
  }

  std::string path_, report_, label_;
  SilenceHdf5 silence_;  // before file_: silent while opening, restored after closing
  Hid file_;
  std::uintmax_t file_bytes_ = 0;
};

// A sphfrac run: format 2 is the head file RUN.h5 plus one file per frame in RUN.frames/ and the
// end record RUN.end.h5 (sim/io/run_layout.hpp); format 1 is the older single file with every
// frame in /frames. A frame file given on its own ("sphfrac-frame") reads as a run of one frame.
class RunFile {
 public:
  explicit RunFile(std::string path) : head_(std::move(path)) {
    const hid_t f = head_.id();
    const auto format =
        head_.has_attr(f, "format") ? head_.strings(f, true, "/", "format") : std::vector<std::string>{};
    const std::string kind = format.size() == 1 ? format.front() : "";
    if (kind != "sphfrac-run" && kind != "sphfrac-frame")
      head_.fail("/", "not a sphfrac run file (root attribute format != \"sphfrac-run\")");
    frame_file_ = kind == "sphfrac-frame";
    format_version_ = static_cast<int>(head_.number<std::int64_t>(f, "/", "format_version"));
    if (format_version_ != 2 && (format_version_ != 1 || frame_file_))
      head_.fail(
          "/", fmt::format("format_version {} is not supported (this build reads 1 and 2)", format_version_));
    if (format_version_ == 1) note_no_checksums(head_.path());
  }

  // `frame_attributes` false: the frames' files only, without opening them (their times, steps
  // stay 0), for a reader that picks a frame by index and opens that one alone.
  RunMeta meta(bool frame_attributes = true) const {
    const hid_t f = head_.id();
    RunMeta m;
    m.format_version = format_version_;
    m.dimension = static_cast<int>(head_.number<std::int64_t>(f, "/", "dimension"));
    if (m.dimension != 2 && m.dimension != 3)
      head_.fail("/", fmt::format("dimension {} is not 2 or 3", m.dimension));
    m.spacing = head_.non_negative(head_.number<double>(f, "/", "spacing"), "/@spacing");
    if (frame_file_) {  // a frame on its own: no scene, one frame
      m.frames.push_back(frame_meta(head_, "", -1));
      return m;
    }
    m.smoothing_length =
        head_.non_negative(head_.number<double>(f, "/", "smoothing_length"), "/@smoothing_length");
    m.seed = head_.number<std::uint64_t>(f, "/", "seed");
    m.version = head_.string_attr(f, "/", "version");
    m.scene_file = head_.string_attr(f, "/", "scene_file");
    Hid scene(head_.make(H5Dopen2(f, "/scene", H5P_DEFAULT), "/scene", "missing"), H5Dclose);
    const auto toml = head_.strings(scene, false, "/scene", "");
    if (toml.size() != 1) head_.fail("/scene", "expected one string");
    m.scene_toml = toml.front();
    if (format_version_ == 1) {
      for (const std::string& g : head_.frame_groups()) m.frames.push_back(frame_meta(head_, g, -1));
      return m;
    }
    std::size_t expected = 0;
    for (const auto& [k, file] : sim::io::list_frame_files(head_.path())) {
      if (k != expected)
        head_.fail(frame_label(file),
                   fmt::format("frame {} is missing before this one (a frame file was removed)", expected));
      if (frame_attributes) {
        const H5In frame(file.string(), head_.path(), frame_label(file));
        m.frames.push_back(frame_meta(frame, "", static_cast<std::int64_t>(k)));
      } else {
        m.frames.push_back({file.string(), "", 0.0, 0.0, 0});
      }
      ++expected;
    }
    return m;
  }

  ParticleSet particles(const ReadOptions& opt) const {
    // Only a choice by time needs every frame's time; by index, only the chosen frame is opened.
    const bool by_time = opt.time.has_value();
    const RunMeta m = meta(by_time);
    std::vector<double> times;
    for (const FrameMeta& f : m.frames) times.push_back(f.time_since_contact);
    const std::size_t k =
        choose_snapshot(head_.path(), m.frames.size(), by_time ? times : std::vector<double>{}, opt);
    FrameMeta f = m.frames[k];
    std::optional<H5In> frame;
    if (f.file != head_.path()) frame.emplace(f.file, head_.path(), frame_label(f.file));
    if (!by_time && frame) f = frame_meta(*frame, "", static_cast<std::int64_t>(k));
    const H5In& in = frame ? *frame : head_;
    const std::string& g = f.group;
    ParticleSet p;
    p.source = head_.path();
    p.dim = m.dimension;
    p.time = f.time_since_contact;
    if (m.spacing > 0.0) p.spacing = m.spacing;
    p.id = in.ids(g + "/id");
    const std::size_t n = p.id.size();
    if (!in.exists(g + "/velocity"))  // the solver writes it only when [output] fields asks for it
      in.fail(g + "/velocity", "missing dataset (add \"velocity\" to the scene's [output] fields)");
    const auto x = in.doubles(g + "/position", n, 3, true), v = in.doubles(g + "/velocity", n, 3, true);
    p.mass = in.doubles(g + "/mass", n, 1, true);
    p.damage = in.doubles(g + "/damage", n, 1, false);
    if (p.damage.empty()) p.damage.assign(n, 0.0);
    p.von_mises = in.doubles(g + "/von_mises", n, 1, false);
    if (p.von_mises.empty())
      p.von_mises = H5In::von_mises_from_stress(in.doubles(g + "/stress", n, 6, false));
    for (std::size_t i = 0; i < n; ++i) {
      p.x.emplace_back(x[3 * i], x[3 * i + 1], x[3 * i + 2]);
      p.v.emplace_back(v[3 * i], v[3 * i + 1], v[3 * i + 2]);
    }
    if (format_version_ == 2) in.verify_root_datasets();
    std::string row = frame ? frame_label(f.file) : g;  // "disc.frames/000003.h5:" or "/frames/000003"
    if (!row.empty() && row.back() == ':') row.pop_back();
    row += row.empty() ? "row" : " row";
    validate(p, [&](std::size_t i) { return fmt::format("{} {}", row, i); });
    return p;
  }

  RunTimeSeries timeseries() const {
    RunTimeSeries ts;
    if (format_version_ == 1) {
      read_rows(head_, ts, true);
      return ts;
    }
    if (!frame_file_) {
      Hid group(head_.make(H5Gopen2(head_.id(), "/timeseries", H5P_DEFAULT), "/timeseries", "missing"),
                H5Gclose);
      if (head_.has_attr(group, "dt_limiter_names"))
        ts.dt_limiter_names = head_.strings(group, true, "/timeseries", "dt_limiter_names");
    }
    // The rows are spread over the frame files (those since the frame before) and the end record
    // (those after the last frame): concatenated in that order.
    if (frame_file_) {
      read_rows(head_, ts, false);
      return ts;
    }
    for (const FrameMeta& f : meta(false).frames)
      read_rows(H5In(f.file, head_.path(), frame_label(f.file)), ts, false);
    const auto end = sim::io::end_record_path(head_.path());
    std::error_code ec;
    if (std::filesystem::exists(end, ec))
      read_rows(H5In(end.string(), head_.path(), frame_label(end)), ts, false);
    return ts;
  }

  RunEndRecord end_record() const {
    RunEndRecord r;
    r.format_version = frame_file_ ? 0 : format_version_;  // a frame file alone: not known
    if (format_version_ == 1 || frame_file_) return r;
    const auto path = sim::io::end_record_path(head_.path());
    std::error_code ec;
    if (!std::filesystem::exists(path, ec)) return r;
    const H5In end(path.string(), head_.path(), frame_label(path));
    const hid_t f = end.id();
    r.recorded = true;
    r.status = end.string_attr(f, "/", "status");
    r.reason = end.string_attr(f, "/", "reason");
    r.message = end.string_attr(f, "/", "message");
    r.time = end.finite(end.number<double>(f, "/", "time"), "/@time");
    r.step = end.number<std::int64_t>(f, "/", "step");
    if (r.status != "completed" && r.status != "stopped" && r.status != "interrupted")
      end.fail("/@status", fmt::format("unknown end status '{}'", r.status));
    return r;
  }

 private:
  // "disc.frames/000003.h5:": a file of the run as named in messages, relative to the head's folder.
  std::string frame_label(const std::filesystem::path& file) const {
    const auto rel = file.parent_path() == std::filesystem::path(head_.path()).parent_path()
                         ? file.filename()
                         : file.parent_path().filename() / file.filename();
    return rel.string() + ":";
  }

  // A frame's attributes: of the group g in a format-1 file, of the root of a frame file.
  static FrameMeta frame_meta(const H5In& in, const std::string& g, std::int64_t index) {
    const std::string where = g.empty() ? "/" : g;
    Hid group(in.make(H5Gopen2(in.id(), where.c_str(), H5P_DEFAULT), where, "cannot open group"), H5Gclose);
    if (index >= 0) {  // a frame file of a run: its own index must match its name
      const auto k = in.number<std::int64_t>(group, where, "frame");
      if (k != index) in.fail("/@frame", fmt::format("frame {} in a file named as frame {}", k, index));
    }
    const std::string at = g.empty() ? "/@" : g + "/@";
    return {in.path(), g, in.finite(in.number<double>(group, where, "time"), at + "time"),
            in.finite(in.number<double>(group, where, "time_since_contact"), at + "time_since_contact"),
            in.number<std::int64_t>(group, where, "step")};
  }

  // Appends the /timeseries rows of `in` to ts (format 1: the whole series, and its limiter names).
  static void read_rows(const H5In& in, RunTimeSeries& ts, bool whole) {
    Hid group(in.make(H5Gopen2(in.id(), "/timeseries", H5P_DEFAULT), "/timeseries", "missing"), H5Gclose);
    if (whole && in.has_attr(group, "dt_limiter_names"))
      ts.dt_limiter_names = in.strings(group, true, "/timeseries", "dt_limiter_names");
    std::vector<std::string> names;
    if (in.has_attr(group, "column_names"))
      names = in.strings(group, true, "/timeseries", "column_names");
    else if (whole)
      names = in.link_names(group, "/timeseries");
    if (names.empty()) return;  // a frame file written before the first row
    if (ts.names.empty()) {
      ts.names = names;
      for (const auto& n : names) ts.columns[n];
    } else if (names != ts.names) {
      in.fail("/timeseries/@column_names", "the columns differ from those of the frames before");
    }
    std::optional<std::size_t> rows;
    for (const std::string& name : names) {
      const std::string ds = "/timeseries/" + name;
      auto column = in.doubles(ds, std::nullopt, 1, true);
      for (std::size_t r = 0; r < column.size(); ++r)
        if (!std::isfinite(column[r])) in.fail(ds, fmt::format("row {} is {}", r, column[r]));
      if (rows && *rows != column.size())
        in.fail(ds, fmt::format("has {} rows, other columns have {}", column.size(), *rows));
      rows = column.size();
      auto& all = ts.columns[name];
      all.insert(all.end(), column.begin(), column.end());
    }
  }

  // Said once per file and process: a format-1 file has no checksums, so damage goes unnoticed.
  static void note_no_checksums(const std::string& path) {
    static std::mutex mutex;
    static std::set<std::string> told;
    const std::lock_guard<std::mutex> lock(mutex);
    if (told.insert(path).second)
      std::fprintf(stderr,
                   "note: %s is a run file of format 1 (before the frame-per-file layout): it carries no "
                   "checksums, so damage to its data cannot be detected\n",
                   path.c_str());
  }

  H5In head_;
  bool frame_file_ = false;
  int format_version_ = 0;
};

// ---------------------------------------------------------------- CSV

// Column lookup shared by CSV and LAMMPS: lower-case names -> index.
struct Columns {
  std::map<std::string, std::size_t> index;
  std::optional<std::size_t> find(std::initializer_list<const char*> names) const {
    for (const char* n : names)
      if (auto it = index.find(n); it != index.end()) return it->second;
    return std::nullopt;
  }
};

Columns make_columns(const std::vector<std::string>& names, const std::string& file,
                     const std::string& where) {
  Columns c;
  for (std::size_t k = 0; k < names.size(); ++k) {
    std::string n = lower(names[k]);
    if (n.size() >= 2 && n.front() == '"' && n.back() == '"') n = n.substr(1, n.size() - 2);
    if (!n.empty() && !c.index.emplace(n, k).second)
      throw InputError(file, where, fmt::format("column '{}' appears twice", n));
  }
  return c;
}

// Reads one table row into p; `col` gives each quantity's column (nullopt: absent).
struct RowLayout {
  std::size_t x, y, vx, vy;
  std::optional<std::size_t> z, vz, mass, type, damage, id, von_mises;
};

double field_double(const std::vector<std::string>& f, std::size_t k, const std::vector<std::string>& names,
                    const std::string& file, const std::string& where) {
  const auto v = to_double(f[k]);
  if (!v)
    throw InputError(file, where, fmt::format("column '{}': '{}' is not a number", names[k], shown(f[k])));
  return *v;
}

std::int64_t field_int(const std::vector<std::string>& f, std::size_t k,
                       const std::vector<std::string>& names, const std::string& file,
                       const std::string& where) {
  const auto v = to_int(f[k]);
  if (!v)
    throw InputError(file, where, fmt::format("column '{}': '{}' is not an integer", names[k], shown(f[k])));
  return *v;
}

void read_row(const std::vector<std::string>& f, const RowLayout& L, const std::vector<std::string>& names,
              const ReadOptions& opt, const std::string& file, const std::string& where, ParticleSet& p) {
  auto d = [&](std::size_t k) { return field_double(f, k, names, file, where); };
  p.x.emplace_back(d(L.x), d(L.y), L.z ? d(*L.z) : 0.0);
  p.v.emplace_back(d(L.vx), d(L.vy), L.vz ? d(*L.vz) : 0.0);
  if (L.mass) {
    p.mass.push_back(d(*L.mass));
  } else if (opt.mass) {  // no mass column: one mass for all (--mass)
    p.mass.push_back(*opt.mass);
  } else {  // LAMMPS without a mass column: mass by atom type
    const std::int64_t t = field_int(f, *L.type, names, file, where);
    const bool fits = t >= std::numeric_limits<int>::min() && t <= std::numeric_limits<int>::max();
    const auto it = fits ? opt.type_mass.find(static_cast<int>(t)) : opt.type_mass.end();
    if (it == opt.type_mass.end())
      throw InputError(
          file, where,
          fmt::format("atom type {} has no mass: the file has no mass column; give --type-mass {}=VALUE "
                      "(kg) for it, or --mass VALUE for every atom",
                      t, t));
    p.mass.push_back(it->second);
  }
  p.damage.push_back(L.damage ? d(*L.damage) : 0.0);
  if (L.von_mises) p.von_mises.push_back(d(*L.von_mises));
  p.id.push_back(L.id ? field_int(f, *L.id, names, file, where) : static_cast<std::int64_t>(p.id.size()));
}

std::size_t require(const Columns& c, std::initializer_list<const char*> names, const std::string& file,
                    const std::string& where) {
  if (auto k = c.find(names)) return *k;
  throw InputError(file, where, fmt::format("missing required column '{}'", *names.begin()));
}

std::optional<std::size_t> damage_column(const Columns& c, const ReadOptions& opt, const std::string& file,
                                         const std::string& where) {
  if (!opt.damage_column) return c.find({"damage", "c_damage"});
  const std::string name = lower(*opt.damage_column);
  if (auto it = c.index.find(name); it != c.index.end()) return it->second;
  throw InputError(file, where, fmt::format("damage column '{}' (--damage-column) not found", name));
}

// The mass column: the one ReadOptions::mass_column names (which must exist), else "mass".
std::optional<std::size_t> mass_column(const Columns& c, const ReadOptions& opt, const std::string& file,
                                       const std::string& where) {
  if (!opt.mass_column) return c.find({"mass"});
  const std::string name = lower(*opt.mass_column);
  if (auto it = c.index.find(name); it != c.index.end()) return it->second;
  throw InputError(file, where, fmt::format("mass column '{}' (--mass-column) not found", name));
}

// 2D when asked, or when every z is the same; then z and vz are set to 0 as ParticleSet expects.
void settle_dim(ParticleSet& p, std::optional<int> forced, bool has_z) {
  const bool flat =
      std::all_of(p.x.begin(), p.x.end(), [&](const auto& x) { return x.z() == p.x.front().z(); });
  p.dim = forced.value_or(has_z && !flat ? 3 : 2);
  if (p.dim == 2)
    for (std::size_t i = 0; i < p.size(); ++i) p.x[i].z() = p.v[i].z() = 0.0;
}

ParticleSet read_csv(const std::string& file, const ReadOptions& opt) {
  std::ifstream is(file);
  if (!is) throw InputError(file, "", std::string("cannot open: ") + std::strerror(errno));
  ParticleSet p;
  p.source = file;
  std::vector<std::string> names;
  Columns cols;
  RowLayout L{};
  std::vector<std::size_t> line_of;  // particle -> line, for messages
  std::string line;
  for (std::size_t lineno = 1; std::getline(is, line); ++lineno) {
    if (lineno == 1 && line.rfind("\xEF\xBB\xBF", 0) == 0) line.erase(0, 3);  // UTF-8 byte-order mark
    const std::string t = trim(line);
    if (t.empty() || t.front() == '#') continue;
    const std::string where = fmt::format("line {}", lineno);
    if (names.empty()) {  // the header
      names = split(t, ',');
      cols = make_columns(names, file, where);
      L.x = require(cols, {"x"}, file, where);
      L.y = require(cols, {"y"}, file, where);
      L.vx = require(cols, {"vx"}, file, where);
      L.vy = require(cols, {"vy"}, file, where);
      L.mass = mass_column(cols, opt, file, where);
      if (!L.mass && !opt.mass)
        throw InputError(file, where,
                         "missing required column 'mass'; give --mass VALUE (kg, every particle) or "
                         "--mass-column NAME");
      L.z = cols.find({"z"});
      if (L.z) L.vz = require(cols, {"vz"}, file, where);
      L.damage = damage_column(cols, opt, file, where);
      L.id = cols.find({"id"});
      L.von_mises = cols.find({"von_mises"});
      continue;
    }
    const auto f = split(t, ',');
    if (f.size() != names.size())
      throw InputError(file, where, fmt::format("expected {} fields, found {}", names.size(), f.size()));
    read_row(f, L, names, opt, file, where, p);
    line_of.push_back(lineno);
  }
  if (names.empty()) throw InputError(file, "", "no header row (empty file?)");
  settle_dim(p, opt.dim, L.z.has_value());
  validate(p, [&](std::size_t i) { return fmt::format("line {}", line_of[i]); });
  return p;
}

// ---------------------------------------------------------------- LAMMPS text dump (dump custom)

struct Snapshot {
  std::optional<double> time;        // from ITEM: TIME, if the dump has it
  std::size_t atoms = 0;             // NUMBER OF ATOMS
  std::size_t found = 0;             // atom lines actually present (< atoms: truncated)
  std::vector<std::string> columns;  // from ITEM: ATOMS
  std::streampos first_atom;         // where the atom lines start
  std::size_t first_line = 0;
};

// One pass over headers, skipping atom lines unparsed, so a long dump costs one read.
std::vector<Snapshot> scan_dump(std::ifstream& is, const std::string& file) {
  std::vector<Snapshot> snaps;
  std::optional<double> pending_time;
  std::string line;
  std::size_t lineno = 0;
  auto value_line = [&](const std::string& item) {
    if (!std::getline(is, line))
      throw InputError(file, fmt::format("line {}", lineno), "truncated file: no value after ITEM: " + item);
    ++lineno;
    return trim(line);
  };
  auto need_snapshot = [&](const std::string& item) -> Snapshot& {
    if (snaps.empty())
      throw InputError(file, fmt::format("line {}", lineno), "ITEM: " + item + " before ITEM: TIMESTEP");
    return snaps.back();
  };
  while (std::getline(is, line)) {
    ++lineno;
    const std::string t = trim(line);
    if (t.empty()) continue;
    const std::string where = fmt::format("line {}", lineno);
    if (t.rfind("ITEM:", 0) != 0)
      throw InputError(file, where, "expected an ITEM: line, found '" + shown(t) + "'");
    const std::string item = trim(std::string_view(t).substr(5));
    if (item == "UNITS") {
      value_line(item);
    } else if (item == "TIME") {
      pending_time = to_double(value_line(item));
      if (!pending_time || !std::isfinite(*pending_time))
        throw InputError(file, fmt::format("line {}", lineno), "ITEM: TIME value is not a finite number");
    } else if (item == "TIMESTEP") {
      if (!to_int(value_line(item)))
        throw InputError(file, fmt::format("line {}", lineno), "ITEM: TIMESTEP value is not an integer");
      snaps.emplace_back().time = std::exchange(pending_time, std::nullopt);
    } else if (item == "NUMBER OF ATOMS") {
      Snapshot& s = need_snapshot(item);
      const auto n = to_int(value_line(item));
      if (!n || *n < 0) throw InputError(file, fmt::format("line {}", lineno), "bad NUMBER OF ATOMS");
      s.atoms = static_cast<std::size_t>(*n);
    } else if (item.rfind("BOX BOUNDS", 0) == 0) {
      for (int k = 0; k < 3; ++k) value_line(item);
    } else if (item.rfind("ATOMS", 0) == 0) {
      Snapshot& s = need_snapshot("ATOMS");
      s.columns = split_ws(item.substr(5));
      s.first_atom = is.tellg();
      s.first_line = lineno + 1;
      while (s.found < s.atoms && is.peek() != std::char_traits<char>::eof()) {
        is.ignore(std::numeric_limits<std::streamsize>::max(), '\n');
        ++s.found;
      }
      lineno += s.found;
    } else {
      throw InputError(file, where, "unknown item 'ITEM: " + shown(item) + "'");
    }
  }
  if (snaps.empty()) throw InputError(file, "", "no ITEM: TIMESTEP in file");
  return snaps;
}

ParticleSet read_lammps(const std::string& file, const ReadOptions& opt) {
  std::ifstream is(file, std::ios::binary);
  if (!is) throw InputError(file, "", std::string("cannot open: ") + std::strerror(errno));
  const std::vector<Snapshot> snaps = scan_dump(is, file);
  std::vector<double> times;
  if (std::all_of(snaps.begin(), snaps.end(), [](const Snapshot& s) { return s.time.has_value(); }))
    for (const Snapshot& s : snaps) times.push_back(*s.time);
  const std::size_t k = choose_snapshot(file, snaps.size(), times, opt);
  const Snapshot& s = snaps[k];
  const std::string head = fmt::format("snapshot {} (line {})", k, s.first_line - 1);
  if (s.columns.empty()) throw InputError(file, head, "truncated file: no ITEM: ATOMS section");
  if (s.found < s.atoms)
    throw InputError(file, head, fmt::format("truncated file: {} of {} atom lines", s.found, s.atoms));

  const Columns cols = make_columns(s.columns, file, head);
  RowLayout L{};
  L.x = require(cols, {"x", "xu"}, file, head);
  L.y = require(cols, {"y", "yu"}, file, head);
  L.z = cols.find({"z", "zu"});
  L.vx = require(cols, {"vx"}, file, head);
  L.vy = require(cols, {"vy"}, file, head);
  L.vz = cols.find({"vz"});
  L.mass = mass_column(cols, opt, file, head);
  L.type = cols.find({"type"});
  if (!L.mass && !opt.mass && (!L.type || opt.type_mass.empty()))
    throw InputError(file, head,
                     std::string("missing required column 'mass'; give --mass VALUE (kg, every atom)") +
                         (L.type ? ", --type-mass TYPE=VALUE for each atom type" : "") +
                         " or --mass-column NAME");
  L.damage = damage_column(cols, opt, file, head);
  L.id = cols.find({"id"});
  L.von_mises = cols.find({"von_mises", "c_von_mises"});

  ParticleSet p;
  p.source = file;
  p.time = s.time.value_or(0.0);
  is.clear();
  is.seekg(s.first_atom);
  std::string line;
  for (std::size_t a = 0; a < s.atoms; ++a) {
    std::getline(is, line);
    const std::string where = fmt::format("line {}", s.first_line + a);
    const auto f = split_ws(line);
    if (f.size() != s.columns.size())
      throw InputError(file, where, fmt::format("expected {} values, found {}", s.columns.size(), f.size()));
    read_row(f, L, s.columns, opt, file, where, p);
  }
  settle_dim(p, opt.dim, L.z.has_value());
  validate(p, [&](std::size_t i) { return fmt::format("line {}", s.first_line + i); });
  return p;
}

}  // namespace

// ---------------------------------------------------------------- entry points

InputFormat detect_format(const std::string& path) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec))
    throw InputError(path, "", "is a directory, not a snapshot file");
  std::ifstream is(path, std::ios::binary);
  if (!is) throw InputError(path, "", std::string("cannot open: ") + std::strerror(errno));
  char sig[8] = {};
  is.read(sig, sizeof sig);
  if (is.gcount() == 0) throw InputError(path, "", "empty file");
  if (is.gcount() == 8 && std::memcmp(sig, "\x89HDF\r\n\x1a\n", 8) == 0) return InputFormat::kSphfracHdf5;
  is.clear();
  is.seekg(0);
  std::string line, first;
  for (int k = 0; k < 64 && first.empty() && std::getline(is, line); ++k) first = trim(line);
  if (first.rfind("ITEM:", 0) == 0) return InputFormat::kLammpsDump;
  const std::string ext = lower(std::filesystem::path(path).extension().string());
  if (ext == ".h5" || ext == ".hdf5") return InputFormat::kSphfracHdf5;
  if (ext == ".dump" || ext == ".lammpstrj") return InputFormat::kLammpsDump;
  if (ext == ".csv" || first.find(',') != first.npos) return InputFormat::kCsv;
  throw InputError(path, "",
                   "unknown format (expected a sphfrac .h5 run, a .csv table or a LAMMPS text dump)");
}

namespace {
// Backstop for corrupt sizes that pass every check: out of memory is bad input, not a crash.
template <class F>
auto guarded(const std::string& path, F&& read) {
  try {
    return read();
  } catch (const std::bad_alloc&) {
    throw InputError(path, "", "out of memory while reading (corrupt sizes?)");
  } catch (const std::length_error&) {
    throw InputError(path, "", "implausible sizes (corrupt file?)");
  }
}
}  // namespace

ParticleSet read_particles(const std::string& path, const ReadOptions& opt) {
  return guarded(path, [&] {
    switch (detect_format(path)) {
      case InputFormat::kSphfracHdf5:
        return RunFile(path).particles(opt);
      case InputFormat::kLammpsDump:
        return read_lammps(path, opt);
      case InputFormat::kCsv:
        break;
    }
    return read_csv(path, opt);
  });
}

RunTimeSeries read_timeseries(const std::string& h5_path) {
  return guarded(h5_path, [&] { return RunFile(h5_path).timeseries(); });
}

RunMeta read_run_meta(const std::string& h5_path, bool frame_attributes) {
  return guarded(h5_path, [&] { return RunFile(h5_path).meta(frame_attributes); });
}

RunEndRecord read_run_end(const std::string& h5_path) {
  return guarded(h5_path, [&] { return RunFile(h5_path).end_record(); });
}

std::string RunEndRecord::summary() const {
  if (format_version == 0) return "not known (a frame file read on its own)";
  if (format_version == 1) return "not recorded (a run file of format 1 has no end record)";
  if (!recorded) return "unfinished: no end record (the run was killed, or is still running)";
  if (status == "completed") return fmt::format("completed at t = {:.4g} ms (step {})", time * 1e3, step);
  if (status == "stopped")
    return fmt::format("stopped by the health check '{}' at t = {:.4g} ms (step {})", reason, time * 1e3,
                       step);
  return fmt::format("interrupted by {} at t = {:.4g} ms (step {})", reason, time * 1e3, step);
}

}  // namespace analysis
