#pragma once
// The scene keys: name, type, unit, default, valid range and meaning, each written once. One table
// drives loading, validation and the generated reference (docs/scene.md). A plain key is bound to
// the Scene member it sets, and its default is that member's initial value; the loader reads the
// other keys (lists, tables, keys whose default is another key's value) itself.
#include <cstdint>
#include <limits>
#include <string>
#include <utility>
#include <variant>
#include <vector>

#include "sim/scene.hpp"

namespace rheomap {

enum class KeyKind { Number, Integer, Boolean, String, Vector3, Pair, NumberList, StringList };

// Where a bound key's value goes: the Scene member, or (Request) Scene::requests[path].
struct Request {};
using KeyBinding = std::variant<std::monostate, Request, double& (*)(Scene&), int& (*)(Scene&), std::uint64_t& (*)(Scene&),
                                std::string& (*)(Scene&), Vec3& (*)(Scene&)>;

// A bound member, by its path of member pointers: key_field<&Scene::drive, &DriveSpec::amplitude_m>.
template <auto... Members>
auto& key_field(Scene& s) {
  return (s.*....*Members);
}

struct KeySpec {
  std::string path;  // dotted; "*" matches any table name, "[]" an array-of-tables entry
  KeyKind kind;
  std::string unit;
  std::string default_text;  // empty for a bound key: its member's initial value, as TOML
  double lo = -std::numeric_limits<double>::infinity();
  double hi = std::numeric_limits<double>::infinity();
  bool lo_open = false;  // true: value must be > lo, else >= lo
  bool hi_open = false;
  std::string doc;
  KeyBinding bind{};
  std::vector<std::string> choices;  // a string key's allowed values (empty: any)

  KeySpec(std::string path, KeyKind kind, std::string unit, std::string default_text, double lo, double hi, bool lo_open,
          bool hi_open, std::string doc, KeyBinding bind = {}, std::vector<std::string> choices = {})
      : path(std::move(path)),
        kind(kind),
        unit(std::move(unit)),
        default_text(std::move(default_text)),
        lo(lo),
        hi(hi),
        lo_open(lo_open),
        hi_open(hi_open),
        doc(std::move(doc)),
        bind(bind),
        choices(std::move(choices)) {}
};

// The keys that the layers above the simulation read from Scene::requests.
namespace request_keys {
inline constexpr const char* kAnalyze = "output.analyze";
inline constexpr const char* kFields = "output.fields";
inline constexpr const char* kSnapshot = "output.snapshot";
inline constexpr const char* kMovie = "output.movie";
inline constexpr const char* kColourBy = "output.color_by";
}  // namespace request_keys

const std::vector<KeySpec>& scene_keys();
const KeySpec* find_key_spec(const std::string& path);
std::string range_text(const KeySpec& k);
// The default as the reference prints it: the given text, or the bound member's initial value.
std::string default_text(const KeySpec& k);

}  // namespace rheomap
