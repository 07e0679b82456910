#include "sim/io/restart_file.hpp"

#include <fmt/format.h>
#include <hdf5.h>

#include <cmath>
#include <system_error>

#include "sim/io/h5_file_writer.hpp"
#include "sim/io/hdf5_support.hpp"
#include "sim/io/output_error.hpp"

namespace sim::io {
namespace fs = std::filesystem;

namespace {

constexpr const char* kGroup = "/restart";

hid_t open_file(const fs::path& path, unsigned flags) {
  Hid fapl(make_file_access(), H5Pclose);
  return H5Fopen(path.c_str(), flags, fapl);
}

// Exactly one element: anything else is refused before a read that would write past one value.
bool single_element(hid_t obj, bool dataset) {
  Hid space(dataset ? H5Dget_space(obj) : H5Aget_space(obj), H5Sclose);
  return space.valid() && H5Sget_simple_extent_npoints(space) == 1;
}

// A fixed-length string, scalar, from an attribute or a dataset (the run file's /scene).
std::string read_string(hid_t obj, bool dataset, std::string* why = nullptr) {
  Hid type(dataset ? H5Dget_type(obj) : H5Aget_type(obj), H5Tclose);
  if (!type.valid() || H5Tget_class(type) != H5T_STRING || H5Tis_variable_str(type) > 0) return {};
  if (!single_element(obj, dataset)) return {};
  const std::size_t size = H5Tget_size(type);
  std::vector<char> bytes(size, '\0');
  const herr_t status = dataset ? H5Dread(obj, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, bytes.data())
                                : H5Aread(obj, type, bytes.data());
  if (status < 0) {
    if (why) *why = hdf5_reason();  // now: closing the type below clears HDF5's error stack
    return {};
  }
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
  if (!space.valid())
    return r.problem = fmt::format("dataset /restart/{} cannot be opened: {}", name, hdf5_reason()), -1;
  const int rank = H5Sget_simple_extent_ndims(space);
  hsize_t n = 0;
  if (rank == 1) H5Sget_simple_extent_dims(space, &n, nullptr);
  if (rank > 1 || rank < 0)
    return r.problem = fmt::format("dataset /restart/{} has rank {}, expected 1", name, rank), -1;
  if (n > kMaxValues) return r.problem = fmt::format("dataset /restart/{} claims {} values", name, n), -1;
  std::vector<double> values(n);
  if (n && H5Dread(ds, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, values.data()) < 0)
    return r.problem = fmt::format("dataset /restart/{} cannot be read: {}", name, hdf5_reason()), -1;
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
  if (!type.valid())
    return r.problem = fmt::format("attribute {} cannot be opened: {}", name, hdf5_reason()), -1;
  if (!single_element(attr, false))
    return r.problem = fmt::format("attribute {} is not a single value", name), -1;
  if (H5Tget_class(type) == H5T_STRING) {
    r.state.strings[name] = read_string(attr, false);
    return 0;
  }
  double v = 0;
  if (H5Aread(attr, H5T_NATIVE_DOUBLE, &v) < 0)
    return r.problem = fmt::format("attribute {} cannot be read: {}", name, hdf5_reason()), -1;
  if (!std::isfinite(v)) return r.problem = fmt::format("attribute {} is not a finite number", name), -1;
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

void write_restart(const fs::path& run_h5, const RestartState& state, const std::string& scene_toml,
                   const std::string& scene_file) {
  H5FileWriter w(restart_path(run_h5));
  w.attr_string(w.root(), "format", "sphfrac-restart");
  w.attr_int64(w.root(), "format_version", 2);
  w.attr_string(w.root(), "scene_file", scene_file);
  w.string_dataset(w.root(), "scene", scene_toml, "/scene");
  Hid group = w.create_group(kGroup);
  for (const auto& [name, values] : state.arrays)
    w.doubles(group, name, values, std::string(kGroup) + "/" + name);
  for (const auto& [name, value] : state.scalars) w.attr_double(group, name.c_str(), value);
  for (const auto& [name, value] : state.strings) w.attr_string(group, name.c_str(), value);
  group.reset();
  w.commit();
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
  if (!group.valid()) {
    const std::string why = hdf5_reason();
    throw RestartError(path, why.find("checksum") != std::string::npos
                                 ? "/restart: " + why
                                 : "no /restart group: not a sphfrac restart file (or one written before the "
                                   "frame-per-file layout: finish that run with the build that started it)");
  }
  Reader r{path, {}, {}};
  if (H5Literate(group, H5_INDEX_NAME, H5_ITER_INC, nullptr, read_dataset, &r) < 0 ||
      H5Aiterate2(group, H5_INDEX_NAME, H5_ITER_INC, nullptr, read_attribute, &r) < 0)
    throw RestartError(path, r.problem.empty() ? hdf5_reason() : r.problem);
  Hid scene(H5Dopen2(file, "/scene", H5P_DEFAULT), H5Dclose);
  Hid root(H5Gopen2(file, "/", H5P_DEFAULT), H5Gclose);
  Hid scene_file(root.valid() ? H5Aopen(root, "scene_file", H5P_DEFAULT) : -1, H5Aclose);
  if (!scene.valid() || !scene_file.valid())
    throw RestartError(path, "no /scene text or scene_file attribute: " + hdf5_reason());
  std::string why = "empty";
  r.state.strings["scene_toml"] = read_string(scene, true, &why);
  if (r.state.strings["scene_toml"].empty())
    throw RestartError(path, "/scene: the scene text is empty or unreadable: " + why);
  r.state.strings["scene_file"] = read_string(scene_file, false);
  return r.state;
}

}  // namespace sim::io
