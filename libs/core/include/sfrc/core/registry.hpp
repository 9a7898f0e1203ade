#pragma once
// Registries of named plugins (bond physics, scenes, solvers, Green operators): a YAML name
// resolves to a factory registered by the plugin's own file, in the spirit of LAMMPS's
// `BondStyle(name, Class)`. A plugin file registers itself with SFRC_REGISTER at static
// initialisation; the registry is a function-local static, so the order of files does not
// matter. Libraries holding plugins are linked whole (docs/architecture.md, "Registries").
#include <algorithm>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

namespace sfrc {

template <class Entry, class Tag = Entry>
class Registry {
 public:
  static Registry& instance() {
    static Registry registry;
    return registry;
  }
  // A second plugin of the same name is a programming error, reported at start-up.
  bool add(const std::string& name, Entry entry) {
    if (!entries_.emplace(name, std::move(entry)).second)
      throw std::logic_error("two plugins registered under the name '" + name + "'");
    return true;
  }
  const Entry* find(const std::string& name) const {
    const auto it = entries_.find(name);
    return it == entries_.end() ? nullptr : &it->second;
  }
  // The registered names in alphabetical order, joined for an error's "allowed" list.
  std::vector<std::string> names() const {
    std::vector<std::string> out;
    for (const auto& [name, entry] : entries_) out.push_back(name);
    return out;
  }
  std::string names_text() const {
    std::string out;
    for (const auto& [name, entry] : entries_) out += (out.empty() ? "" : ", ") + name;
    return out;
  }

 private:
  Registry() = default;
  std::map<std::string, Entry> entries_;
};

}  // namespace sfrc

#define SFRC_REGISTRY_CONCAT_(a, b) a##b
#define SFRC_REGISTRY_CONCAT(a, b) SFRC_REGISTRY_CONCAT_(a, b)
// SFRC_REGISTER(RegistryType, "name", entry): registers `entry` under "name" when the program starts.
#define SFRC_REGISTER(RegistryType, name, ...)                                                 \
  [[maybe_unused]] static const bool SFRC_REGISTRY_CONCAT(sfrc_registered_, __COUNTER__) = \
      RegistryType::instance().add(name, __VA_ARGS__)
