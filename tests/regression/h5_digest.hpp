#pragma once
// Digests of an HDF5 file's contents for the regression tests: one SHA-256 per top-level object
// over its datasets' and attributes' values (in name order), leaving out what legitimately
// changes from run to run (provenance, paths, wall times).
#include <hdf5.h>

#include <algorithm>
#include <map>
#include <set>
#include <string>
#include <vector>

#include "sfrc/core/hash.hpp"

namespace sfrc::test {

struct Ignore {
  std::set<std::string> attributes, groups;
};

// Hashes the values of a dataset or attribute: strings as their characters, everything else as
// the bytes of its native type (the file's byte order does not matter).
template <class Read>
inline void hash_values(sfrc::Sha256& h, hid_t file_type, hid_t space, Read read) {
  const hssize_t points = H5Sget_simple_extent_npoints(space);
  const int rank = H5Sget_simple_extent_ndims(space);
  std::vector<hsize_t> dims(static_cast<std::size_t>(std::max(rank, 0)));
  if (rank > 0) H5Sget_simple_extent_dims(space, dims.data(), nullptr);
  for (hsize_t d : dims) h.update(&d, sizeof d);
  if (H5Tget_class(file_type) == H5T_STRING && H5Tis_variable_str(file_type) > 0) {
    const hid_t mem = H5Tcopy(H5T_C_S1);
    H5Tset_size(mem, H5T_VARIABLE);
    H5Tset_cset(mem, H5Tget_cset(file_type));
    std::vector<char*> text(static_cast<std::size_t>(points), nullptr);
    read(mem, text.data());
    for (char* t : text) {
      if (t) h.update(std::string(t));
      h.update("\n");
      H5free_memory(t);
    }
    H5Tclose(mem);
    return;
  }
  const hid_t mem = H5Tget_native_type(file_type, H5T_DIR_ASCEND);
  std::vector<unsigned char> bytes(static_cast<std::size_t>(points) * H5Tget_size(mem));
  read(mem, bytes.data());
  h.update(bytes.data(), bytes.size());
  H5Tclose(mem);
}

inline void hash_attributes(sfrc::Sha256& h, hid_t object, const Ignore& ignore) {
  struct Context {
    sfrc::Sha256* h;
    const Ignore* ignore;
  } context{&h, &ignore};
  hsize_t index = 0;
  H5Aiterate2(object, H5_INDEX_NAME, H5_ITER_INC, &index,
              [](hid_t location, const char* name, const H5A_info_t*, void* data) -> herr_t {
                auto* c = static_cast<Context*>(data);
                if (c->ignore->attributes.count(name)) return 0;
                const hid_t a = H5Aopen(location, name, H5P_DEFAULT);
                const hid_t type = H5Aget_type(a), space = H5Aget_space(a);
                c->h->update(std::string("@") + name);
                hash_values(*c->h, type, space, [&](hid_t mem, void* out) { H5Aread(a, mem, out); });
                H5Sclose(space);
                H5Tclose(type);
                H5Aclose(a);
                return 0;
              },
              &context);
}

// One digest per top-level object of the file ("@" for the root's attributes), every object
// below it visited in name order.
inline std::map<std::string, std::string> file_digests(const std::string& path, const Ignore& ignore) {
  std::map<std::string, std::string> out;
  const hid_t file = H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  if (file < 0) return out;
  {
    sfrc::Sha256 h;
    hash_attributes(h, file, ignore);
    out["@"] = h.hex();
  }
  struct Context {
    const Ignore* ignore;
    std::map<std::string, sfrc::Sha256> digests;
  } context{&ignore, {}};
  H5Ovisit(file, H5_INDEX_NAME, H5_ITER_INC,
           [](hid_t root, const char* name, const H5O_info_t* info, void* data) -> herr_t {
             auto* c = static_cast<Context*>(data);
             const std::string path = std::string("/") + name;
             if (path == "/.") return 0;
             for (const auto& g : c->ignore->groups)
               if (path == g || path.rfind(g + "/", 0) == 0) return 0;
             const std::string top = path.substr(0, path.find('/', 1));
             sfrc::Sha256& h = c->digests[top];
             h.update(path);
             const hid_t object = H5Oopen(root, name, H5P_DEFAULT);
             hash_attributes(h, object, *c->ignore);
             if (info->type == H5O_TYPE_DATASET) {
               const hid_t type = H5Dget_type(object), space = H5Dget_space(object);
               hash_values(h, type, space, [&](hid_t mem, void* out) { H5Dread(object, mem, H5S_ALL, H5S_ALL, H5P_DEFAULT, out); });
               H5Sclose(space);
               H5Tclose(type);
             }
             H5Oclose(object);
             return 0;
           },
           &context);
  H5Fclose(file);
  for (auto& [top, h] : context.digests) out[top] = h.hex();
  return out;
}

}  // namespace sfrc::test
