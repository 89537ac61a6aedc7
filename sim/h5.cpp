#include "sim/h5.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numeric>

namespace rheomap::h5 {
constexpr long double kMostChunkBytes = 64 << 20;

void quiet() { H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr); }

Handle create_file(const std::string& path) {
  quiet();
  const hid_t f = H5Fcreate(path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
  if (f < 0) throw Error(path + ": cannot create the HDF5 file");
  return Handle(f, H5Fclose);
}

namespace {
Handle open_existing(const std::string& path, unsigned flags, const char* failure) {
  quiet();
  if (H5Fis_hdf5(path.c_str()) <= 0) throw Error(path + ": missing or not an HDF5 file");
  const hid_t f = H5Fopen(path.c_str(), flags, H5P_DEFAULT);
  if (f < 0) throw Error(path + failure);
  return Handle(f, H5Fclose);
}
}  // namespace

Handle open_file_read(const std::string& path) {
  return open_existing(path, H5F_ACC_RDONLY, ": cannot open the HDF5 file (truncated?)");
}

Handle open_file_write(const std::string& path) {
  return open_existing(path, H5F_ACC_RDWR, ": cannot open the HDF5 file for writing");
}

Handle create_group(hid_t parent, const std::string& name) {
  return Handle(H5Gcreate2(parent, name.c_str(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), H5Gclose);
}

Series::Series(hid_t parent, const std::string& name, hid_t mem_type, hid_t file_type, std::vector<hsize_t> tail,
               hsize_t chunk_rows, bool compress)
    : mem_type_(mem_type), tail_(std::move(tail)) {
  std::vector<hsize_t> cur{0}, max{H5S_UNLIMITED}, chunk{chunk_rows};
  for (hsize_t t : tail_) {  // a zero extent (a host's empty box) is no chunk size: it may grow, a chunk of 1
    cur.push_back(t);
    max.push_back(t > 0 ? t : H5S_UNLIMITED);
    chunk.push_back(std::max<hsize_t>(t, 1));
  }
  Handle space(H5Screate_simple(static_cast<int>(cur.size()), cur.data(), max.data()), H5Sclose);
  Handle props(H5Pcreate(H5P_DATASET_CREATE), H5Pclose);
  H5Pset_chunk(props, static_cast<int>(chunk.size()), chunk.data());
  if (compress) {
    H5Pset_shuffle(props);
    H5Pset_deflate(props, 1);
  }
  // The chunk cache must hold a whole chunk, or every append rewrites it.
  const hsize_t chunk_bytes =
      std::accumulate(chunk.begin(), chunk.end(), hsize_t{1}, std::multiplies<>()) * H5Tget_size(file_type);
  Handle access(H5Pcreate(H5P_DATASET_ACCESS), H5Pclose);
  H5Pset_chunk_cache(access, 521, std::max<hsize_t>(2 * chunk_bytes, 1 << 20), 1.0);
  set_ = Handle(H5Dcreate2(parent, name.c_str(), file_type, space, H5P_DEFAULT, props, access), H5Dclose);
}

Series Series::reopen(hid_t parent, const std::string& name, hid_t mem_type, std::vector<hsize_t> tail, hsize_t rows) {
  Series s;
  s.mem_type_ = mem_type;
  s.tail_ = std::move(tail);
  Handle access(H5Pcreate(H5P_DATASET_ACCESS), H5Pclose);
  H5Pset_chunk_cache(access, 521, 8 << 20, 1.0);  // two of run.h5's largest chunks (4 MiB)
  s.set_ = Handle(H5Dopen2(parent, name.c_str(), access), H5Dclose);
  Handle space(H5Dget_space(s.set_), H5Sclose);
  std::vector<hsize_t> d(H5Sget_simple_extent_ndims(space));
  H5Sget_simple_extent_dims(space, d.data(), nullptr);
  if (d.empty() || d[0] < rows) throw Error(name + ": holds fewer rows than the checkpoint wrote");
  d[0] = rows;
  if (H5Dset_extent(s.set_, d.data()) < 0) throw Error(name + ": cannot cut back to the checkpoint");
  s.rows_ = rows;
  return s;
}

void Series::append(const void* row) {
  std::vector<hsize_t> size{rows_ + 1}, start{rows_}, count{1};
  for (hsize_t t : tail_) {
    size.push_back(t);
    start.push_back(0);
    count.push_back(t);
  }
  if (H5Dset_extent(set_, size.data()) < 0) throw Error("cannot extend a dataset");
  Handle file_space(H5Dget_space(set_), H5Sclose);
  H5Sselect_hyperslab(file_space, H5S_SELECT_SET, start.data(), nullptr, count.data(), nullptr);
  Handle mem_space(H5Screate_simple(static_cast<int>(count.size()), count.data(), nullptr), H5Sclose);
  if (H5Dwrite(set_, mem_type_, mem_space, file_space, H5P_DEFAULT, row) < 0) throw Error("cannot write a dataset row");
  ++rows_;
}

void write_array(hid_t parent, const std::string& name, const std::vector<double>& data, std::vector<hsize_t> d) {
  Handle space(H5Screate_simple(static_cast<int>(d.size()), d.data(), nullptr), H5Sclose);
  Handle set(H5Dcreate2(parent, name.c_str(), H5T_IEEE_F64LE, space, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), H5Dclose);
  if (H5Dwrite(set, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, data.data()) < 0) throw Error("cannot write " + name);
}

void write_string_attribute(hid_t obj, const std::string& name, const std::string& value) {
  Handle type(H5Tcopy(H5T_C_S1), H5Tclose);
  H5Tset_size(type, value.size() + 1);  // room for the terminator
  Handle space(H5Screate(H5S_SCALAR), H5Sclose);
  Handle attr(H5Acreate2(obj, name.c_str(), type, space, H5P_DEFAULT, H5P_DEFAULT), H5Aclose);
  H5Awrite(attr, type, value.c_str());
}

void write_double_attribute(hid_t obj, const std::string& name, double value) {
  if (H5Aexists(obj, name.c_str()) > 0) H5Adelete(obj, name.c_str());  // a rewrite replaces it
  Handle space(H5Screate(H5S_SCALAR), H5Sclose);
  Handle attr(H5Acreate2(obj, name.c_str(), H5T_IEEE_F64LE, space, H5P_DEFAULT, H5P_DEFAULT), H5Aclose);
  H5Awrite(attr, H5T_NATIVE_DOUBLE, &value);
}

bool exists(hid_t parent, const std::string& path) {
  // Walk the path so a missing group is "no" rather than an error.
  std::size_t pos = 0;
  while (true) {
    pos = path.find('/', pos + 1);
    const std::string part = path.substr(0, pos);
    if (H5Lexists(parent, part.c_str(), H5P_DEFAULT) <= 0) return false;
    if (pos == std::string::npos) return true;
  }
}

std::vector<hsize_t> dims(hid_t parent, const std::string& path) {
  if (!exists(parent, path)) throw Error("no dataset " + path);
  Handle set(H5Dopen2(parent, path.c_str(), H5P_DEFAULT), H5Dclose);
  Handle space(H5Dget_space(set), H5Sclose);
  const int rank = H5Sget_simple_extent_ndims(space);
  if (rank < 0 || rank > 8) throw Error(path + ": not a dataset of this program's shapes (rank " + std::to_string(rank) + ")");
  std::vector<hsize_t> d(static_cast<std::size_t>(rank));
  if (H5Sget_simple_extent_dims(space, d.data(), nullptr) < 0) throw Error(path + ": unreadable dimensions");
  // A file is untrusted: its dimensions must fit what it stores before anything is allocated for
  // them (compressed data may hold up to deflate's ~1000:1 more than its bytes).
  hsize_t values = 1;
  for (hsize_t n : d) {
    if (n != 0 && values > std::numeric_limits<hsize_t>::max() / n) throw Error(path + ": dimensions overflow");
    values *= n;
  }
  // Numbers of at most 8 bytes: libhdf5 converts through a buffer of the values times the file
  // type's size, which a hostile type claims in gigabytes.
  Handle type(H5Dget_type(set), H5Tclose);
  const H5T_class_t kind = H5Tget_class(type);
  const std::size_t value_bytes = H5Tget_size(type);
  if ((kind != H5T_FLOAT && kind != H5T_INTEGER) || value_bytes > 8)
    throw Error(path + ": not a dataset of numbers (its type: class " + std::to_string(static_cast<int>(kind)) + ", " +
                std::to_string(value_bytes) + " bytes)");
  Handle plist(H5Dget_create_plist(set), H5Pclose);
  const int filters = H5Pget_nfilters(plist);
  // What it stores, as the file says, but never more than the file itself holds (a hostile file's
  // dataset may claim terabytes stored).
  hsize_t file_bytes = 0;
  {
    Handle file(H5Iget_file_id(set), H5Fclose);
    if (H5Fget_filesize(file, &file_bytes) < 0) throw Error(path + ": the file's size is unreadable");
  }
  const hsize_t stored = std::min(H5Dget_storage_size(set), file_bytes);
  const long double can_hold = (filters > 0 ? 1100.0L : 1.0L) * stored + (1u << 20);
  if (static_cast<long double>(values) * 8 > can_hold)
    throw Error(path + ": claims " + std::to_string(values) + " values but stores " + std::to_string(stored) + " bytes");
  // libhdf5 allocates a whole chunk to read from it: a chunk's claimed size is checked too, against
  // 64 MiB or, where more (run.h5's chunk is a frame, which grows with the spheres), twice the data.
  if (H5Pget_layout(plist) == H5D_CHUNKED) {
    std::array<hsize_t, H5S_MAX_RANK> chunk{};
    const int chunk_rank = H5Pget_chunk(plist, H5S_MAX_RANK, chunk.data());
    long double bytes = value_bytes;
    for (int k = 0; k < std::min(chunk_rank, H5S_MAX_RANK); ++k) bytes *= chunk[static_cast<std::size_t>(k)];
    const long double data_bytes = static_cast<long double>(values) * value_bytes;
    if (chunk_rank < 0 || bytes > std::max(kMostChunkBytes, 2 * data_bytes))
      throw Error(path + ": chunks of " + std::to_string(static_cast<double>(bytes)) + " bytes, beyond what this program writes or reads");
  }
  return d;
}

namespace {
// Rows [first, first + count) of a dataset whose dimensions d were checked (dims()).
std::vector<double> read_checked_rows(hid_t parent, const std::string& path, std::vector<hsize_t> d, hsize_t first, hsize_t count) {
  Handle set(H5Dopen2(parent, path.c_str(), H5P_DEFAULT), H5Dclose);
  Handle file_space(H5Dget_space(set), H5Sclose);
  if (d.empty()) d = {1};
  if (first + count > d[0]) throw Error(path + ": rows out of range");
  std::vector<hsize_t> start(d.size(), 0), cnt = d;
  start[0] = first;
  cnt[0] = count;
  H5Sselect_hyperslab(file_space, H5S_SELECT_SET, start.data(), nullptr, cnt.data(), nullptr);
  Handle mem(H5Screate_simple(static_cast<int>(cnt.size()), cnt.data(), nullptr), H5Sclose);
  std::vector<double> out(std::accumulate(cnt.begin(), cnt.end(), hsize_t{1}, std::multiplies<>()));
  if (H5Dread(set, H5T_NATIVE_DOUBLE, mem, file_space, H5P_DEFAULT, out.data()) < 0)
    throw Error(path + ": cannot read (truncated file?)");
  return out;
}
}  // namespace

std::vector<double> read_doubles(hid_t parent, const std::string& path) {
  const auto d = dims(parent, path);  // checked once for the read below
  return read_checked_rows(parent, path, d, 0, d.empty() ? 1 : d[0]);
}

std::vector<double> read_rows(hid_t parent, const std::string& path, hsize_t first, hsize_t count) {
  return read_checked_rows(parent, path, dims(parent, path), first, count);
}

std::string read_string_attribute(hid_t obj, const std::string& name) {
  if (H5Aexists(obj, name.c_str()) <= 0) throw Error("no attribute " + name);
  Handle attr(H5Aopen(obj, name.c_str(), H5P_DEFAULT), H5Aclose);
  Handle type(H5Aget_type(attr), H5Tclose);
  // The size its type claims checked against what the file stores for it before it is allocated.
  const std::size_t size = H5Tget_size(type);
  if (H5Tget_class(type) != H5T_STRING || size == 0 || size > H5Aget_storage_size(attr))
    throw Error("attribute " + name + ": not a string of the " + std::to_string(H5Aget_storage_size(attr)) + " bytes it stores");
  std::string s(size, '\0');
  Handle mem(H5Tcopy(H5T_C_S1), H5Tclose);
  H5Tset_size(mem, s.size());
  H5Aread(attr, mem, s.data());
  while (!s.empty() && s.back() == '\0') s.pop_back();
  return s;
}

double read_double_attribute(hid_t obj, const std::string& name) {
  if (H5Aexists(obj, name.c_str()) <= 0) throw Error("no attribute " + name);
  Handle attr(H5Aopen(obj, name.c_str(), H5P_DEFAULT), H5Aclose);
  double v = 0;
  H5Aread(attr, H5T_NATIVE_DOUBLE, &v);
  return v;
}

int read_count_attribute(hid_t obj, const std::string& name, int lo, int hi) {
  const double v = read_double_attribute(obj, name);
  if (!(v >= lo && v <= hi) || v != std::floor(v))
    throw Error("attribute " + name + " = " + std::to_string(v) + ": expected a whole number from " + std::to_string(lo) + " to " +
                std::to_string(hi));
  return static_cast<int>(v);
}

}  // namespace rheomap::h5
