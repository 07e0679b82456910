#include "sim/io/h5_file_writer.hpp"

#include <system_error>
#include <utility>

#include "sim/io/durable_file.hpp"
#include "sim/io/output_error.hpp"

namespace sim::io {

H5FileWriter::H5FileWriter(std::filesystem::path final_path)
    : final_(std::move(final_path)), tmp_(temp_path_for(final_)) {
  Hid fapl(make(make_file_access(), "file access list"), H5Pclose);
  file_ = Hid(make(H5Fcreate(tmp_.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, fapl),
                   "cannot create HDF5 file " + tmp_.filename().string()),
              H5Fclose);
  root_ = Hid(make(H5Gopen2(file_, "/", H5P_DEFAULT), "open /"), H5Gclose);
}

H5FileWriter::~H5FileWriter() {
  if (committed_) return;
  root_.reset();
  file_.reset();
  std::error_code ignored;
  std::filesystem::remove(tmp_, ignored);  // a half-made file is of no use to anyone
}

void H5FileWriter::fail(const std::string& what) const {
  throw OutputError(final_, what + ": " + hdf5_reason());
}

hid_t H5FileWriter::make(hid_t id, const std::string& what) const {
  if (id < 0) fail(what);
  return id;
}

void H5FileWriter::ok(herr_t status, const std::string& what) const {
  if (status < 0) fail(what);
}

Hid H5FileWriter::create_group(const std::string& path) const {
  return Hid(make(H5Gcreate2(file_, path.c_str(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), "create " + path),
             H5Gclose);
}

void H5FileWriter::attr_number(hid_t obj, const char* name, hid_t file_type, hid_t mem_type,
                               const void* value) const {
  Hid space(make(H5Screate(H5S_SCALAR), "dataspace"), H5Sclose);
  Hid attr(make(H5Acreate2(obj, name, file_type, space, H5P_DEFAULT, H5P_DEFAULT),
                std::string("attribute ") + name),
           H5Aclose);
  ok(H5Awrite(attr, mem_type, value), std::string("write attribute ") + name);
}

void H5FileWriter::attr_double(hid_t obj, const char* name, double v) const {
  attr_number(obj, name, H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, &v);
}
void H5FileWriter::attr_int64(hid_t obj, const char* name, std::int64_t v) const {
  attr_number(obj, name, H5T_STD_I64LE, H5T_NATIVE_INT64, &v);
}
void H5FileWriter::attr_uint64(hid_t obj, const char* name, std::uint64_t v) const {
  attr_number(obj, name, H5T_STD_U64LE, H5T_NATIVE_UINT64, &v);
}

void H5FileWriter::write_strings(hid_t obj, const char* name, const std::vector<std::string>& values,
                                 bool scalar) const {
  const PackedStrings p = pack(values);
  const hsize_t n = values.size();
  const std::string what = std::string("attribute ") + name;
  Hid space(make(scalar ? H5Screate(H5S_SCALAR)
                 : n    ? H5Screate_simple(1, &n, nullptr)
                        : H5Screate(H5S_NULL),
                 "dataspace"),
            H5Sclose);
  Hid attr(make(H5Acreate2(obj, name, p.type, space, H5P_DEFAULT, H5P_DEFAULT), what), H5Aclose);
  if (n) ok(H5Awrite(attr, p.type, p.bytes.data()), "write " + what);
}

void H5FileWriter::attr_string(hid_t obj, const char* name, const std::string& value) const {
  write_strings(obj, name, {value}, true);
}
void H5FileWriter::attr_strings(hid_t obj, const char* name, const std::vector<std::string>& values) const {
  write_strings(obj, name, values, false);
}

Hid H5FileWriter::dataset(hid_t obj, const std::string& name, hid_t file_type, hid_t mem_type,
                          const void* data, std::size_t n, int components, const std::string& where) const {
  const int rank = components == 1 ? 1 : 2;
  const hsize_t dims[2] = {n, static_cast<hsize_t>(components)};
  hsize_t maxdims[2] = {0, 0};
  Hid dcpl(make(make_checksummed_dcpl(rank, dims, maxdims), "chunked dataset properties"), H5Pclose);
  Hid space(make(H5Screate_simple(rank, dims, maxdims), "dataspace"), H5Sclose);
  // No chunk cache: each chunk is written once, whole (write_rows by chunk-sized blocks), so a
  // cache (1 MiB a dataset by default) would only hold finished chunks until the dataset closes.
  Hid dapl(make(H5Pcreate(H5P_DATASET_ACCESS), "dataset access properties"), H5Pclose);
  ok(H5Pset_chunk_cache(dapl, H5D_CHUNK_CACHE_NSLOTS_DEFAULT, 0, H5D_CHUNK_CACHE_W0_DEFAULT),
     "no chunk cache");
  Hid ds(make(H5Dcreate2(obj, name.c_str(), file_type, space, H5P_DEFAULT, dcpl, dapl), "create " + where),
         H5Dclose);
  if (n > 0 && data) ok(H5Dwrite(ds, mem_type, H5S_ALL, H5S_ALL, H5P_DEFAULT, data), "write " + where);
  return ds;
}

void H5FileWriter::write_rows(hid_t ds, hid_t mem_type, const void* data, std::size_t begin, std::size_t end,
                              int components, const std::string& where) const {
  if (end <= begin) return;
  const int rank = components == 1 ? 1 : 2;
  const hsize_t start[2] = {begin, 0};
  const hsize_t count[2] = {end - begin, static_cast<hsize_t>(components)};
  Hid file_space(make(H5Dget_space(ds), "dataspace of " + where), H5Sclose);
  ok(H5Sselect_hyperslab(file_space, H5S_SELECT_SET, start, nullptr, count, nullptr),
     "select rows of " + where);
  Hid mem_space(make(H5Screate_simple(rank, count, nullptr), "dataspace"), H5Sclose);
  ok(H5Dwrite(ds, mem_type, mem_space, file_space, H5P_DEFAULT, data), "write " + where);
}

void H5FileWriter::string_dataset(hid_t obj, const std::string& name, const std::string& value,
                                  const std::string& where) const {
  const PackedStrings p = pack({value});
  const hsize_t one = 1;
  hsize_t maxdims = 1;
  Hid dcpl(make(make_checksummed_dcpl(1, &one, &maxdims), "chunked dataset properties"), H5Pclose);
  Hid space(make(H5Screate_simple(1, &one, &maxdims), "dataspace"), H5Sclose);
  Hid ds(
      make(H5Dcreate2(obj, name.c_str(), p.type, space, H5P_DEFAULT, dcpl, H5P_DEFAULT), "create " + where),
      H5Dclose);
  ok(H5Dwrite(ds, p.type, H5S_ALL, H5S_ALL, H5P_DEFAULT, p.bytes.data()), "write " + where);
}

void H5FileWriter::commit(const std::function<void(const std::filesystem::path&)>& before_publish) {
  root_.reset();
  // Every object of the file is closed by now, so H5Fclose really closes (and reports its errors).
  ok(H5Fclose(file_.release()), "close " + tmp_.filename().string());
  if (before_publish) before_publish(tmp_);
  commit_file(tmp_, final_);
  committed_ = true;
}

}  // namespace sim::io
