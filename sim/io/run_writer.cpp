#include "sim/io/run_writer.hpp"

#include <fmt/format.h>
#include <hdf5.h>
#include <spdlog/spdlog.h>
#include <sys/resource.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <set>
#include <string>
#include <system_error>
#include <utility>
#include <vector>

#include "sim/io/hdf5_support.hpp"
#include "sim/io/xdmf_writer.hpp"

namespace sim::io {
namespace {

// Time-series chunk: 1024 doubles = 8 KiB, a few chunks per typical run, cheap to extend.
constexpr hsize_t kChunkRows = 1024;
// Bytes the run file may still grow by: the free space of its file system and, if the process has
// one, the file-size limit (RLIMIT_FSIZE). Unknown: as much as asked for.
std::uintmax_t room_to_grow(const std::filesystem::path& file) {
  std::error_code ec;
  std::uintmax_t room =
      std::filesystem::space(file.parent_path().empty() ? "." : file.parent_path(), ec).available;
  if (ec) room = std::numeric_limits<std::uintmax_t>::max();
  rlimit limit{};
  if (::getrlimit(RLIMIT_FSIZE, &limit) == 0 && limit.rlim_cur != RLIM_INFINITY) {
    const std::uintmax_t size = std::filesystem::file_size(file, ec);
    room = std::min<std::uintmax_t>(room, limit.rlim_cur > size ? limit.rlim_cur - size : 0);
  }
  return room;
}

bool bad_name(const std::string& name) { return name.empty() || name == "." || name.find('/') != name.npos; }

// Why a frame must be refused, or "" if it is fine. Checked before anything is written.
std::string frame_problem(const Frame& f) {
  if (!std::isfinite(f.time) || !std::isfinite(f.time_since_contact))
    return fmt::format("time {} / time_since_contact {} is not finite", f.time, f.time_since_contact);
  const std::size_t n = f.id.size();
  std::vector<std::int64_t> ids = f.id;
  std::sort(ids.begin(), ids.end());
  if (auto dup = std::adjacent_find(ids.begin(), ids.end()); dup != ids.end())
    return fmt::format("duplicate particle id {}", *dup);
  std::set<std::string> names;
  for (const FrameField& field : f.fields) {
    if (bad_name(field.name) || field.name == "id") return fmt::format("invalid field name '{}'", field.name);
    if (!names.insert(field.name).second) return fmt::format("field '{}' given twice", field.name);
    if (field.components < 1 || field.data.size() != n * static_cast<std::size_t>(field.components))
      return fmt::format("field '{}' has {} values, expected {} particles x {} components", field.name,
                         field.data.size(), n, field.components);
    for (std::size_t k = 0; k < field.data.size(); ++k) {
      if (!std::isfinite(field.data[k]))
        return fmt::format("field '{}' is {} for particle id {} (component {})", field.name, field.data[k],
                           f.id[k / field.components], k % field.components);
    }
  }
  const auto pos = std::find_if(f.fields.begin(), f.fields.end(),
                                [](const FrameField& field) { return field.name == "position"; });
  if (pos == f.fields.end()) return "no 'position' field";
  if (pos->components != 3) return "'position' must have 3 components (z = 0 in 2D)";
  return {};
}

}  // namespace

struct RunWriter::Impl {
  std::filesystem::path h5_path, xdmf_path;
  Hid file;
  std::vector<XdmfFrame> frames;
  std::string xdmf_grids;  // the frames' <Grid> blocks, each formatted once
  void add_frame(XdmfFrame f) {
    xdmf_grids += xdmf_grid_text(h5_path.filename().string(), f);
    frames.push_back(std::move(f));
  }
  std::vector<std::string> ts_names;            // fixed by the first row
  std::vector<std::vector<double>> ts_pending;  // per column: rows not yet in the file
  std::vector<Hid> ts_datasets;                 // created at the first write
  hsize_t ts_rows_written = 0;

  [[noreturn]] void fail(const std::string& what) const {
    throw OutputError(h5_path, what + ": " + hdf5_reason());
  }
  hid_t make(hid_t id, const std::string& what) const {
    if (id < 0) fail(what);
    return id;
  }
  void ok(herr_t status, const std::string& what) const {
    if (status < 0) fail(what);
  }

  void attr_number(hid_t obj, const char* name, hid_t file_type, hid_t mem_type, const void* value) const {
    Hid space(make(H5Screate(H5S_SCALAR), "dataspace"), H5Sclose);
    Hid attr(make(H5Acreate2(obj, name, file_type, space, H5P_DEFAULT, H5P_DEFAULT),
                  std::string("attribute ") + name),
             H5Aclose);
    ok(H5Awrite(attr, mem_type, value), std::string("write attribute ") + name);
  }
  void attr_double(hid_t obj, const char* name, double v) const {
    attr_number(obj, name, H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, &v);
  }
  void attr_int64(hid_t obj, const char* name, std::int64_t v) const {
    attr_number(obj, name, H5T_STD_I64LE, H5T_NATIVE_INT64, &v);
  }
  void attr_uint64(hid_t obj, const char* name, std::uint64_t v) const {
    attr_number(obj, name, H5T_STD_U64LE, H5T_NATIVE_UINT64, &v);
  }
  // One string (scalar) or a 1-D array of strings, as an attribute of obj or a dataset in it.
  void write_strings(hid_t obj, const char* name, const std::vector<std::string>& values, bool scalar,
                     bool dataset) const {
    const PackedStrings p = pack(values);
    const hsize_t n = values.size();
    const std::string what = std::string(dataset ? "dataset " : "attribute ") + name;
    Hid space(make(scalar ? H5Screate(H5S_SCALAR)
                   : n    ? H5Screate_simple(1, &n, nullptr)
                          : H5Screate(H5S_NULL),
                   "dataspace"),
              H5Sclose);
    if (dataset) {
      Hid ds(make(H5Dcreate2(obj, name, p.type, space, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), what),
             H5Dclose);
      if (n) ok(H5Dwrite(ds, p.type, H5S_ALL, H5S_ALL, H5P_DEFAULT, p.bytes.data()), "write " + what);
    } else {
      Hid attr(make(H5Acreate2(obj, name, p.type, space, H5P_DEFAULT, H5P_DEFAULT), what), H5Aclose);
      if (n) ok(H5Awrite(attr, p.type, p.bytes.data()), "write " + what);
    }
  }
  void attr_string(hid_t obj, const char* name, const std::string& value) const {
    write_strings(obj, name, {value}, true, false);
  }
  void attr_strings(hid_t obj, const char* name, const std::vector<std::string>& values) const {
    write_strings(obj, name, values, false, false);
  }
  void write_scene(const std::string& toml) const { write_strings(file, "/scene", {toml}, true, true); }

  // N values (rank 1) or N x components (rank 2), contiguous.
  void write_array(hid_t group, const std::string& name, const std::string& full, hid_t file_type,
                   hid_t mem_type, const void* data, std::size_t n, int components) const {
    const hsize_t dims[2] = {n, static_cast<hsize_t>(components)};
    Hid space(make(H5Screate_simple(components == 1 ? 1 : 2, dims, nullptr), "dataspace"), H5Sclose);
    Hid ds(make(H5Dcreate2(group, name.c_str(), file_type, space, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT),
                "create " + full),
           H5Dclose);
    if (n > 0) ok(H5Dwrite(ds, mem_type, H5S_ALL, H5S_ALL, H5P_DEFAULT, data), "write " + full);
  }

  void create_timeseries_datasets() {
    Hid group(make(H5Gopen2(file, "/timeseries", H5P_DEFAULT), "open /timeseries"), H5Gclose);
    attr_strings(group, "column_names", ts_names);  // keeps the column order (links list by name)
    const hsize_t zero = 0, unlimited = H5S_UNLIMITED;
    Hid space(make(H5Screate_simple(1, &zero, &unlimited), "dataspace"), H5Sclose);
    Hid dcpl(make(H5Pcreate(H5P_DATASET_CREATE), "dataset property list"), H5Pclose);
    ok(H5Pset_chunk(dcpl, 1, &kChunkRows), "set chunk");
    for (const std::string& name : ts_names) {
      ts_datasets.emplace_back(
          make(H5Dcreate2(group, name.c_str(), H5T_IEEE_F64LE, space, H5P_DEFAULT, dcpl, H5P_DEFAULT),
               "create /timeseries/" + name),
          H5Dclose);
    }
  }

  // A write that runs out of space leaves HDF5's superblock pointing past the end of the file, and
  // such a file no longer opens; so a write that would not fit is refused before it starts, and
  // the file keeps everything written so far. (Another process filling the disk in between can
  // still defeat this; HDF5 1.10 has no way to undo a half-done write.)
  void require_room(std::uintmax_t bytes, const std::string& what) const {
    const std::uintmax_t need = bytes + bytes / 10 + kMetadataMargin;
    const std::uintmax_t room = room_to_grow(h5_path);
    if (room < need)
      throw OutputError(h5_path,
                        fmt::format("disk full: {} needs about {} kB, the file can grow by {} kB only; the "
                                    "file holds everything written before",
                                    what, need / 1024, room / 1024));
  }
  static constexpr std::uintmax_t kMetadataMargin = 64 * 1024;

  void write_pending_rows() {
    if (ts_names.empty() || ts_pending.front().empty()) return;
    require_room(ts_names.size() * ts_pending.front().size() * sizeof(double), "the time-series rows");
    if (ts_datasets.empty()) create_timeseries_datasets();
    const hsize_t add = ts_pending.front().size();
    const hsize_t total = ts_rows_written + add;
    for (std::size_t c = 0; c < ts_names.size(); ++c) {
      const std::string what = "append to /timeseries/" + ts_names[c];
      ok(H5Dset_extent(ts_datasets[c], &total), what);
      Hid fspace(make(H5Dget_space(ts_datasets[c]), what), H5Sclose);
      ok(H5Sselect_hyperslab(fspace, H5S_SELECT_SET, &ts_rows_written, nullptr, &add, nullptr), what);
      Hid mspace(make(H5Screate_simple(1, &add, nullptr), what), H5Sclose);
      ok(H5Dwrite(ts_datasets[c], H5T_NATIVE_DOUBLE, mspace, fspace, H5P_DEFAULT, ts_pending[c].data()),
         what);
    }
    ts_rows_written = total;
    for (auto& column : ts_pending) column.clear();
  }
};

RunWriter::RunWriter(const std::filesystem::path& h5_path, const RunInfo& info)
    : impl_(std::make_unique<Impl>()) {
  Impl& m = *impl_;
  m.h5_path = h5_path;
  m.xdmf_path = std::filesystem::path(h5_path).replace_extension(".xdmf");
  if (info.dimension != 2 && info.dimension != 3)
    throw OutputError(h5_path, fmt::format("dimension must be 2 or 3, got {}", info.dimension));
  SilenceHdf5 silence;
  Hid fapl(m.make(H5Pcreate(H5P_FILE_ACCESS), "file access list"), H5Pclose);
  // No file lock: ParaView or `sphfrac analyze` may read the frames flushed so far while the run goes on.
  m.ok(H5Pset_file_locking(fapl, false, true), "disable file locking");
  // The 1.8 file format and later: groups keep their links in the object header (or a fractal
  // heap) instead of the old symbol table with its local heap, whose free list a crash mid-write
  // could leave corrupt ("bad heap free list"). Readable by HDF5 1.8 and every tool since.
  m.ok(H5Pset_libver_bounds(fapl, H5F_LIBVER_V18, H5F_LIBVER_V18), "set the file format version");
  // Created under a staging name and renamed once its header is flushed: H5Fcreate writes no
  // signature until the first flush, so a kill in between would otherwise leave RUN.h5 unreadable
  // (or a previous run's RUN.h5 truncated). After a kill, readers see no file, the old file or a
  // valid new one (no fsync: a power loss may still lose what the OS had not written).
  const std::filesystem::path staging = std::filesystem::path(h5_path) += ".new.tmp";
  try {
    m.file = Hid(m.make(H5Fcreate(staging.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, fapl),
                        "cannot create HDF5 file " + staging.filename().string()),
                 H5Fclose);
    Hid root(m.make(H5Gopen2(m.file, "/", H5P_DEFAULT), "open /"), H5Gclose);
    m.attr_string(root, "format", "sphfrac-run");
    m.attr_int64(root, "format_version", 1);
    m.attr_int64(root, "dimension", info.dimension);
    m.attr_double(root, "spacing", info.spacing);
    m.attr_double(root, "smoothing_length", info.smoothing_length);
    m.attr_uint64(root, "seed", info.seed);
    m.attr_string(root, "version", info.version);
    m.attr_string(root, "scene_file", info.scene_file);
    m.write_scene(info.scene_toml);
    Hid frames(m.make(H5Gcreate2(m.file, "/frames", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), "create /frames"),
               H5Gclose);
    Hid series(m.make(H5Gcreate2(m.file, "/timeseries", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT),
                      "create /timeseries"),
               H5Gclose);
    m.attr_strings(series, "dt_limiter_names", info.limiter_names);
    m.ok(H5Fflush(m.file, H5F_SCOPE_GLOBAL), "flush the header");
    std::error_code ec;
    std::filesystem::rename(staging, h5_path, ec);  // an open HDF5 file keeps working under its new name
    if (ec)
      throw OutputError(h5_path, "rename from " + staging.filename().string() + " failed: " + ec.message());
  } catch (...) {
    m.file.reset();  // a half-made staging file is of no use to anyone
    std::error_code ignored;
    std::filesystem::remove(staging, ignored);
    throw;
  }
  flush();  // an empty run is already a valid file with a valid (empty) XDMF
}

void disable_hdf5_exit_cleanup() { H5dont_atexit(); }

RunWriter::RunWriter() : impl_(std::make_unique<Impl>()) {}

namespace {
// Collects the frame groups' names (/frames/NNNNNN, in name order = write order).
herr_t collect_name(hid_t, const char* name, const H5L_info_t*, void* out) {
  static_cast<std::vector<std::string>*>(out)->emplace_back(name);
  return 0;
}
}  // namespace

RunWriter RunWriter::reopen(const std::filesystem::path& h5_path) {
  RunWriter w;
  Impl& m = *w.impl_;
  m.h5_path = h5_path;
  m.xdmf_path = std::filesystem::path(h5_path).replace_extension(".xdmf");
  SilenceHdf5 silence;
  Hid fapl(m.make(H5Pcreate(H5P_FILE_ACCESS), "file access list"), H5Pclose);
  m.ok(H5Pset_file_locking(fapl, false, true), "disable file locking");
  m.file = Hid(m.make(H5Fopen(h5_path.c_str(), H5F_ACC_RDWR, fapl), "cannot open the run file"), H5Fclose);
  // Frames: the XDMF index is rebuilt from the groups themselves.
  Hid frames(m.make(H5Gopen2(m.file, "/frames", H5P_DEFAULT), "open /frames"), H5Gclose);
  std::vector<std::string> names;
  m.ok(H5Literate(frames, H5_INDEX_NAME, H5_ITER_INC, nullptr, collect_name, &names), "list /frames");
  std::erase_if(names, [](const std::string& n) {  // a staging group left by a crash is not a frame
    return n.empty() || n.find_first_not_of("0123456789") != std::string::npos;
  });
  for (const std::string& name : names) {
    const std::string group = "/frames/" + name;
    Hid g(m.make(H5Gopen2(m.file, group.c_str(), H5P_DEFAULT), "open " + group), H5Gclose);
    XdmfFrame xf{group, 0.0, 0, {}};
    Hid time(m.make(H5Aopen(g, "time", H5P_DEFAULT), group + " time"), H5Aclose);
    Hid time_space(m.make(H5Aget_space(time), group + " time"), H5Sclose);
    if (H5Sget_simple_extent_npoints(time_space) != 1) m.fail(group + " time is not a single value");
    m.ok(H5Aread(time, H5T_NATIVE_DOUBLE, &xf.time), "read " + group + " time");
    std::vector<std::string> datasets;
    m.ok(H5Literate(g, H5_INDEX_NAME, H5_ITER_INC, nullptr, collect_name, &datasets), "list " + group);
    for (const std::string& field : datasets) {
      Hid ds(m.make(H5Dopen2(g, field.c_str(), H5P_DEFAULT), "open " + group + "/" + field), H5Dclose);
      Hid space(m.make(H5Dget_space(ds), "dataspace"), H5Sclose);
      const int rank = H5Sget_simple_extent_ndims(space);
      if (rank < 1 || rank > 2) m.fail(group + "/" + field + " has rank " + std::to_string(rank));
      hsize_t dims[2] = {0, 1};
      H5Sget_simple_extent_dims(space, dims, nullptr);
      xf.particles = dims[0];
      if (field != "id") xf.fields.push_back({field, static_cast<int>(rank == 2 ? dims[1] : 1)});
    }
    m.add_frame(std::move(xf));
  }
  // Time series: columns in their stored order, appending after the rows already written.
  Hid series(m.make(H5Gopen2(m.file, "/timeseries", H5P_DEFAULT), "open /timeseries"), H5Gclose);
  if (H5Aexists(series, "column_names") > 0) {
    Hid attr(m.make(H5Aopen(series, "column_names", H5P_DEFAULT), "open column_names"), H5Aclose);
    Hid type(m.make(H5Aget_type(attr), "column_names type"), H5Tclose);
    Hid space(m.make(H5Aget_space(attr), "column_names space"), H5Sclose);
    const std::size_t size = H5Tget_size(type);
    std::vector<char> bytes(size * static_cast<std::size_t>(H5Sget_simple_extent_npoints(space)));
    m.ok(H5Aread(attr, type, bytes.data()), "read column_names");
    m.ts_names = unpack(bytes, size);
    m.ts_pending.resize(m.ts_names.size());
    for (const std::string& name : m.ts_names) {
      m.ts_datasets.emplace_back(
          m.make(H5Dopen2(series, name.c_str(), H5P_DEFAULT), "open /timeseries/" + name), H5Dclose);
      Hid s(m.make(H5Dget_space(m.ts_datasets.back()), "dataspace"), H5Sclose);
      hsize_t rows = 0;
      if (H5Sget_simple_extent_ndims(s) != 1) m.fail("/timeseries/" + name + " is not one column");
      H5Sget_simple_extent_dims(s, &rows, nullptr);
      if (m.ts_datasets.size() > 1 && rows != m.ts_rows_written)
        m.fail("time-series columns differ in length");
      m.ts_rows_written = rows;
    }
  }
  return w;
}

RunWriter::RunWriter(RunWriter&&) noexcept = default;

RunWriter::~RunWriter() {
  if (!impl_ || !impl_->file.valid()) return;
  try {
    close();
  } catch (const std::exception& e) {
    spdlog::error("{}", e.what());
  } catch (...) {
    spdlog::error("unknown error while closing {}", impl_->h5_path.string());
  }
}

void RunWriter::write_frame(const Frame& frame) {
  if (!impl_ || !impl_->file.valid()) throw OutputError({}, "write_frame on a closed RunWriter");
  Impl& m = *impl_;
  if (const std::string why = frame_problem(frame); !why.empty())
    throw OutputError(m.h5_path, "frame refused: " + why);
  SilenceHdf5 silence;
  const std::string group = fmt::format("/frames/{:06d}", m.frames.size());
  const std::size_t n = frame.id.size();
  std::uintmax_t bytes = n * sizeof(std::int64_t);
  for (const FrameField& f : frame.fields) bytes += f.data.size() * sizeof(double);
  if (!m.ts_names.empty()) bytes += m.ts_names.size() * m.ts_pending.front().size() * sizeof(double);
  m.require_room(bytes, "frame " + group);
  // Written under a staging name and linked into place only when complete, so a reader (and a
  // file left by a crash) never lists a half-written frame. Readers skip names that are not numbers.
  const std::string staging = "/frames/writing";
  try {
    H5Ldelete(m.file, staging.c_str(), H5P_DEFAULT);  // left by an earlier failure, if any
    H5Eclear2(H5E_DEFAULT);
    {
      Hid g(m.make(H5Gcreate2(m.file, staging.c_str(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT),
                   "create " + group),
            H5Gclose);
      m.attr_double(g, "time", frame.time);
      m.attr_double(g, "time_since_contact", frame.time_since_contact);
      m.attr_int64(g, "step", frame.step);
      m.write_array(g, "id", group + "/id", H5T_STD_I64LE, H5T_NATIVE_INT64, frame.id.data(), n, 1);
      for (const FrameField& f : frame.fields)
        m.write_array(g, f.name, group + "/" + f.name, H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, f.data.data(), n,
                      f.components);
    }
    m.ok(H5Fflush(m.file, H5F_SCOPE_GLOBAL), "flush " + group);
    m.ok(H5Lmove(m.file, staging.c_str(), m.file, group.c_str(), H5P_DEFAULT, H5P_DEFAULT), "link " + group);
  } catch (const OutputError&) {
    H5Ldelete(m.file, staging.c_str(), H5P_DEFAULT);  // best effort: no half-written frame stays listed
    H5Eclear2(H5E_DEFAULT);
    throw;
  }
  XdmfFrame xf{group, frame.time, n, {}};
  for (const FrameField& f : frame.fields) xf.fields.push_back({f.name, f.components});
  m.add_frame(std::move(xf));
  flush();
}

void RunWriter::append_timeseries(const TimeSeriesRow& row) {
  if (!impl_ || !impl_->file.valid()) throw OutputError({}, "append_timeseries on a closed RunWriter");
  Impl& m = *impl_;
  if (m.ts_names.empty()) {
    if (row.empty()) throw OutputError(m.h5_path, "time-series row has no columns");
    std::set<std::string> seen;
    for (const auto& [name, value] : row)
      if (bad_name(name) || !seen.insert(name).second)
        throw OutputError(m.h5_path, fmt::format("invalid or repeated time-series column '{}'", name));
  } else {
    if (row.size() != m.ts_names.size())
      throw OutputError(m.h5_path, fmt::format("time-series row has {} columns, the first row had {}",
                                               row.size(), m.ts_names.size()));
    for (std::size_t c = 0; c < row.size(); ++c)
      if (row[c].first != m.ts_names[c])
        throw OutputError(m.h5_path, fmt::format("time-series column {} is '{}', the first row had '{}'", c,
                                                 row[c].first, m.ts_names[c]));
  }
  for (const auto& [name, value] : row)
    if (!std::isfinite(value))
      throw OutputError(m.h5_path, fmt::format("time-series row refused: '{}' is {}", name, value));

  if (m.ts_names.empty()) {  // only now: a refused first row must not fix the columns
    for (const auto& [name, value] : row) m.ts_names.push_back(name);
    m.ts_pending.resize(row.size());
  }
  for (std::size_t c = 0; c < row.size(); ++c) m.ts_pending[c].push_back(row[c].second);
  if (m.ts_pending.front().size() >= kRowsPerWrite) {
    SilenceHdf5 silence;
    m.write_pending_rows();
    m.ok(H5Fflush(m.file, H5F_SCOPE_GLOBAL), "flush to disk");
  }
}

void RunWriter::flush() {
  if (!impl_ || !impl_->file.valid()) throw OutputError({}, "flush on a closed RunWriter");
  Impl& m = *impl_;
  SilenceHdf5 silence;
  m.write_pending_rows();
  m.ok(H5Fflush(m.file, H5F_SCOPE_GLOBAL), "flush to disk");
  write_xdmf_document(m.xdmf_path, xdmf_document(m.xdmf_grids));
}

void RunWriter::close() {
  if (!impl_ || !impl_->file.valid()) return;
  flush();
  Impl& m = *impl_;
  SilenceHdf5 silence;
  m.ts_datasets.clear();
  m.ok(H5Fclose(m.file.release()), "close");
}

const std::filesystem::path& RunWriter::h5_path() const { return impl_->h5_path; }
const std::filesystem::path& RunWriter::xdmf_path() const { return impl_->xdmf_path; }

}  // namespace sim::io
