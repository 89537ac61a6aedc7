#include "sim/material.hpp"

namespace rheomap {

Material builtin_material(const std::string& name, bool* found) {
  *found = true;
  // Handbook values; Perspex (PMMA) is ~60x softer than steel, which sets the wall overlaps.
  if (name == "steel") return {"steel", 7800, 2.0e11, 0.3};
  if (name == "perspex") return {"perspex", 1190, 3.3e9, 0.35};
  if (name == "glass") return {"glass", 2500, 6.3e10, 0.23};
  if (name == "aluminium") return {"aluminium", 2700, 7.0e10, 0.33};
  *found = false;
  return {};
}

}  // namespace rheomap
