// The HDF5 reading layer treats a file as untrusted: what a dataset claims (its type's size, its
// chunks, its values) is checked before libhdf5 or we allocate for it, and a run file's times and
// counts before they become ints. Each case is one the run-file search found (tests/fuzz/corpus/
// run_file/), built here in a few lines of the HDF5 API.
#include <hdf5.h>
#include <unistd.h>

#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "sim/h5.hpp"
#include "sim/run_reader.hpp"

namespace rheomap {
namespace {

struct File {
  std::filesystem::path path =
      std::filesystem::temp_directory_path() / ("rheomap_h5_reader_" + std::to_string(::getpid()) + ".h5");
  ~File() { std::filesystem::remove(path); }
};

// A dataset of 10 values named `name` of file type `type`, chunked as `chunk` (0: contiguous),
// its values written only where it is contiguous (a chunk claimed at 800 MB is never allocated).
void add_dataset(hid_t f, const char* name, hid_t type, hsize_t chunk) {
  const hsize_t n = 10, unlimited = H5S_UNLIMITED;
  const hid_t space = H5Screate_simple(1, &n, chunk ? &unlimited : nullptr);
  const hid_t props = H5Pcreate(H5P_DATASET_CREATE);
  if (chunk) H5Pset_chunk(props, 1, &chunk);
  const hid_t set = H5Dcreate2(f, name, type, space, H5P_DEFAULT, props, H5P_DEFAULT);
  if (!chunk) {
    std::vector<unsigned char> zeros(n * H5Tget_size(type), 0);
    H5Dwrite(set, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, zeros.data());
  }
  H5Dclose(set), H5Pclose(props), H5Sclose(space);
}

std::string error_of(const std::function<void()>& read) {
  try {
    read();
  } catch (const h5::Error& e) {
    return e.what();
  }
  return "";
}

TEST(H5Reader, ADatasetsClaimsAreCheckedBeforeAnythingIsAllocatedForThem) {
  h5::quiet();
  File file;
  {
    const hid_t f = H5Fcreate(file.path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
    add_dataset(f, "doubles", H5T_NATIVE_DOUBLE, 0);
    add_dataset(f, "floats", H5T_NATIVE_FLOAT, 0);
    const hid_t opaque = H5Tcreate(H5T_OPAQUE, 16);  // libhdf5 converts through values x the type's size
    add_dataset(f, "opaque", opaque, 0);
    const hid_t wide = H5Tcopy(H5T_NATIVE_LLONG);
    H5Tset_size(wide, 16);
    add_dataset(f, "wide_integers", wide, 0);
    add_dataset(f, "huge_chunks", H5T_NATIVE_DOUBLE, 100000000);  // 800 MB a chunk, which a read allocates whole
    add_dataset(f, "small_chunks", H5T_NATIVE_DOUBLE, 4);
    H5Tclose(opaque), H5Tclose(wide), H5Fclose(f);
  }
  const h5::Handle f = h5::open_file_read(file.path.string());
  EXPECT_EQ(h5::read_doubles(f, "doubles").size(), 10u);
  EXPECT_EQ(h5::read_doubles(f, "floats").size(), 10u);
  EXPECT_EQ(h5::read_doubles(f, "small_chunks").size(), 10u);
  EXPECT_NE(error_of([&] { h5::read_doubles(f, "opaque"); }).find("not a dataset of numbers"), std::string::npos);
  EXPECT_NE(error_of([&] { h5::read_doubles(f, "wide_integers"); }).find("not a dataset of numbers"), std::string::npos);
  EXPECT_NE(error_of([&] { h5::read_doubles(f, "huge_chunks"); }).find("chunks of"), std::string::npos);
}

// A run file whose frame time is 1e93 s: refused when opened, not turned into a cycle that no int holds.
TEST(H5Reader, ARunFilesTimesAreTimesOfItsDrive) {
  h5::quiet();
  const std::string found = std::string(RHEOMAP_SOURCE_DIR) + "/tests/fuzz/corpus/run_file/frame_time_beyond_int.h5";
  const std::string why = error_of([&] { RunReader run(found); });
  EXPECT_NE(why.find("no time of this run's drive"), std::string::npos) << why;
  EXPECT_NE(why.find(found), std::string::npos) << "the file is not named: " << why;
  // A dataset whose type claims 4 GB a value (libhdf5 allocated 4 GB to read this 184 kB file).
  const std::string wide = std::string(RHEOMAP_SOURCE_DIR) + "/tests/fuzz/corpus/run_file/type_claims_4gb.h5";
  const std::string refused = error_of([&] { RunReader run(wide); });
  EXPECT_NE(refused.find("not a dataset of numbers"), std::string::npos) << refused;
  // The real run files beside it still open.
  EXPECT_EQ(error_of([] { RunReader run(std::string(RHEOMAP_SOURCE_DIR) + "/tests/fuzz/corpus/run_file/one_sphere.h5"); }), "");
}

}  // namespace
}  // namespace rheomap
