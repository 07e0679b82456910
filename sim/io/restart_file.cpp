#include "sim/io/restart_file.hpp"

#include <fmt/format.h>
#include <hdf5.h>

#include <cmath>
#include <system_error>

#include "sim/io/hdf5_support.hpp"
#include "sim/io/output_error.hpp"

namespace sim::io {
namespace fs = std::filesystem;

namespace {

constexpr const char* kGroup = "/restart";

hid_t open_file(const fs::path& path, unsigned flags) {
  Hid fapl(H5Pcreate(H5P_FILE_ACCESS), H5Pclose);
  H5Pset_file_locking(fapl, false, true);
  return H5Fopen(path.c_str(), flags, fapl);
}

void write_state(const fs::path& path, const RestartState& state) {
  auto fail = [&](const std::string& what) { throw OutputError(path, what + ": " + hdf5_reason()); };
  Hid file(open_file(path, H5F_ACC_RDWR), H5Fclose);
  if (!file.valid()) fail("open the restart copy");
  Hid group(H5Gcreate2(file, kGroup, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), H5Gclose);
  if (!group.valid()) fail("create /restart");
  for (const auto& [name, values] : state.arrays) {
    const hsize_t n = values.size();
    Hid space(n ? H5Screate_simple(1, &n, nullptr) : H5Screate(H5S_NULL), H5Sclose);
    Hid ds(H5Dcreate2(group, name.c_str(), H5T_IEEE_F64LE, space, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT),
           H5Dclose);
    if (!ds.valid() ||
        (n && H5Dwrite(ds, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, values.data()) < 0))
      fail("write /restart/" + name);
  }
  for (const auto& [name, value] : state.scalars) {
    Hid space(H5Screate(H5S_SCALAR), H5Sclose);
    Hid attr(H5Acreate2(group, name.c_str(), H5T_IEEE_F64LE, space, H5P_DEFAULT, H5P_DEFAULT), H5Aclose);
    if (!attr.valid() || H5Awrite(attr, H5T_NATIVE_DOUBLE, &value) < 0)
      fail("write /restart attribute " + name);
  }
  for (const auto& [name, value] : state.strings) {
    const PackedStrings p = pack({value});
    Hid space(H5Screate(H5S_SCALAR), H5Sclose);
    Hid attr(H5Acreate2(group, name.c_str(), p.type, space, H5P_DEFAULT, H5P_DEFAULT), H5Aclose);
    if (!attr.valid() || H5Awrite(attr, p.type, p.bytes.data()) < 0) fail("write /restart attribute " + name);
  }
  group.reset();  // or H5Fclose only defers the close, and its error would go unseen
  if (H5Fclose(file.release()) < 0) fail("close the restart copy");
}

// Exactly one element: anything else is refused before a read that would write past one value.
bool single_element(hid_t obj, bool dataset) {
  Hid space(dataset ? H5Dget_space(obj) : H5Aget_space(obj), H5Sclose);
  return space.valid() && H5Sget_simple_extent_npoints(space) == 1;
}

// A fixed-length string, scalar, from an attribute or a dataset (the run file's /scene).
std::string read_string(hid_t obj, bool dataset) {
  Hid type(dataset ? H5Dget_type(obj) : H5Aget_type(obj), H5Tclose);
  if (!type.valid() || H5Tget_class(type) != H5T_STRING || H5Tis_variable_str(type) > 0) return {};
  if (!single_element(obj, dataset)) return {};
  const std::size_t size = H5Tget_size(type);
  std::vector<char> bytes(size, '\0');
  const herr_t status = dataset ? H5Dread(obj, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, bytes.data())
                                : H5Aread(obj, type, bytes.data());
  if (status < 0) return {};
  const auto v = unpack(bytes, size);
  return v.empty() ? std::string() : v.front();
}

struct Reader {
  fs::path path;
  RestartState state;
  std::string problem;  // first problem met inside an HDF5 iteration callback
};

// At most this many values per array (a billion particles' worth of 3x3 tensors): a larger extent
// is a damaged file, not a run.
constexpr hsize_t kMaxValues = hsize_t(1) << 33;

herr_t read_dataset(hid_t group, const char* name, const H5L_info_t*, void* data) try {
  auto& r = *static_cast<Reader*>(data);
  Hid ds(H5Dopen2(group, name, H5P_DEFAULT), H5Dclose);
  Hid space(ds.valid() ? H5Dget_space(ds) : -1, H5Sclose);
  if (!space.valid()) return r.problem = fmt::format("dataset /restart/{} cannot be opened", name), -1;
  const int rank = H5Sget_simple_extent_ndims(space);
  hsize_t n = 0;
  if (rank == 1) H5Sget_simple_extent_dims(space, &n, nullptr);
  if (rank > 1 || rank < 0)
    return r.problem = fmt::format("dataset /restart/{} has rank {}, expected 1", name, rank), -1;
  if (n > kMaxValues) return r.problem = fmt::format("dataset /restart/{} claims {} values", name, n), -1;
  std::vector<double> values(n);
  if (n && H5Dread(ds, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, values.data()) < 0)
    return r.problem = fmt::format("dataset /restart/{} cannot be read", name), -1;
  for (double v : values)
    if (!std::isfinite(v)) return r.problem = fmt::format("dataset /restart/{} holds {}", name, v), -1;
  r.state.arrays[name] = std::move(values);
  return 0;
} catch (const std::exception& e) {  // never unwind through HDF5's C frames
  static_cast<Reader*>(data)->problem = fmt::format("dataset /restart/{}: {}", name, e.what());
  return -1;
}

herr_t read_attribute(hid_t group, const char* name, const H5A_info_t*, void* data) try {
  auto& r = *static_cast<Reader*>(data);
  Hid attr(H5Aopen(group, name, H5P_DEFAULT), H5Aclose);
  Hid type(attr.valid() ? H5Aget_type(attr) : -1, H5Tclose);
  if (!type.valid()) return r.problem = fmt::format("attribute {} cannot be opened", name), -1;
  if (!single_element(attr, false))
    return r.problem = fmt::format("attribute {} is not a single value", name), -1;
  if (H5Tget_class(type) == H5T_STRING) {
    r.state.strings[name] = read_string(attr, false);
    return 0;
  }
  double v = 0;
  if (H5Aread(attr, H5T_NATIVE_DOUBLE, &v) < 0 || !std::isfinite(v))
    return r.problem = fmt::format("attribute {} is not a finite number", name), -1;
  r.state.scalars[name] = v;
  return 0;
} catch (const std::exception& e) {
  static_cast<Reader*>(data)->problem = fmt::format("attribute {}: {}", name, e.what());
  return -1;
}

}  // namespace

fs::path restart_path(const fs::path& run_h5) {
  fs::path p = run_h5;
  return p.replace_extension(".restart.h5");
}

void write_restart(const fs::path& run_h5, const RestartState& state) {
  SilenceHdf5 silence;
  const fs::path final_path = restart_path(run_h5), tmp = fs::path(final_path) += ".tmp";
  std::error_code ec;
  fs::copy_file(run_h5, tmp, fs::copy_options::overwrite_existing, ec);
  if (ec) {
    fs::remove(tmp, ec);  // a partial copy only takes space; the previous restart data stays
    throw OutputError(tmp, "copy the run file for the restart data: " + ec.message());
  }
  try {
    write_state(tmp, state);
  } catch (const OutputError&) {
    fs::remove(tmp, ec);
    throw;
  }
  fs::rename(tmp, final_path, ec);
  if (ec) throw OutputError(final_path, "rename the restart data into place: " + ec.message());
}

RestartState read_restart(const fs::path& run_h5) {
  SilenceHdf5 silence;
  const fs::path path = restart_path(run_h5);
  if (!fs::exists(path))
    throw RestartError(path,
                       "no such file (the run wrote none: it was killed before its first checkpoint, "
                       "or it completed; start it again with `sphfrac run SCENE`)");
  Hid file(open_file(path, H5F_ACC_RDONLY), H5Fclose);
  if (!file.valid()) throw RestartError(path, "not a readable HDF5 file: " + hdf5_reason());
  Hid group(H5Gopen2(file, kGroup, H5P_DEFAULT), H5Gclose);
  if (!group.valid()) throw RestartError(path, "no /restart group: not a sphfrac restart file");
  Reader r{path, {}, {}};
  if (H5Literate(group, H5_INDEX_NAME, H5_ITER_INC, nullptr, read_dataset, &r) < 0 ||
      H5Aiterate2(group, H5_INDEX_NAME, H5_ITER_INC, nullptr, read_attribute, &r) < 0)
    throw RestartError(path, r.problem.empty() ? hdf5_reason() : r.problem);
  Hid scene(H5Dopen2(file, "/scene", H5P_DEFAULT), H5Dclose);
  Hid root(H5Gopen2(file, "/", H5P_DEFAULT), H5Gclose);
  Hid scene_file(root.valid() ? H5Aopen(root, "scene_file", H5P_DEFAULT) : -1, H5Aclose);
  if (!scene.valid() || !scene_file.valid())
    throw RestartError(path, "no /scene text or scene_file attribute");
  r.state.strings["scene_toml"] = read_string(scene, true);
  r.state.strings["scene_file"] = read_string(scene_file, false);
  if (r.state.strings["scene_toml"].empty())
    throw RestartError(path, "the /scene text is empty or unreadable");
  return r.state;
}

void restore_run_file(const fs::path& run_h5) {
  SilenceHdf5 silence;
  const fs::path tmp = fs::path(run_h5) += ".resume.tmp";
  std::error_code ec;
  fs::copy_file(restart_path(run_h5), tmp, fs::copy_options::overwrite_existing, ec);
  if (ec) throw OutputError(tmp, "copy the restart data back: " + ec.message());
  {
    Hid file(open_file(tmp, H5F_ACC_RDWR), H5Fclose);
    if (!file.valid() || H5Ldelete(file, kGroup, H5P_DEFAULT) < 0 || H5Fclose(file.release()) < 0)
      throw OutputError(tmp, "drop the /restart group: " + hdf5_reason());
  }
  fs::rename(tmp, run_h5, ec);
  if (ec) throw OutputError(run_h5, "put the restored run file in place: " + ec.message());
}

}  // namespace sim::io
