#pragma once
// The paper's three delamination specimens (sec. 4) for the tests of tests/post, read from
// data/reference/paper-delamination.yaml.
#include <stdexcept>
#include <string>

#include "sfrc/post/delamination.hpp"
#include "sfrc/post/reference.hpp"

namespace sfrc::post::paper {

inline const ReferenceTable& table() {
  static const ReferenceTable t = load_reference_table("paper-delamination");
  return t;
}
inline double ref(const std::string& row, const std::string& q) {
  const ReferenceValue* v = table().find(row, q);
  if (!v) throw std::runtime_error("paper-delamination.yaml lacks " + row + "." + q);
  return v->value;
}
inline DcbSpec paper_dcb() {
  DcbSpec s;
  s.length = ref("dcb", "length");
  s.width = ref("dcb", "width");
  s.thickness = ref("dcb", "thickness");
  s.crack_length = ref("dcb", "crack_length");
  s.E = ref("dcb", "E");
  s.G_Ic = ref("dcb", "G_Ic");
  return s;
}
inline ElsSpec paper_els() {
  ElsSpec s;
  s.free_length = ref("els", "free_length");
  s.width = ref("els", "width");
  s.thickness = ref("els", "thickness");
  s.crack_length = ref("els", "crack_length");
  s.E = ref("els", "E");
  s.G_IIc = ref("els", "G_IIc");
  return s;
}
inline MmbSpec paper_mmb() {
  MmbSpec s;
  s.half_span = ref("mmb", "half_span");
  s.lever_arm = ref("mmb", "lever_arm");
  s.width = ref("mmb", "width");
  s.thickness = ref("mmb", "thickness");
  s.crack_length = ref("mmb", "crack_length");
  s.E = ref("mmb", "E");
  s.G_Ic = ref("mmb", "G_Ic");
  s.G_IIc = ref("mmb", "G_IIc");
  s.power = ref("mmb", "power");
  return s;
}

}  // namespace sfrc::post::paper
