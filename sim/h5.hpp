#pragma once
// Thin RAII over the HDF5 C API: just what run.h5 and the fill cache need.
#include <hdf5.h>

#include <stdexcept>
#include <string>
#include <vector>

namespace rheomap::h5 {

struct Error : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// Owns one hid_t and closes it with the matching H5?close.
class Handle {
 public:
  Handle() = default;
  Handle(hid_t id, herr_t (*closer)(hid_t)) : id_(id), close_(closer) {
    if (id < 0) throw Error("HDF5 call failed");
  }
  Handle(Handle&& o) noexcept : id_(o.id_), close_(o.close_) { o.id_ = -1; }
  Handle& operator=(Handle&& o) noexcept {
    reset();
    id_ = o.id_;
    close_ = o.close_;
    o.id_ = -1;
    return *this;
  }
  Handle(const Handle&) = delete;
  Handle& operator=(const Handle&) = delete;
  ~Handle() { reset(); }
  void reset() {
    if (id_ >= 0 && close_) close_(id_);
    id_ = -1;
  }
  hid_t get() const { return id_; }
  operator hid_t() const { return id_; }

 private:
  hid_t id_ = -1;
  herr_t (*close_)(hid_t) = nullptr;
};

// Silence HDF5's own stack printing; errors surface as exceptions with our message.
void quiet();

Handle create_file(const std::string& path);
Handle open_file_read(const std::string& path);   // throws Error naming the path
Handle open_file_write(const std::string& path);  // an existing file, to append to
Handle create_group(hid_t parent, const std::string& name);

// Extendible dataset of shape (0, tail...) that grows along its first axis.
class Series {
 public:
  Series() = default;
  Series(hid_t parent, const std::string& name, hid_t mem_type, hid_t file_type, std::vector<hsize_t> tail, hsize_t chunk_rows,
         bool compress);
  // An existing series, cut back to its first `rows` rows (what a checkpoint had written).
  static Series reopen(hid_t parent, const std::string& name, hid_t mem_type, std::vector<hsize_t> tail, hsize_t rows);
  void append(const void* row_data);  // one row of prod(tail) values of mem_type
  hsize_t rows() const { return rows_; }

 private:
  Handle set_;
  hid_t mem_type_ = -1;
  std::vector<hsize_t> tail_;
  hsize_t rows_ = 0;
};

void write_array(hid_t parent, const std::string& name, const std::vector<double>& data, std::vector<hsize_t> dims);
void write_string_attribute(hid_t obj, const std::string& name, const std::string& value);
void write_double_attribute(hid_t obj, const std::string& name, double value);

bool exists(hid_t parent, const std::string& path);
std::vector<hsize_t> dims(hid_t parent, const std::string& path);
std::vector<double> read_doubles(hid_t parent, const std::string& path);
// Rows [first, first+count) of a dataset along its first axis, as doubles.
std::vector<double> read_rows(hid_t parent, const std::string& path, hsize_t first, hsize_t count);
std::string read_string_attribute(hid_t obj, const std::string& name);
double read_double_attribute(hid_t obj, const std::string& name);
// A count stored as a number (frames a cycle, cells along x): a whole number in [lo, hi], checked
// before it becomes an int (a hostile file's 1e93 would overflow it); else Error naming it.
int read_count_attribute(hid_t obj, const std::string& name, int lo, int hi);

}  // namespace rheomap::h5
