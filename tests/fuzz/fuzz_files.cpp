// Fuzzer of the HDF5 readers: each input is a recipe of structural mutations applied to a copy
// of one of the valid seed files (tests/fuzz/seeds/files, $SFRC_FUZZ_SEED_FILES): datasets
// deleted, refilled with other values (NaN, infinities, huge, negative, zero), recreated with
// another shape or type, attributes deleted or changed. The result goes through every reader
// (fibres, grid, effective, packing, specimen, calibration). Bad files must end in sfrc::Error;
// anything else is a finding. Byte-level corruption of HDF5's own format is HDF5's to fuzz.
#include <hdf5.h>
#include <unistd.h>

#include <algorithm>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fuzzer/FuzzedDataProvider.h>
#include <limits>
#include <string>
#include <vector>

#include "sfrc/core/error.hpp"
#include "sfrc/dem/model/build.hpp"
#include "sfrc/dem/model/phase_laws.hpp"
#include "sfrc/io/effective.hpp"
#include "sfrc/micro/fibres.hpp"
#include "sfrc/micro/voxelise.hpp"
#include "sfrc/pack/packing_file.hpp"

using namespace sfrc;

namespace {

std::vector<std::string>& seed_files() {
  static std::vector<std::string> files;
  return files;
}

struct Object {
  std::string path;
  bool dataset;
};

herr_t collect(hid_t, const char* name, const H5O_info_t* info, void* out) {
  if (info->type == H5O_TYPE_DATASET || info->type == H5O_TYPE_GROUP)
    static_cast<std::vector<Object>*>(out)->push_back({name, info->type == H5O_TYPE_DATASET});
  return 0;
}

double fuzzed_value(FuzzedDataProvider& in) {
  switch (in.ConsumeIntegralInRange(0, 7)) {
    case 0: return std::numeric_limits<double>::quiet_NaN();
    case 1: return std::numeric_limits<double>::infinity();
    case 2: return -std::numeric_limits<double>::infinity();
    case 3: return 0.0;
    case 4: return in.ConsumeBool() ? 1e308 : -1e308;
    case 5: return static_cast<double>(in.ConsumeIntegralInRange<std::int64_t>(-3, 1000000));
    default: return in.ConsumeFloatingPoint<double>();
  }
}

// The dataset at `path` replaced by one of `rank` dims (each 0-6) of doubles or integers.
void recreate(hid_t file, const std::string& path, FuzzedDataProvider& in) {
  H5Ldelete(file, path.c_str(), H5P_DEFAULT);
  const int rank = in.ConsumeIntegralInRange(0, 3);
  hsize_t dims[3] = {0, 0, 0};
  std::size_t count = 1;
  for (int k = 0; k < rank; ++k) {
    dims[k] = in.ConsumeIntegralInRange<hsize_t>(0, 6);
    count *= dims[k];
  }
  const hid_t space = rank == 0 ? H5Screate(H5S_SCALAR) : H5Screate_simple(rank, dims, nullptr);
  const bool integer = in.ConsumeBool();
  const hid_t type = integer ? H5T_NATIVE_INT64 : H5T_NATIVE_DOUBLE;
  const hid_t set = H5Dcreate2(file, path.c_str(), type, space, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
  if (set >= 0) {
    std::vector<double> values(count);
    std::vector<std::int64_t> ints(count);
    for (std::size_t k = 0; k < count; ++k) {
      values[k] = fuzzed_value(in);
      ints[k] = in.ConsumeIntegralInRange<std::int64_t>(-2, 1 << 20);
    }
    if (count) H5Dwrite(set, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, integer ? static_cast<const void*>(ints.data()) : values.data());
    H5Dclose(set);
  }
  H5Sclose(space);
}

// The dataset's values refilled (same shape and type, read as doubles).
void refill(hid_t file, const std::string& path, FuzzedDataProvider& in) {
  const hid_t set = H5Dopen2(file, path.c_str(), H5P_DEFAULT);
  if (set < 0) return;
  const hid_t space = H5Dget_space(set);
  const hssize_t count = H5Sget_simple_extent_npoints(space);
  const hid_t type = H5Dget_type(set);
  if (count > 0 && count < (1 << 22) && H5Tget_class(type) != H5T_STRING) {
    std::vector<double> values(static_cast<std::size_t>(count), 0.0);
    H5Dread(set, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, values.data());
    const int changes = in.ConsumeIntegralInRange(1, 8);
    for (int c = 0; c < changes; ++c)
      values[in.ConsumeIntegralInRange<std::size_t>(0, values.size() - 1)] = fuzzed_value(in);
    H5Dwrite(set, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, values.data());
  }
  H5Tclose(type);
  H5Sclose(space);
  H5Dclose(set);
}

// An attribute of the object deleted, or set to a number or a short string.
void change_attribute(hid_t file, const std::string& path, FuzzedDataProvider& in) {
  const hid_t object = H5Oopen(file, path.c_str(), H5P_DEFAULT);
  if (object < 0) return;
  H5O_info_t info;
  H5Oget_info(object, &info);
  std::string name;
  if (info.num_attrs > 0 && in.ConsumeBool()) {
    const hsize_t index = in.ConsumeIntegralInRange<hsize_t>(0, info.num_attrs - 1);
    char buffer[256] = {0};
    H5Aget_name_by_idx(object, ".", H5_INDEX_NAME, H5_ITER_INC, index, buffer, sizeof buffer, H5P_DEFAULT);
    name = buffer;
  } else {
    name = in.PickValueInArray({"kind", "units", "format_version", "count", "nu_mu", "degree_r", "r_min"});
  }
  if (H5Aexists(object, name.c_str()) > 0) H5Adelete(object, name.c_str());
  const int what = in.ConsumeIntegralInRange(0, 2);
  if (what == 1) {
    const double v = fuzzed_value(in);
    const hid_t space = H5Screate(H5S_SCALAR);
    const hid_t a = H5Acreate2(object, name.c_str(), H5T_NATIVE_DOUBLE, space, H5P_DEFAULT, H5P_DEFAULT);
    if (a >= 0) {
      H5Awrite(a, H5T_NATIVE_DOUBLE, &v);
      H5Aclose(a);
    }
    H5Sclose(space);
  } else if (what == 2) {
    const std::string v = in.ConsumeRandomLengthString(32);
    const hid_t type = H5Tcopy(H5T_C_S1);
    H5Tset_size(type, v.size() + 1);
    const hid_t space = H5Screate(H5S_SCALAR);
    const hid_t a = H5Acreate2(object, name.c_str(), type, space, H5P_DEFAULT, H5P_DEFAULT);
    if (a >= 0) {
      H5Awrite(a, type, v.c_str());
      H5Aclose(a);
    }
    H5Sclose(space);
    H5Tclose(type);
  }
  H5Oclose(object);
}

template <class Read>
void expect_only_sfrc_errors(Read read) {
  try {
    read();
  } catch (const Error&) {
  }
}

}  // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
  const char* dir = std::getenv("SFRC_FUZZ_SEED_FILES");
  if (!dir) {
    std::fprintf(stderr, "fuzz_files: set SFRC_FUZZ_SEED_FILES to the folder of seed files (tests/fuzz/seeds/files)\n");
    std::exit(2);
  }
  for (const auto& e : std::filesystem::directory_iterator(dir))
    if (e.path().extension() == ".h5") seed_files().push_back(e.path().string());
  std::sort(seed_files().begin(), seed_files().end());
  if (seed_files().empty()) {
    std::fprintf(stderr, "fuzz_files: no .h5 seed files in %s\n", dir);
    std::exit(2);
  }
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  FuzzedDataProvider in(data, size);
  const std::string& seed = seed_files()[in.ConsumeIntegralInRange<std::size_t>(0, seed_files().size() - 1)];
  static const std::string path = "fuzz_file." + std::to_string(::getpid()) + ".h5";
  std::filesystem::copy_file(seed, path, std::filesystem::copy_options::overwrite_existing);
  const hid_t file = H5Fopen(path.c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
  if (file < 0) return 0;
  std::vector<Object> objects;
  H5Ovisit(file, H5_INDEX_NAME, H5_ITER_INC, collect, &objects);
  const int mutations = in.ConsumeIntegralInRange(1, 6);
  for (int k = 0; k < mutations && !objects.empty(); ++k) {
    const Object& o = objects[in.ConsumeIntegralInRange<std::size_t>(0, objects.size() - 1)];
    switch (in.ConsumeIntegralInRange(0, 3)) {
      case 0:
        if (o.dataset) H5Ldelete(file, o.path.c_str(), H5P_DEFAULT);
        break;
      case 1:
        if (o.dataset) refill(file, o.path, in);
        break;
      case 2:
        if (o.dataset) recreate(file, o.path, in);
        break;
      default: change_attribute(file, o.path, in);
    }
    objects.clear();  // the objects as they are now (a deleted dataset gone, a recreated one back)
    H5Ovisit(file, H5_INDEX_NAME, H5_ITER_INC, collect, &objects);
  }
  H5Fclose(file);
  expect_only_sfrc_errors([] { micro::read_fibres(path); });
  expect_only_sfrc_errors([] { micro::read_grid(path); });
  expect_only_sfrc_errors([] { io::read_effective(path); });
  expect_only_sfrc_errors([] { pack::read_packing(path); });
  expect_only_sfrc_errors([] { dem::read_specimen(path); });
  expect_only_sfrc_errors([] { dem::read_calibration(path); });
  return 0;
}
