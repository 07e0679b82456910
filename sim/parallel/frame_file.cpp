#include "sim/parallel/frame_file.hpp"

#include <hdf5.h>
#include <mpi.h>

#include <string>

#include "sim/io/hdf5_support.hpp"
#include "sim/io/output_error.hpp"

namespace sim::parallel {

std::filesystem::path path_of_root(const Communicator& comm, const std::filesystem::path& path) {
  const std::string mine = comm.rank() == 0 ? path.string() : std::string();
  std::vector<std::byte> bytes(mine.size());
  for (std::size_t k = 0; k < mine.size(); ++k) bytes[k] = static_cast<std::byte>(mine[k]);
  const auto all = comm.allgather(bytes);
  std::string root;
  for (std::byte b : all.front()) root.push_back(static_cast<char>(b));
  return root;
}

void write_frame_block(const std::filesystem::path& file, const FrameBlock& block, std::int64_t total) {
  io::SilenceHdf5 silence;
  auto fail = [&](const std::string& what) { throw io::OutputError(file, what + ": " + io::hdf5_reason()); };
  const hid_t fapl = io::make_file_access();
  if (fapl < 0) fail("file access list");
  io::Hid fapl_owner(fapl, H5Pclose);
  if (H5Pset_fapl_mpio(fapl, MPI_COMM_WORLD, MPI_INFO_NULL) < 0) fail("MPI-IO file access");
  io::Hid f(H5Fopen(file.c_str(), H5F_ACC_RDWR, fapl), H5Fclose);
  if (!f.valid()) fail("cannot open the frame file for the processes' rows");
  io::Hid dxpl(H5Pcreate(H5P_DATASET_XFER), H5Pclose);
  // Collective: the datasets are chunked with a checksum filter, which parallel HDF5 writes only so.
  if (!dxpl.valid() || H5Pset_dxpl_mpio(dxpl, H5FD_MPIO_COLLECTIVE) < 0) fail("collective transfer list");
  const auto rows = static_cast<hsize_t>(block.frame.id.size());
  auto write = [&](const std::string& name, hid_t mem_type, const void* data, int components) {
    io::Hid ds(H5Dopen2(f, name.c_str(), H5P_DEFAULT), H5Dclose);
    if (!ds.valid()) fail("open dataset " + name);
    io::Hid file_space(H5Dget_space(ds), H5Sclose);
    const int rank = components == 1 ? 1 : 2;
    hsize_t dims[2] = {0, 0};
    if (!file_space.valid() || H5Sget_simple_extent_dims(file_space, dims, nullptr) != rank ||
        dims[0] != static_cast<hsize_t>(total))
      fail("dataset " + name + " is not made for " + std::to_string(total) + " particles");
    const hsize_t start[2] = {static_cast<hsize_t>(block.first_id), 0};
    const hsize_t count[2] = {rows, static_cast<hsize_t>(components)};
    io::Hid mem_space(H5Screate_simple(rank, count, nullptr), H5Sclose);
    const herr_t selected =
        rows > 0 ? H5Sselect_hyperslab(file_space, H5S_SELECT_SET, start, nullptr, count, nullptr)
                 : H5Sselect_none(file_space);
    if (!mem_space.valid() || selected < 0) fail("select the rows of " + name);
    if (H5Dwrite(ds, mem_type, mem_space, file_space, dxpl, data) < 0) fail("write the rows of " + name);
  };
  write("id", H5T_NATIVE_INT64, block.frame.id.data(), 1);
  for (const auto& field : block.frame.fields)
    write(field.name, H5T_NATIVE_DOUBLE, field.data.data(), field.components);
  if (H5Fclose(f.release()) < 0) fail("close the frame file after the processes' rows");
}

}  // namespace sim::parallel
