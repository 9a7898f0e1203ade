#include "sfrc/core/materials.hpp"

#include "sfrc/core/error.hpp"
#include "sfrc/core/paths.hpp"

namespace sfrc {
namespace {

// The moduli of solids lie between ~1e3 Pa (gels) and 1.2e12 Pa (diamond); the range is wider,
// for the extreme contrasts of studies (pores, rigid inclusions), and narrow enough that the
// stiffness tensors and their inverses stay finite in double precision (1e308 made a singular one).
Range modulus_range() { return Range::open(1e-3, 1e18); }
Material read_block(const Config& c) {
  Material m;
  m.name = c.string("name", "");
  m.source = c.string("source", "");
  m.elastic.E = c.quantity("E", dim::pressure, modulus_range());
  m.elastic.nu = c.number("nu", Range::open(-1.0, 0.5));
  m.density = c.has("density") ? c.quantity("density", dim::density, Range::positive()) : 0.0;
  return m;
}
}  // namespace

Material load_material_file(const std::string& name_or_path, const std::string& base_dir) {
  const std::string path = find_data_file(name_or_path, "materials", base_dir);
  if (path.empty()) {
    std::string where;
    for (const auto& d : data_directories()) where += (where.empty() ? "" : ", ") + d + "/materials";
    throw Error(ErrorContext{"", "material", name_or_path, "a material file name or path (searched " + where + ")"},
                "no such material");
  }
  const Config c = Config::from_file(path);
  Material m = read_block(c);
  // Material files may carry blocks for other layers (e.g. DEM parameters).
  for (const auto& k : c.keys()) c.mark_used(k);
  if (m.name.empty()) m.name = name_or_path;
  return m;
}

Material read_material(const Config& config, const std::string& key) {
  if (!config.has(key)) config.fail(key, "missing material: give {E: ..., nu: ...} or a material file name");
  if (config.is_map(key)) {
    const Config block = config.section(key);
    if (block.has("file")) {
      Material m = load_material_file(block.string("file"), parent_directory(config.source()));
      if (block.has("E")) m.elastic.E = block.quantity("E", dim::pressure, modulus_range());
      if (block.has("nu")) m.elastic.nu = block.number("nu", Range::open(-1.0, 0.5));
      return m;
    }
    Material m = read_block(block);
    if (m.name.empty()) m.name = key;
    return m;
  }
  const std::string name = config.string(key);
  try {
    return load_material_file(name, parent_directory(config.source()));
  } catch (const Error& e) {
    if (e.context().file.empty()) config.fail(key, e.problem(), e.context().allowed);
    throw;
  }
}

}  // namespace sfrc
