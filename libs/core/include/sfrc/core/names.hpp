#pragma once
// One table per enumeration between its values and their names in configurations and files, so
// that reading, writing and error messages cannot disagree: NameTable{{value, "name"}, ...}.
#include <array>
#include <cstddef>
#include <string>
#include <vector>

namespace sfrc {

template <class Enum>
struct Named {
  Enum value;
  const char* name;
};

template <class Enum, std::size_t N>
struct NameTable {
  std::array<Named<Enum>, N> entries;

  const char* name(Enum v) const {
    for (const auto& e : entries)
      if (e.value == v) return e.name;
    return "?";
  }
  // The value of a name that Config::choice has already checked against names().
  Enum value(const std::string& n) const {
    for (const auto& e : entries)
      if (n == e.name) return e.value;
    return entries[0].value;
  }
  std::vector<std::string> names() const {
    std::vector<std::string> out;
    for (const auto& e : entries) out.emplace_back(e.name);
    return out;
  }
};

template <class Enum, class... Rest>
NameTable(Named<Enum>, Rest...) -> NameTable<Enum, 1 + sizeof...(Rest)>;

}  // namespace sfrc
