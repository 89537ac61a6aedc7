#pragma once
// The scene keys: name, type, unit, default, valid range and meaning. One table
// drives validation and the generated reference (docs/scene.md).
#include <limits>
#include <string>
#include <vector>

namespace rheomap {

enum class KeyKind { Number, Integer, Boolean, String, Vector3, Pair, NumberList, StringList };

struct KeySpec {
  std::string path;  // dotted; "*" matches any table name, "[]" an array-of-tables entry
  KeyKind kind;
  std::string unit;
  std::string default_text;
  double lo = -std::numeric_limits<double>::infinity();
  double hi = std::numeric_limits<double>::infinity();
  bool lo_open = false;  // true: value must be > lo, else >= lo
  bool hi_open = false;
  std::string doc;
};

const std::vector<KeySpec>& scene_keys();
const KeySpec* find_key_spec(const std::string& path);
std::string range_text(const KeySpec& k);

}  // namespace rheomap
