#include "sim/io/run_writer.hpp"

#include <fmt/format.h>
#include <hdf5.h>
#include <sys/resource.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <set>
#include <span>
#include <string>
#include <system_error>
#include <utility>
#include <vector>

#include "sim/io/durable_file.hpp"
#include "sim/io/h5_file_writer.hpp"
#include "sim/io/hdf5_support.hpp"
#include "sim/io/run_layout.hpp"
#include "sim/io/xdmf_writer.hpp"

namespace sim::io {
namespace fs = std::filesystem;
namespace {

constexpr std::int64_t kFormatVersion = 2;

// Bytes a new file in `dir` may hold: the free space of its file system and, if the process has
// one, the file-size limit (RLIMIT_FSIZE). Unknown: as much as asked for.
std::uintmax_t room_for_a_file(const fs::path& dir) {
  std::error_code ec;
  std::uintmax_t room = fs::space(dir.empty() ? "." : dir, ec).available;
  if (ec) room = std::numeric_limits<std::uintmax_t>::max();
  rlimit limit{};
  if (::getrlimit(RLIMIT_FSIZE, &limit) == 0 && limit.rlim_cur != RLIM_INFINITY)
    room = std::min<std::uintmax_t>(room, limit.rlim_cur);
  return room;
}

bool bad_name(const std::string& name) { return name.empty() || name == "." || name.find('/') != name.npos; }

}  // namespace

namespace {

static_assert(kFrameBlockRows == kChunkRowsMax, "a frame block is one chunk of its datasets");

// A repeated id, if any. Ids are dense in practice (0 .. N-1), so a bit per id of their range
// finds one without a copy of them; sparse ids are sorted in a copy.
std::optional<std::int64_t> repeated_id(std::span<const std::int64_t> ids) {
  if (ids.empty()) return {};
  const auto [lo, hi] = std::minmax_element(ids.begin(), ids.end());
  const std::uint64_t range = static_cast<std::uint64_t>(*hi) - static_cast<std::uint64_t>(*lo);
  if (range < 8 * ids.size()) {
    std::vector<bool> seen(range + 1);
    for (std::int64_t id : ids) {
      const auto k = static_cast<std::uint64_t>(id) - static_cast<std::uint64_t>(*lo);
      if (seen[k]) return id;
      seen[k] = true;
    }
    return {};
  }
  std::vector<std::int64_t> sorted(ids.begin(), ids.end());
  std::sort(sorted.begin(), sorted.end());
  if (auto dup = std::adjacent_find(sorted.begin(), sorted.end()); dup != sorted.end()) return *dup;
  return {};
}

// Why a frame must be refused, from what it says without its values: times, ids, field names.
std::string shape_problem(const FrameSource& f) {
  if (!std::isfinite(f.time) || !std::isfinite(f.time_since_contact))
    return fmt::format("time {} / time_since_contact {} is not finite", f.time, f.time_since_contact);
  if (const auto dup = repeated_id(f.id)) return fmt::format("duplicate particle id {}", *dup);
  std::set<std::string> names;
  for (const FieldSource& field : f.fields) {
    if (bad_name(field.name) || field.name == "id" || field.name == "timeseries")
      return fmt::format("invalid field name '{}'", field.name);
    if (!names.insert(field.name).second) return fmt::format("field '{}' given twice", field.name);
    if (field.components < 1)
      return fmt::format("field '{}' has {} components", field.name, field.components);
    if (!field.fill) return fmt::format("field '{}' has nothing to fill its rows", field.name);
  }
  const auto pos = std::find_if(f.fields.begin(), f.fields.end(),
                                [](const FieldSource& field) { return field.name == "position"; });
  if (pos == f.fields.end()) return "no 'position' field";
  if (pos->components != 3) return "'position' must have 3 components (z = 0 in 2D)";
  return {};
}

// Why rows [begin, end) of a field, `values`, must be refused (a value not finite), or "".
std::string rows_problem(const std::string& name, int components, const double* values, std::size_t begin,
                         std::size_t end, std::span<const std::int64_t> id) {
  const std::size_t n = (end - begin) * static_cast<std::size_t>(components);
  for (std::size_t k = 0; k < n; ++k)
    if (!std::isfinite(values[k]))
      return fmt::format("field '{}' is {} for particle id {} (component {})", name, values[k],
                         id[begin + k / components], k % components);
  return {};
}

// A field of `f` that does not hold a row per id (its source would read past its end), or "".
std::string length_problem(const Frame& f) {
  const std::size_t n = f.id.size();
  for (const FrameField& field : f.fields)
    if (field.components >= 1 && field.data.size() != n * static_cast<std::size_t>(field.components))
      return fmt::format("field '{}' has {} values, expected {} particles x {} components", field.name,
                         field.data.size(), n, field.components);
  return {};
}

}  // namespace

std::string frame_problem(const Frame& f) {
  const std::size_t n = f.id.size();
  if (std::string why = length_problem(f); !why.empty()) return why;
  if (std::string why = shape_problem(source_of(f)); !why.empty()) return why;
  for (const FrameField& field : f.fields)
    if (std::string why = rows_problem(field.name, field.components, field.data.data(), 0, n, f.id);
        !why.empty())
      return why;
  return {};
}

namespace {

// Reads what the XDMF index needs from a frame file written earlier (a resumed run).
XdmfFrame xdmf_frame_of(const fs::path& file, const std::string& relative, std::size_t index) {
  SilenceHdf5 silence;
  auto fail = [&](const std::string& what) -> void { throw OutputError(file, what + ": " + hdf5_reason()); };
  Hid fapl(make_file_access(), H5Pclose);
  Hid f(H5Fopen(file.c_str(), H5F_ACC_RDONLY, fapl), H5Fclose);
  if (!f.valid()) fail("cannot open the frame file");
  XdmfFrame xf{relative, "", fmt::format("frame_{:06d}", index), 0.0, 0, {}};
  Hid root(H5Gopen2(f, "/", H5P_DEFAULT), H5Gclose);
  Hid time(root.valid() ? H5Aopen(root, "time", H5P_DEFAULT) : -1, H5Aclose);
  if (!time.valid() || H5Aread(time, H5T_NATIVE_DOUBLE, &xf.time) < 0) fail("read its time");
  H5G_info_t info{};
  if (H5Gget_info(root, &info) < 0) fail("list it");
  for (hsize_t k = 0; k < info.nlinks; ++k) {
    char name[256] = {};
    if (H5Lget_name_by_idx(root, ".", H5_INDEX_NAME, H5_ITER_INC, k, name, sizeof name, H5P_DEFAULT) < 0)
      fail("list it");
    const std::string field = name;
    if (field == "timeseries") continue;
    Hid ds(H5Dopen2(root, name, H5P_DEFAULT), H5Dclose);
    Hid space(ds.valid() ? H5Dget_space(ds) : -1, H5Sclose);
    if (!space.valid()) fail("open /" + field);
    const int rank = H5Sget_simple_extent_ndims(space);
    if (rank < 1 || rank > 2) fail("/" + field + " has rank " + std::to_string(rank));
    hsize_t dims[2] = {0, 1};
    H5Sget_simple_extent_dims(space, dims, nullptr);
    xf.particles = dims[0];
    if (field != "id") xf.fields.push_back({field, static_cast<int>(rank == 2 ? dims[1] : 1)});
  }
  // position first, as a new run writes it (the order of the attributes in the index only)
  std::stable_partition(xf.fields.begin(), xf.fields.end(),
                        [](const XdmfField& x) { return x.name == "position"; });
  return xf;
}

}  // namespace

struct RunWriter::Impl {
  fs::path h5_path, xdmf_path, frames_dir;
  RunInfo info;  // dimension and spacing go into every frame file, so that each reads on its own
  bool open = false;
  std::size_t frames = 0;
  std::string xdmf_grids;  // the frames' <Grid> blocks, each formatted once
  PendingRows pending;

  std::string relative_frame(std::size_t k) const {
    return frames_dir.filename().string() + "/" + frame_file_name(k);
  }

  // A write that would not fit is refused before it starts; the run keeps every file written so
  // far (a half-written temporary file is never renamed into place anyway).
  void require_room(std::uintmax_t bytes, const fs::path& file, const std::string& what) const {
    const std::uintmax_t need = bytes + bytes / 10 + kMetadataMargin;
    const std::uintmax_t room = room_for_a_file(frames_dir.parent_path());
    if (room < need)
      throw OutputError(file, fmt::format("disk full: {} needs about {} kB, a file can hold {} kB only; the "
                                          "run keeps every frame written before",
                                          what, need / 1024, room / 1024));
  }
  static constexpr std::uintmax_t kMetadataMargin = 16 * 1024;

  // The rows recorded since the last frame, as /timeseries of the file being written.
  void write_rows(H5FileWriter& w, const std::string& where) {
    Hid group = w.create_group("/timeseries");
    if (pending.columns.empty()) return;
    w.attr_strings(group, "column_names", pending.columns);  // keeps the column order (links list by name)
    for (std::size_t c = 0; c < pending.columns.size(); ++c)
      w.doubles(group, pending.columns[c], pending.values[c], where + ":/timeseries/" + pending.columns[c]);
  }
  void clear_rows() {
    for (auto& column : pending.values) column.clear();
  }
  std::uintmax_t pending_bytes() const {
    return pending.values.empty() ? 0
                                  : pending.columns.size() * pending.values.front().size() * sizeof(double);
  }
};

void disable_hdf5_exit_cleanup() { H5dont_atexit(); }

RunWriter::RunWriter() : impl_(std::make_unique<Impl>()) {}
RunWriter::RunWriter(RunWriter&&) noexcept = default;
RunWriter::~RunWriter() = default;  // every file is complete once written: nothing to flush

RunWriter::RunWriter(const fs::path& h5_path, const RunInfo& info) : impl_(std::make_unique<Impl>()) {
  Impl& m = *impl_;
  m.h5_path = h5_path;
  m.xdmf_path = xdmf_path_of(h5_path);
  m.frames_dir = frames_dir(h5_path);
  m.info = info;
  if (info.dimension != 2 && info.dimension != 3)
    throw OutputError(h5_path, fmt::format("dimension must be 2 or 3, got {}", info.dimension));
  // An earlier run of this name goes first, its end record before anything else: a kill in
  // between leaves a run without an end record (killed), never an old record beside new frames.
  // The old frames folder is renamed away (atomic, and durable once the folder is fsync'ed) before
  // it is emptied, so that a power loss cannot bring back old frame files beside the new ones.
  std::error_code ec;
  const fs::path parent = m.frames_dir.parent_path().empty() ? fs::path(".") : m.frames_dir.parent_path();
  remove_durably(end_record_path(h5_path));
  const fs::path trash = fs::path(m.frames_dir) += ".old.tmp";
  fs::remove_all(trash, ec);  // left by a kill during an earlier replacement
  if (fs::exists(m.frames_dir, ec)) {
    fs::rename(m.frames_dir, trash, ec);
    if (ec) throw OutputError(m.frames_dir, "cannot move the earlier run's frames away: " + ec.message());
    fsync_dir(parent);
    fs::remove_all(trash, ec);
  }
  {
    H5FileWriter w(h5_path);
    const hid_t root = w.root();
    w.attr_string(root, "format", "sphfrac-run");
    w.attr_int64(root, "format_version", kFormatVersion);
    w.attr_int64(root, "dimension", info.dimension);
    w.attr_double(root, "spacing", info.spacing);
    w.attr_double(root, "smoothing_length", info.smoothing_length);
    w.attr_uint64(root, "seed", info.seed);
    w.attr_string(root, "version", info.version);
    w.attr_string(root, "scene_file", info.scene_file);
    w.string_dataset(root, "scene", info.scene_toml, "/scene");
    Hid series = w.create_group("/timeseries");
    w.attr_strings(series, "dt_limiter_names", info.limiter_names);
    series.reset();
    w.commit();
  }
  // After the head: a run killed in between has a head and no frames, a valid (empty) run.
  fs::create_directory(m.frames_dir, ec);
  if (ec)
    throw OutputError(
        h5_path, "cannot create the frames folder " + m.frames_dir.filename().string() + ": " + ec.message());
  fsync_dir(parent);
  m.open = true;
  write_xdmf_document(m.xdmf_path, xdmf_document(m.xdmf_grids));  // an empty run is a valid (empty) index
}

RunWriter RunWriter::reopen(const fs::path& h5_path, std::size_t frames, PendingRows pending) {
  RunWriter w;
  Impl& m = *w.impl_;
  m.h5_path = h5_path;
  m.xdmf_path = xdmf_path_of(h5_path);
  m.frames_dir = frames_dir(h5_path);
  m.pending = std::move(pending);
  m.pending.values.resize(m.pending.columns.size());
  // Head metadata the frame files repeat.
  {
    SilenceHdf5 silence;
    Hid fapl(make_file_access(), H5Pclose);
    Hid f(H5Fopen(h5_path.c_str(), H5F_ACC_RDONLY, fapl), H5Fclose);
    if (!f.valid()) throw OutputError(h5_path, "cannot open the run's head file: " + hdf5_reason());
    Hid root(H5Gopen2(f, "/", H5P_DEFAULT), H5Gclose);
    std::int64_t dim = 0;
    Hid a_dim(root.valid() ? H5Aopen(root, "dimension", H5P_DEFAULT) : -1, H5Aclose);
    Hid a_sp(root.valid() ? H5Aopen(root, "spacing", H5P_DEFAULT) : -1, H5Aclose);
    if (!a_dim.valid() || !a_sp.valid() || H5Aread(a_dim, H5T_NATIVE_INT64, &dim) < 0 ||
        H5Aread(a_sp, H5T_NATIVE_DOUBLE, &m.info.spacing) < 0)
      throw OutputError(h5_path, "cannot read dimension and spacing: " + hdf5_reason());
    m.info.dimension = static_cast<int>(dim);
  }
  remove_durably(end_record_path(h5_path));
  auto files = list_frame_files(h5_path);
  // Frames written after the checkpoint: the resumed run writes them again, identically. Removed
  // from the last one down, so that a kill in between leaves the frames a contiguous sequence.
  while (!files.empty() && files.back().first >= frames) {
    remove_durably(files.back().second);
    files.pop_back();
  }
  std::size_t found = 0;
  for (const auto& [k, path] : files) {
    if (k != found)
      throw OutputError(path, fmt::format("frame {} is missing before it (the run's frames are {} to {})",
                                          found, 0, frames - 1));
    XdmfFrame xf = xdmf_frame_of(path, m.relative_frame(k), k);
    m.xdmf_grids += xdmf_grid_text(xf);
    ++found;
  }
  if (found != frames)
    throw OutputError(m.frames_dir,
                      fmt::format("the restart data counts {} frames, the folder holds {}", frames, found));
  m.frames = frames;
  m.open = true;
  write_xdmf_document(m.xdmf_path, xdmf_document(m.xdmf_grids));
  return w;
}

void RunWriter::write_frame(const FrameSource& frame, std::size_t block_rows) {
  if (!impl_ || !impl_->open) throw OutputError({}, "write_frame on a closed RunWriter");
  if (const std::string why = shape_problem(frame); !why.empty())
    throw OutputError(impl_->h5_path, "frame refused: " + why);
  write_frame_file(frame, frame.id.size(), std::max<std::size_t>(1, block_rows), {});
}

void RunWriter::write_frame(const Frame& frame) {
  if (!impl_ || !impl_->open) throw OutputError({}, "write_frame on a closed RunWriter");
  // The rest (names, ids, values) the source's write checks, once.
  if (const std::string why = length_problem(frame); !why.empty())
    throw OutputError(impl_->h5_path, "frame refused: " + why);
  write_frame(source_of(frame));
}

void RunWriter::write_frame_shell(const Frame& shape, std::size_t particles, const FrameFill& fill) {
  if (!impl_ || !impl_->open) throw OutputError({}, "write_frame on a closed RunWriter");
  if (!shape.id.empty()) throw OutputError(impl_->h5_path, "frame shell refused: it holds particles");
  write_frame_file(source_of(shape), particles, kFrameBlockRows, fill);
}

void RunWriter::write_frame_file(const FrameSource& frame, std::size_t n, std::size_t block_rows,
                                 const FrameFill& fill) {
  Impl& m = *impl_;
  const fs::path file = m.frames_dir / frame_file_name(m.frames);
  const std::string label = m.relative_frame(m.frames);
  std::uintmax_t bytes = n * sizeof(std::int64_t) + m.pending_bytes();
  for (const FieldSource& f : frame.fields) bytes += n * f.components * sizeof(double);
  m.require_room(bytes, file, "frame " + label);
  {
    H5FileWriter w(file);
    const hid_t root = w.root();
    w.attr_string(root, "format", "sphfrac-frame");
    w.attr_int64(root, "format_version", kFormatVersion);
    w.attr_int64(root, "frame", static_cast<std::int64_t>(m.frames));
    w.attr_double(root, "time", frame.time);
    w.attr_double(root, "time_since_contact", frame.time_since_contact);
    w.attr_int64(root, "step", frame.step);
    w.attr_int64(root, "dimension", m.info.dimension);
    w.attr_double(root, "spacing", m.info.spacing);
    // Without data (a shell), the datasets are made and left for `fill`.
    w.dataset(root, "id", H5T_STD_I64LE, H5T_NATIVE_INT64, fill ? nullptr : frame.id.data(), n, 1,
              label + ":/id");
    std::vector<double> block;  // one block of one field: the only copy of the frame's values
    for (const FieldSource& f : frame.fields) {
      const std::string where = label + ":/" + f.name;
      const Hid ds =
          w.dataset(root, f.name, H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, nullptr, n, f.components, where);
      if (fill) continue;
      block.resize(std::min(block_rows, n) * f.components);
      for (std::size_t begin = 0; begin < n; begin += block_rows) {
        const std::size_t end = std::min(n, begin + block_rows);
        f.fill(begin, end, block.data());
        // Refused here, the writer's temporary file is removed as `w` goes: nothing is published.
        if (const std::string why = rows_problem(f.name, f.components, block.data(), begin, end, frame.id);
            !why.empty())
          throw OutputError(m.h5_path, "frame refused: " + why);
        w.write_rows(ds, H5T_NATIVE_DOUBLE, block.data(), begin, end, f.components, where);
      }
    }
    m.write_rows(w, label);
    w.commit(fill);
  }
  m.clear_rows();
  XdmfFrame xf{m.relative_frame(m.frames), "", fmt::format("frame_{:06d}", m.frames), frame.time, n, {}};
  for (const FieldSource& f : frame.fields) xf.fields.push_back({f.name, f.components});
  m.xdmf_grids += xdmf_grid_text(xf);
  ++m.frames;
  write_xdmf_document(m.xdmf_path, xdmf_document(m.xdmf_grids));
}

void RunWriter::append_timeseries(const TimeSeriesRow& row) {
  if (!impl_ || !impl_->open) throw OutputError({}, "append_timeseries on a closed RunWriter");
  Impl& m = *impl_;
  auto& names = m.pending.columns;
  if (names.empty()) {
    if (row.empty()) throw OutputError(m.h5_path, "time-series row has no columns");
    std::set<std::string> seen;
    for (const auto& [name, value] : row)
      if (bad_name(name) || !seen.insert(name).second)
        throw OutputError(m.h5_path, fmt::format("invalid or repeated time-series column '{}'", name));
  } else {
    if (row.size() != names.size())
      throw OutputError(m.h5_path, fmt::format("time-series row has {} columns, the first row had {}",
                                               row.size(), names.size()));
    for (std::size_t c = 0; c < row.size(); ++c)
      if (row[c].first != names[c])
        throw OutputError(m.h5_path, fmt::format("time-series column {} is '{}', the first row had '{}'", c,
                                                 row[c].first, names[c]));
  }
  for (const auto& [name, value] : row)
    if (!std::isfinite(value))
      throw OutputError(m.h5_path, fmt::format("time-series row refused: '{}' is {}", name, value));
  if (names.empty()) {  // only now: a refused first row must not fix the columns
    for (const auto& [name, value] : row) names.push_back(name);
    m.pending.values.resize(row.size());
  }
  for (std::size_t c = 0; c < row.size(); ++c) m.pending.values[c].push_back(row[c].second);
}

const PendingRows& RunWriter::pending_rows() const { return impl_->pending; }
std::size_t RunWriter::frames() const { return impl_->frames; }

void RunWriter::finish(const RunEnd& end) {
  if (!impl_ || !impl_->open) throw OutputError({}, "finish on a closed RunWriter");
  Impl& m = *impl_;
  const fs::path file = end_record_path(m.h5_path);
  m.require_room(m.pending_bytes(), file, "the end record");
  {
    H5FileWriter w(file);
    const hid_t root = w.root();
    w.attr_string(root, "format", "sphfrac-end");
    w.attr_int64(root, "format_version", kFormatVersion);
    w.attr_string(root, "status", end.status);
    w.attr_string(root, "reason", end.reason);
    w.attr_string(root, "message", end.message);
    w.attr_double(root, "time", std::isfinite(end.time) ? end.time : -1.0);
    w.attr_int64(root, "step", end.step);
    w.attr_int64(root, "frames", static_cast<std::int64_t>(m.frames));
    m.write_rows(w, file.filename().string());
    w.commit();
  }
  m.clear_rows();
  m.open = false;
}

void RunWriter::close() {
  if (impl_) impl_->open = false;
}

const fs::path& RunWriter::h5_path() const { return impl_->h5_path; }
const fs::path& RunWriter::xdmf_path() const { return impl_->xdmf_path; }

}  // namespace sim::io
