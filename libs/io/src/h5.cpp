#include "sfrc/io/h5.hpp"

#include <cmath>

#include <hdf5.h>
#include <signal.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <type_traits>

#include "sfrc/core/error.hpp"

namespace fs = std::filesystem;

namespace sfrc::io {

static_assert(std::is_same_v<hid_t, hid>, "hid_t is expected to be int64_t");

namespace {

struct SilenceHdf5 {
  SilenceHdf5() { H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr); }
};
void silence() { static SilenceHdf5 once; }

int close_group(hid id) { return H5Gclose(id); }
int close_file(hid id) { return H5Fclose(id); }
int close_dataset(hid id) { return H5Dclose(id); }
int close_space(hid id) { return H5Sclose(id); }
int close_type(hid id) { return H5Tclose(id); }
int close_plist(hid id) { return H5Pclose(id); }
int close_attribute(hid id) { return H5Aclose(id); }

template <class T> hid_t native_type();
template <> hid_t native_type<double>() { return H5T_NATIVE_DOUBLE; }
template <> hid_t native_type<float>() { return H5T_NATIVE_FLOAT; }
template <> hid_t native_type<std::uint8_t>() { return H5T_NATIVE_UINT8; }
template <> hid_t native_type<std::uint32_t>() { return H5T_NATIVE_UINT32; }
template <> hid_t native_type<std::int32_t>() { return H5T_NATIVE_INT32; }
template <> hid_t native_type<std::int64_t>() { return H5T_NATIVE_INT64; }
template <> hid_t native_type<std::uint64_t>() { return H5T_NATIVE_UINT64; }

Handle string_type() {
  Handle t(H5Tcopy(H5T_C_S1), close_type);
  H5Tset_size(t.get(), H5T_VARIABLE);
  H5Tset_cset(t.get(), H5T_CSET_UTF8);
  return t;
}

ElementType classify(hid_t type) {
  const H5T_class_t cls = H5Tget_class(type);
  const std::size_t size = H5Tget_size(type);
  if (cls == H5T_FLOAT) return size == 8 ? ElementType::f64 : ElementType::f32;
  if (cls == H5T_STRING) return ElementType::string;
  if (cls == H5T_INTEGER) {
    const bool is_signed = H5Tget_sign(type) == H5T_SGN_2;
    if (size == 1 && !is_signed) return ElementType::u8;
    if (size == 4) return is_signed ? ElementType::i32 : ElementType::u32;
    if (size == 8) return is_signed ? ElementType::i64 : ElementType::u64;
  }
  return ElementType::other;
}

bool is_float(ElementType t) { return t == ElementType::f64 || t == ElementType::f32; }
bool is_integer(ElementType t) {
  return t == ElementType::u8 || t == ElementType::u32 || t == ElementType::i32 || t == ElementType::i64 ||
         t == ElementType::u64;
}

// True when every component of a relative path exists (H5Lexists needs the parents to exist).
bool path_exists(hid_t loc, const std::string& path) {
  std::string prefix;
  std::size_t start = 0;
  while (start <= path.size()) {
    const auto slash = path.find('/', start);
    const std::string part = path.substr(start, slash == std::string::npos ? std::string::npos : slash - start);
    if (!part.empty()) {
      prefix += (prefix.empty() ? "" : "/") + part;
      if (H5Lexists(loc, prefix.c_str(), H5P_DEFAULT) <= 0) return false;
    }
    if (slash == std::string::npos) break;
    start = slash + 1;
  }
  return true;
}

}  // namespace

std::string type_name(ElementType t) {
  switch (t) {
    case ElementType::f64: return "float64";
    case ElementType::f32: return "float32";
    case ElementType::u8: return "uint8";
    case ElementType::u32: return "uint32";
    case ElementType::i32: return "int32";
    case ElementType::i64: return "int64";
    case ElementType::u64: return "uint64";
    case ElementType::string: return "string";
    default: return "other";
  }
}

template <> ElementType element_type<double>() { return ElementType::f64; }
template <> ElementType element_type<float>() { return ElementType::f32; }
template <> ElementType element_type<std::uint8_t>() { return ElementType::u8; }
template <> ElementType element_type<std::uint32_t>() { return ElementType::u32; }
template <> ElementType element_type<std::int32_t>() { return ElementType::i32; }
template <> ElementType element_type<std::int64_t>() { return ElementType::i64; }
template <> ElementType element_type<std::uint64_t>() { return ElementType::u64; }

std::string shape_text(const Shape& s) {
  std::string out = "[";
  for (std::size_t i = 0; i < s.size(); ++i) out += (i ? ", " : "") + std::to_string(s[i]);
  return out + "]";
}

Handle::Handle(hid id, int (*close)(hid)) : id_(id), close_(close) {}
Handle::~Handle() { reset(); }
Handle::Handle(Handle&& o) noexcept : id_(o.id_), close_(o.close_) { o.id_ = -1; }
Handle& Handle::operator=(Handle&& o) noexcept {
  if (this != &o) {
    reset();
    id_ = o.id_;
    close_ = o.close_;
    o.id_ = -1;
  }
  return *this;
}
void Handle::reset() {
  if (id_ >= 0 && close_) close_(id_);
  id_ = -1;
}

std::string Group::full(const std::string& name) const {
  if (!name.empty() && name.front() == '/') return name;
  return (path_ == "/" ? "/" : path_ + "/") + name;
}

void Group::fail(const std::string& field, const std::string& problem, const std::string& allowed) const {
  throw Error(ErrorContext{file_, full(field), "", allowed}, problem);
}

Group Group::create_group(const std::string& name) {
  silence();
  if (path_exists(id(), name)) return group(name);
  Handle lcpl(H5Pcreate(H5P_LINK_CREATE), close_plist);
  H5Pset_create_intermediate_group(lcpl.get(), 1);
  Handle gcpl(H5Pcreate(H5P_GROUP_CREATE), close_plist);
  H5Pset_obj_track_times(gcpl.get(), 0);  // no timestamps: same content, same bytes
  Handle g(H5Gcreate2(id(), name.c_str(), lcpl.get(), gcpl.get(), H5P_DEFAULT), close_group);
  if (!g.valid()) fail(name, "cannot create the group");
  return Group(std::move(g), file_, full(name));
}

Group Group::group(const std::string& name) const {
  silence();
  if (!path_exists(id(), name)) fail(name, "missing group");
  Handle g(H5Gopen2(id(), name.c_str(), H5P_DEFAULT), close_group);
  if (!g.valid()) fail(name, "not a group");
  return Group(std::move(g), file_, full(name));
}

void Group::copy_group(const Group& source, const std::string& name) {
  silence();
  if (path_exists(id(), name)) fail(name, "already exists: not overwritten by a copy");
  Handle lcpl(H5Pcreate(H5P_LINK_CREATE), close_plist);
  H5Pset_create_intermediate_group(lcpl.get(), 1);
  if (H5Ocopy(source.id(), ".", id(), name.c_str(), H5P_DEFAULT, lcpl.get()) < 0)
    fail(name, "cannot copy the group " + source.path() + " of " + source.file_name() + " here");
}

bool Group::exists(const std::string& name) const {
  silence();
  return path_exists(id(), name);
}

std::vector<std::string> Group::children() const {
  std::vector<std::string> names;
  H5G_info_t info;
  if (H5Gget_info(id(), &info) < 0) return names;
  for (hsize_t i = 0; i < info.nlinks; ++i) {
    const ssize_t len = H5Lget_name_by_idx(id(), ".", H5_INDEX_NAME, H5_ITER_INC, i, nullptr, 0, H5P_DEFAULT);
    if (len < 0) continue;
    std::string name(static_cast<std::size_t>(len), '\0');
    H5Lget_name_by_idx(id(), ".", H5_INDEX_NAME, H5_ITER_INC, i, name.data(), name.size() + 1, H5P_DEFAULT);
    names.push_back(name);
  }
  return names;
}

template <class T>
void Group::write(const std::string& name, const T* data, const Shape& shape, const std::string& units) {
  silence();
  std::vector<hsize_t> dims(shape.begin(), shape.end());
  Handle space(dims.empty() ? H5Screate(H5S_SCALAR)
                            : H5Screate_simple(static_cast<int>(dims.size()), dims.data(), nullptr),
               close_space);
  Handle dcpl(H5Pcreate(H5P_DATASET_CREATE), close_plist);
  H5Pset_obj_track_times(dcpl.get(), 0);
  std::size_t count = 1;
  for (auto d : shape) count *= d;
  const std::size_t bytes = count * sizeof(T);
  if (!dims.empty() && count > 0 && bytes > (256u << 10)) {
    // Chunks of at most 1 MiB: shrink the slowest dimensions first.
    std::vector<hsize_t> chunk = dims;
    for (std::size_t d = 0; d < chunk.size(); ++d) {
      std::size_t chunk_bytes = sizeof(T);
      for (auto c : chunk) chunk_bytes *= c;
      if (chunk_bytes <= (1u << 20)) break;
      const std::size_t rest = chunk_bytes / chunk[d];
      chunk[d] = std::max<hsize_t>(1, (1u << 20) / rest);
    }
    H5Pset_chunk(dcpl.get(), static_cast<int>(chunk.size()), chunk.data());
    H5Pset_shuffle(dcpl.get());
    H5Pset_deflate(dcpl.get(), 4);
  }
  Handle lcpl(H5Pcreate(H5P_LINK_CREATE), close_plist);
  H5Pset_create_intermediate_group(lcpl.get(), 1);
  if (path_exists(id(), name)) H5Ldelete(id(), name.c_str(), H5P_DEFAULT);
  Handle ds(H5Dcreate2(id(), name.c_str(), native_type<T>(), space.get(), lcpl.get(), dcpl.get(), H5P_DEFAULT),
            close_dataset);
  if (!ds.valid()) fail(name, "cannot create the dataset");
  if (count > 0 && H5Dwrite(ds.get(), native_type<T>(), H5S_ALL, H5S_ALL, H5P_DEFAULT, data) < 0)
    fail(name, "cannot write the dataset (disk full?)");
  // units attribute
  Handle st = string_type();
  Handle aspace(H5Screate(H5S_SCALAR), close_space);
  Handle attr(H5Acreate2(ds.get(), "units", st.get(), aspace.get(), H5P_DEFAULT, H5P_DEFAULT), close_attribute);
  const char* u = units.c_str();
  H5Awrite(attr.get(), st.get(), &u);
}

void Group::write_string(const std::string& name, const std::string& text) {
  silence();
  Handle st = string_type();
  Handle space(H5Screate(H5S_SCALAR), close_space);
  Handle lcpl(H5Pcreate(H5P_LINK_CREATE), close_plist);
  H5Pset_create_intermediate_group(lcpl.get(), 1);
  if (path_exists(id(), name)) H5Ldelete(id(), name.c_str(), H5P_DEFAULT);
  Handle dcpl(H5Pcreate(H5P_DATASET_CREATE), close_plist);
  H5Pset_obj_track_times(dcpl.get(), 0);
  Handle ds(H5Dcreate2(id(), name.c_str(), st.get(), space.get(), lcpl.get(), dcpl.get(), H5P_DEFAULT),
            close_dataset);
  if (!ds.valid()) fail(name, "cannot create the dataset");
  const char* p = text.c_str();
  H5Dwrite(ds.get(), st.get(), H5S_ALL, H5S_ALL, H5P_DEFAULT, &p);
  Handle aspace(H5Screate(H5S_SCALAR), close_space);
  Handle attr(H5Acreate2(ds.get(), "units", st.get(), aspace.get(), H5P_DEFAULT, H5P_DEFAULT), close_attribute);
  const char* u = "";
  H5Awrite(attr.get(), st.get(), &u);
}

Group::Info Group::info(const std::string& name) const {
  silence();
  if (!path_exists(id(), name)) fail(name, "missing dataset");
  Handle ds(H5Dopen2(id(), name.c_str(), H5P_DEFAULT), close_dataset);
  if (!ds.valid()) fail(name, "not a dataset");
  Handle type(H5Dget_type(ds.get()), close_type);
  Handle space(H5Dget_space(ds.get()), close_space);
  const int rank = H5Sget_simple_extent_ndims(space.get());
  std::vector<hsize_t> dims(static_cast<std::size_t>(std::max(rank, 0)));
  if (rank > 0) H5Sget_simple_extent_dims(space.get(), dims.data(), nullptr);
  return {classify(type.get()), Shape(dims.begin(), dims.end())};
}

Group::Info Group::info_of_kind(const std::string& name, ElementType want) const {
  const Info inf = info(name);
  if ((is_float(want) && !is_float(inf.type)) || (is_integer(want) && !is_integer(inf.type)))
    fail(name, "wrong type " + type_name(inf.type), std::string(is_float(want) ? "a floating-point" : "an integer") +
                                                        " dataset");
  return inf;
}

template <class T>
std::vector<T> Group::read(const std::string& name, const std::vector<std::size_t>& expected,
                           const std::string& units, Shape* shape_out) const {
  const Info inf = info_of_kind(name, element_type<T>());
  if (!expected.empty()) {
    bool ok = expected.size() == inf.shape.size();
    for (std::size_t i = 0; ok && i < expected.size(); ++i) ok = expected[i] == 0 || expected[i] == inf.shape[i];
    if (!ok) {
      std::string want_shape = "[";
      for (std::size_t i = 0; i < expected.size(); ++i)
        want_shape += (i ? ", " : "") + (expected[i] == 0 ? std::string("any") : std::to_string(expected[i]));
      fail(name, "wrong shape " + shape_text(inf.shape), "shape " + want_shape + "]");
    }
  }
  if (!units.empty()) {
    const std::string u = this->units(name);
    if (u != units) fail(name, "wrong units '" + u + "'", "'" + units + "'");
  }
  std::size_t count = 1;
  for (auto d : inf.shape) count *= d;
  std::vector<T> out(count);
  read_into(name, out.data(), count);
  if (shape_out) *shape_out = inf.shape;
  return out;
}

template <class T>
void Group::read_into(const std::string& name, T* out, std::size_t count) const {
  silence();
  Handle ds(H5Dopen2(id(), name.c_str(), H5P_DEFAULT), close_dataset);
  if (!ds.valid()) fail(name, "missing dataset");
  Handle space(H5Dget_space(ds.get()), close_space);
  const auto n = static_cast<std::size_t>(H5Sget_simple_extent_npoints(space.get()));
  if (n != count) fail(name, "holds " + std::to_string(n) + " values, expected " + std::to_string(count));
  if (count > 0 && H5Dread(ds.get(), native_type<T>(), H5S_ALL, H5S_ALL, H5P_DEFAULT, out) < 0)
    fail(name, "cannot read the dataset (corrupt file?)");
}

template <class T>
std::vector<T> Group::read_rows(const std::string& name, std::size_t first, std::size_t rows) const {
  const Info inf = info_of_kind(name, element_type<T>());
  if (inf.shape.empty() || first + rows > inf.shape[0])
    fail(name, "rows [" + std::to_string(first) + ", " + std::to_string(first + rows) + ") outside " + shape_text(inf.shape),
         "rows within the first dimension");
  std::vector<hsize_t> start(inf.shape.size(), 0), count(inf.shape.begin(), inf.shape.end());
  start[0] = first;
  count[0] = rows;
  std::size_t values = 1;
  for (auto c : count) values *= static_cast<std::size_t>(c);
  std::vector<T> out(values);
  if (values == 0) return out;
  silence();
  Handle ds(H5Dopen2(id(), name.c_str(), H5P_DEFAULT), close_dataset);
  Handle file_space(H5Dget_space(ds.get()), close_space);
  Handle memory_space(H5Screate_simple(static_cast<int>(count.size()), count.data(), nullptr), close_space);
  if (H5Sselect_hyperslab(file_space.get(), H5S_SELECT_SET, start.data(), nullptr, count.data(), nullptr) < 0 ||
      H5Dread(ds.get(), native_type<T>(), memory_space.get(), file_space.get(), H5P_DEFAULT, out.data()) < 0)
    fail(name, "cannot read the rows (corrupt file?)");
  return out;
}

std::string Group::read_string(const std::string& name) const {
  const Info inf = info(name);
  if (inf.type != ElementType::string) fail(name, "wrong type " + type_name(inf.type), "a string");
  Handle ds(H5Dopen2(id(), name.c_str(), H5P_DEFAULT), close_dataset);
  Handle st = string_type();
  char* p = nullptr;
  if (H5Dread(ds.get(), st.get(), H5S_ALL, H5S_ALL, H5P_DEFAULT, &p) < 0) fail(name, "cannot read the string");
  std::string out = p ? p : "";
  H5free_memory(p);
  return out;
}

namespace {
std::string read_string_attribute(hid_t obj, const char* name) {
  Handle attr(H5Aopen(obj, name, H5P_DEFAULT), close_attribute);
  if (!attr.valid()) return "";
  Handle type(H5Aget_type(attr.get()), close_type);
  if (H5Tget_class(type.get()) != H5T_STRING) return "";
  if (H5Tis_variable_str(type.get()) > 0) {
    Handle st = string_type();
    char* p = nullptr;
    if (H5Aread(attr.get(), st.get(), &p) < 0) return "";
    std::string out = p ? p : "";
    H5free_memory(p);
    return out;
  }
  const std::size_t size = H5Tget_size(type.get());
  std::string out(size, '\0');
  Handle mem(H5Tcopy(H5T_C_S1), close_type);
  H5Tset_size(mem.get(), size);
  if (H5Aread(attr.get(), mem.get(), out.data()) < 0) return "";
  while (!out.empty() && out.back() == '\0') out.pop_back();
  return out;
}
}  // namespace

std::string Group::units(const std::string& name) const {
  Handle ds(H5Oopen(id(), name.c_str(), H5P_DEFAULT), [](hid i) { return H5Oclose(i); });
  if (!ds.valid()) fail(name, "missing dataset");
  if (H5Aexists(ds.get(), "units") <= 0) fail(name, "has no 'units' attribute");
  return read_string_attribute(ds.get(), "units");
}

namespace {
void delete_if_exists(hid_t obj, const std::string& name) {
  if (H5Aexists(obj, name.c_str()) > 0) H5Adelete(obj, name.c_str());
}
template <class T>
void write_numeric_attribute(hid_t obj, const std::string& name, const T* values, std::size_t n, bool scalar) {
  delete_if_exists(obj, name);
  const hsize_t dims[1] = {n};
  Handle space(scalar ? H5Screate(H5S_SCALAR) : H5Screate_simple(1, dims, nullptr), close_space);
  Handle attr(H5Acreate2(obj, name.c_str(), native_type<T>(), space.get(), H5P_DEFAULT, H5P_DEFAULT),
              close_attribute);
  H5Awrite(attr.get(), native_type<T>(), values);
}
}  // namespace

void Group::set_attribute(const std::string& name, double value) {
  write_numeric_attribute(id(), name, &value, 1, true);
}
void Group::set_attribute(const std::string& name, std::int64_t value) {
  write_numeric_attribute(id(), name, &value, 1, true);
}
void Group::set_attribute(const std::string& name, const std::vector<double>& values) {
  write_numeric_attribute(id(), name, values.data(), values.size(), false);
}
void Group::set_attribute(const std::string& name, const std::string& value) {
  delete_if_exists(id(), name);
  Handle st = string_type();
  Handle space(H5Screate(H5S_SCALAR), close_space);
  Handle attr(H5Acreate2(id(), name.c_str(), st.get(), space.get(), H5P_DEFAULT, H5P_DEFAULT), close_attribute);
  const char* p = value.c_str();
  H5Awrite(attr.get(), st.get(), &p);
}

bool Group::has_attribute(const std::string& name) const { return H5Aexists(id(), name.c_str()) > 0; }

std::vector<double> Group::attribute_numbers(const std::string& name) const {
  if (!has_attribute(name)) fail("@" + name, "missing attribute");
  Handle attr(H5Aopen(id(), name.c_str(), H5P_DEFAULT), close_attribute);
  Handle type(H5Aget_type(attr.get()), close_type);
  const H5T_class_t cls = H5Tget_class(type.get());
  if (cls != H5T_FLOAT && cls != H5T_INTEGER) fail("@" + name, "attribute is not numeric", "a number");
  Handle space(H5Aget_space(attr.get()), close_space);
  const auto n = static_cast<std::size_t>(H5Sget_simple_extent_npoints(space.get()));
  std::vector<double> out(n);
  if (n > 0) H5Aread(attr.get(), H5T_NATIVE_DOUBLE, out.data());
  return out;
}

double Group::attribute_number(const std::string& name) const {
  const auto v = attribute_numbers(name);
  if (v.size() != 1) fail("@" + name, "attribute holds " + std::to_string(v.size()) + " values", "a single number");
  return v[0];
}

std::int64_t Group::attribute_integer(const std::string& name, std::int64_t min, std::int64_t max) const {
  const double v = attribute_number(name);
  if (!(v >= static_cast<double>(min) && v <= static_cast<double>(max)) || v != std::floor(v))
    fail("@" + name, "not an integer in range (" + std::to_string(v) + ")",
         "an integer in [" + std::to_string(min) + ", " + std::to_string(max) + "]");
  return static_cast<std::int64_t>(v);
}

std::string Group::attribute_string(const std::string& name) const {
  if (!has_attribute(name)) fail("@" + name, "missing attribute");
  return read_string_attribute(id(), name.c_str());
}

File File::create(const std::string& path) {
  silence();
  Handle fcpl(H5Pcreate(H5P_FILE_CREATE), close_plist);
  H5Pset_obj_track_times(fcpl.get(), 0);
  Handle f(H5Fcreate(path.c_str(), H5F_ACC_TRUNC, fcpl.get(), H5P_DEFAULT), close_file);
  if (!f.valid()) throw Error(ErrorContext{path, "", "", ""}, "cannot create the file (directory missing or not writable?)");
  return of(std::move(f), path);
}

File File::in_memory(const std::string& name) {
  silence();
  constexpr std::size_t kGrowBy = 1 << 20;  // bytes the core driver adds at a time
  Handle fapl(H5Pcreate(H5P_FILE_ACCESS), close_plist);
  H5Pset_fapl_core(fapl.get(), kGrowBy, 0);  // no backing store
  Handle fcpl(H5Pcreate(H5P_FILE_CREATE), close_plist);
  H5Pset_obj_track_times(fcpl.get(), 0);
  // HDF5 knows an in-memory file by its name: each gets its own, so that several can be open.
  static std::atomic<unsigned long> created{0};
  const std::string unique = name + " #" + std::to_string(++created);
  Handle f(H5Fcreate(unique.c_str(), H5F_ACC_TRUNC, fcpl.get(), fapl.get()), close_file);
  if (!f.valid()) throw Error(ErrorContext{name, "", "", ""}, "cannot create the in-memory HDF5 file");
  return of(std::move(f), name);
}

File File::open_read(const std::string& path) {
  silence();
  std::error_code ec;
  if (!fs::exists(path, ec)) throw Error(ErrorContext{path, "", "", ""}, "no such file");
  if (fs::is_directory(path, ec))
    throw Error(ErrorContext{path, "", "", "an HDF5 file written by sfrc"}, "a folder, not a file");
  if (H5Fis_hdf5(path.c_str()) <= 0) throw Error(ErrorContext{path, "", "", "an HDF5 file written by sfrc"}, "not an HDF5 file");
  Handle f(H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), close_file);
  if (!f.valid()) throw Error(ErrorContext{path, "", "", ""}, "cannot open the HDF5 file (corrupt or truncated?)");
  return of(std::move(f), path);
}

File File::of(Handle file, const std::string& name) {
  File out;
  out.handle_ = std::move(file);
  out.file_ = name;
  out.path_ = "/";
  return out;
}

void File::close() { handle_.reset(); }

OutputFile::OutputFile(std::string path) : path_(std::move(path)) {
  const fs::path p(path_);
  const fs::path dir = p.has_parent_path() ? p.parent_path() : fs::path(".");
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) fs::create_directories(dir, ec);
  const std::string stem = "." + p.filename().string() + ".tmp.";
  // Temporaries of this output left by processes that no longer live (killed before commit).
  for (const auto& e : fs::directory_iterator(dir, ec)) {
    const std::string name = e.path().filename().string();
    if (name.rfind(stem, 0) != 0) continue;
    const std::string pid = name.substr(stem.size());
    if (pid.empty() || pid.find_first_not_of("0123456789") != std::string::npos) continue;
    if (::kill(static_cast<pid_t>(std::stol(pid)), 0) != 0 && errno == ESRCH) fs::remove(e.path(), ec);
  }
  temp_ = (dir / (stem + std::to_string(getpid()))).string();
  file_ = File::create(temp_);
  file_.file_ = path_;  // errors name the final file
}

OutputFile::~OutputFile() {
  if (!committed_) {
    file_.close();
    std::error_code ec;
    fs::remove(temp_, ec);
  }
}

void OutputFile::commit() {
  if (committed_) return;
  H5Fflush(file_.id(), H5F_SCOPE_GLOBAL);
  file_.close();
  std::error_code ec;
  fs::rename(temp_, path_, ec);
  if (ec) throw Error(ErrorContext{path_, "", "", ""}, "cannot move the finished file into place: " + ec.message());
  committed_ = true;
}

void write_text_atomic(const std::string& path, const std::string& text) {
  const fs::path p(path);
  const fs::path dir = p.has_parent_path() ? p.parent_path() : fs::path(".");
  std::error_code ec;
  fs::create_directories(dir, ec);
  const std::string temp = (dir / ("." + p.filename().string() + ".tmp." + std::to_string(getpid()))).string();
  {
    std::ofstream out(temp, std::ios::binary | std::ios::trunc);
    if (!out) throw Error(ErrorContext{path, "", "", ""}, "cannot write the file");
    out << text;
    out.flush();
    if (!out) {
      fs::remove(temp, ec);
      throw Error(ErrorContext{path, "", "", ""}, "cannot write the file (disk full?)");
    }
  }
  fs::rename(temp, path, ec);
  if (ec) {
    fs::remove(temp, ec);
    throw Error(ErrorContext{path, "", "", ""}, "cannot move the finished file into place");
  }
}

#define SFRC_H5_INSTANTIATE(T)                                                                          \
  template void Group::write<T>(const std::string&, const T*, const Shape&, const std::string&);      \
  template std::vector<T> Group::read<T>(const std::string&, const std::vector<std::size_t>&,         \
                                         const std::string&, Shape*) const;                          \
  template void Group::read_into<T>(const std::string&, T*, std::size_t) const;                      \
  template std::vector<T> Group::read_rows<T>(const std::string&, std::size_t, std::size_t) const;
SFRC_H5_INSTANTIATE(double)
SFRC_H5_INSTANTIATE(float)
SFRC_H5_INSTANTIATE(std::uint8_t)
SFRC_H5_INSTANTIATE(std::uint32_t)
SFRC_H5_INSTANTIATE(std::int32_t)
SFRC_H5_INSTANTIATE(std::int64_t)
SFRC_H5_INSTANTIATE(std::uint64_t)
#undef SFRC_H5_INSTANTIATE

}  // namespace sfrc::io
