#pragma once
// A small RAII layer over the HDF5 C API (hdf5.h stays out of this header).
// Every dataset carries a `units` attribute; reads check type and shape and fail with an
// sfrc::Error naming the file and the dataset.
#include <cstdint>
#include <string>
#include <vector>

namespace sfrc::io {

// The largest seed the tools accept: attributes come back as doubles, which hold every integer
// up to 2^53 exactly.
constexpr std::int64_t kLargestSeed = 9007000000000000;
// The largest integer a double holds exactly (2^53): the bound of counts read from attributes.
constexpr std::int64_t kLargestExactInteger = 9007199254740992;

using hid = std::int64_t;  // hid_t (checked in h5.cpp)

class Handle {
 public:
  Handle() = default;
  Handle(hid id, int (*close)(hid));
  ~Handle();
  Handle(Handle&& other) noexcept;
  Handle& operator=(Handle&& other) noexcept;
  Handle(const Handle&) = delete;
  Handle& operator=(const Handle&) = delete;
  hid get() const { return id_; }
  bool valid() const { return id_ >= 0; }
  void reset();

 private:
  hid id_ = -1;
  int (*close_)(hid) = nullptr;
};

enum class ElementType { f64, f32, u8, u32, i32, i64, u64, string, other };
std::string type_name(ElementType t);

template <class T> ElementType element_type();

using Shape = std::vector<std::size_t>;
std::string shape_text(const Shape& s);

class Group {
 public:
  const std::string& file_name() const { return file_; }
  const std::string& path() const { return path_; }

  Group create_group(const std::string& name);  // intermediate groups are created too
  Group group(const std::string& name) const;   // opens; an error names the missing group
  bool exists(const std::string& name) const;    // a group or dataset at this relative path
  std::vector<std::string> children() const;
  // Copies the group `source` (another file's, or this one's) with everything below it to `name`.
  void copy_group(const Group& source, const std::string& name);

  // Writes an n-d array in C order (last index fastest). Large arrays are chunked (<= 1 MiB)
  // and gzip-compressed.
  template <class T>
  void write(const std::string& name, const T* data, const Shape& shape, const std::string& units);
  template <class T>
  void write(const std::string& name, const std::vector<T>& data, const Shape& shape,
             const std::string& units) {
    write(name, data.data(), shape, units);
  }
  void write_string(const std::string& name, const std::string& text);

  struct Info {
    ElementType type;
    Shape shape;
  };
  Info info(const std::string& name) const;

  // Reads a dataset, converting to T within the same class (integer or float). `expected`
  // lists the allowed extent per dimension (0 = any); `units` is checked when not empty.
  template <class T>
  std::vector<T> read(const std::string& name, const std::vector<std::size_t>& expected = {},
                      const std::string& units = "", Shape* shape = nullptr) const;
  // Rows [first, first + rows) along the first (slowest) dimension of a dataset: a process's
  // slab of a grid. An error names the dataset when they are not within it.
  template <class T>
  std::vector<T> read_rows(const std::string& name, std::size_t first, std::size_t rows) const;
  // Reads into caller-provided memory of exactly `count` elements (no copy of large grids).
  template <class T>
  void read_into(const std::string& name, T* out, std::size_t count) const;
  std::string read_string(const std::string& name) const;
  std::string units(const std::string& name) const;

  void set_attribute(const std::string& name, double value);
  void set_attribute(const std::string& name, std::int64_t value);
  void set_attribute(const std::string& name, const std::string& value);
  void set_attribute(const std::string& name, const char* value) { set_attribute(name, std::string(value)); }
  void set_attribute(const std::string& name, const std::vector<double>& values);
  bool has_attribute(const std::string& name) const;
  double attribute_number(const std::string& name) const;
  // A number that must be an integer in [min, max] (a count, a seed), else an error naming it.
  std::int64_t attribute_integer(const std::string& name, std::int64_t min, std::int64_t max) const;
  std::string attribute_string(const std::string& name) const;
  std::vector<double> attribute_numbers(const std::string& name) const;

  hid id() const { return handle_.get(); }

 protected:
  Group(Handle h, std::string file, std::string path)
      : handle_(std::move(h)), file_(std::move(file)), path_(std::move(path)) {}
  Group() = default;
  [[noreturn]] void fail(const std::string& field, const std::string& problem,
                         const std::string& allowed = "") const;
  // info(name), failing unless its elements convert to `want` (integer to integer, float to float).
  Info info_of_kind(const std::string& name, ElementType want) const;
  std::string full(const std::string& name) const;
  Handle handle_;
  std::string file_;
  std::string path_;
  friend class File;
  friend class OutputFile;
};

class File : public Group {
 public:
  static File create(const std::string& path);     // truncates
  static File open_read(const std::string& path);  // an error names the file if it is not HDF5
  // A file held in memory only (nothing on disk; gone at close): a snapshot a program keeps for
  // later copies into its files. `name` is what errors call it.
  static File in_memory(const std::string& name);
  void close();

 private:
  static File of(Handle file, const std::string& name);  // the root group of an open file
};

// Writes to "<dir>/.<name>.tmp.<pid>" and renames onto the final path at commit(): a crash or
// an exception never leaves a file under the final name. Without commit() the temp is removed.
class OutputFile {
 public:
  explicit OutputFile(std::string path);
  ~OutputFile();
  OutputFile(const OutputFile&) = delete;
  OutputFile& operator=(const OutputFile&) = delete;
  File& file() { return file_; }
  const std::string& path() const { return path_; }
  void commit();

 private:
  std::string path_;
  std::string temp_;
  File file_;
  bool committed_ = false;
};

// Text file written atomically (temp + rename).
void write_text_atomic(const std::string& path, const std::string& text);

}  // namespace sfrc::io
