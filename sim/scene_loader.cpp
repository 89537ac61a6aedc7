// TOML -> Scene: overrides, unknown-key and type checks, ranges, cross-checks.
#include <algorithm>
#include <cmath>
#include <fstream>
#include <numbers>
#include <sstream>
#include <toml.hpp>

#include "scene.hpp"
#include "scene_schema.hpp"
#include "time_step.hpp"

namespace rheomap {
namespace {

class Loader {
 public:
  explicit Loader(std::string source) : source_(std::move(source)) {}

  [[noreturn]] void fail(const std::string& key, const std::string& problem) const {
    throw SceneError(source_ + ": " + key + ": " + problem);
  }

  // Every key present must be in the schema.
  void check_known(const toml::value& table, const std::string& prefix, const std::string& spec_prefix) {
    for (const auto& [name, v] : table.as_table()) {
      const std::string path = prefix.empty() ? name : prefix + "." + name;
      std::string spec_path = spec_prefix.empty() ? name : spec_prefix + "." + name;
      if (spec_prefix == "materials") spec_path = "materials.*";
      if (v.is_table()) {
        check_known(v, path, spec_path);
      } else if (spec_path == "particles.explicit") {
        if (!v.is_array()) fail(path, "expected an array of tables [[particles.explicit]]");
        std::size_t i = 0;
        for (const auto& e : v.as_array()) {
          if (!e.is_table()) fail(path, "expected an array of tables [[particles.explicit]]");
          check_known(e, path + "[" + std::to_string(i++) + "]", "particles.explicit[]");
        }
      } else if (!find_key_spec(spec_path)) {
        fail(path, "unknown key (see docs/scene.md for the keys)");
      }
    }
  }

  static const toml::value* lookup(const toml::value& root, const std::string& path) {
    const toml::value* v = &root;
    std::size_t start = 0;
    while (start <= path.size()) {
      const std::size_t dot = path.find('.', start);
      const std::string part = path.substr(start, dot == std::string::npos ? std::string::npos : dot - start);
      if (!v->is_table()) return nullptr;
      const auto& t = v->as_table();
      const auto it = t.find(part);
      if (it == t.end()) return nullptr;
      v = &it->second;
      if (dot == std::string::npos) break;
      start = dot + 1;
    }
    return v;
  }

  double as_number(const toml::value& v, const std::string& key) const {
    if (v.is_floating()) return v.as_floating();
    if (v.is_integer()) return static_cast<double>(v.as_integer());
    fail(key, "expected a number, got " + type_name(v));
  }

  void check_range(double x, const KeySpec& k, const std::string& key) const {
    const bool ok = std::isfinite(x) && (k.lo_open ? x > k.lo : x >= k.lo) &&
                    (k.hi_open ? x < k.hi : x <= k.hi);
    if (!ok) {
      std::ostringstream s;
      s << "value " << x << " is out of range (valid: " << range_text(k) << ")";
      fail(key, s.str());
    }
  }

  static std::string type_name(const toml::value& v) {
    std::ostringstream s;
    s << v.type();
    return s.str();
  }

  // Values are read with the spec of `spec_path` from node `v` (named `key` in messages).
  double number(const toml::value* v, const std::string& key, const std::string& spec_path, double dflt) const {
    if (!v) return dflt;
    const double x = as_number(*v, key);
    check_range(x, *find_key_spec(spec_path), key);
    return x;
  }
  long long integer(const toml::value* v, const std::string& key, const std::string& spec_path, long long dflt) const {
    if (!v) return dflt;
    if (!v->is_integer()) fail(key, "expected an integer, got " + type_name(*v));
    const long long x = v->as_integer();
    check_range(static_cast<double>(x), *find_key_spec(spec_path), key);
    return x;
  }
  bool boolean(const toml::value* v, const std::string& key, bool dflt) const {
    if (!v) return dflt;
    if (!v->is_boolean()) fail(key, "expected true or false, got " + type_name(*v));
    return v->as_boolean();
  }
  std::string string(const toml::value* v, const std::string& key, std::string dflt) const {
    if (!v) return dflt;
    if (!v->is_string()) fail(key, "expected a string, got " + type_name(*v));
    return v->as_string().str;
  }
  std::vector<double> list(const toml::value* v, const std::string& key, const std::string& spec_path,
                           std::size_t expected) const {
    if (!v->is_array()) fail(key, "expected an array of numbers, got " + type_name(*v));
    std::vector<double> out;
    for (const auto& e : v->as_array()) {
      const double x = as_number(e, key);
      check_range(x, *find_key_spec(spec_path), key);
      out.push_back(x);
    }
    if (expected && out.size() != expected)
      fail(key, "expected " + std::to_string(expected) + " numbers, got " + std::to_string(out.size()));
    if (out.empty()) fail(key, "the list is empty");
    return out;
  }
  Vec3 vec3(const toml::value* v, const std::string& key, const std::string& spec_path, Vec3 dflt) const {
    if (!v) return dflt;
    const auto l = list(v, key, spec_path, 3);
    return {l[0], l[1], l[2]};
  }

 private:
  std::string source_;
};

// `key[i]=v` sets one element of an array key (container.size_m[1]=0.004: a sweep over the gap);
// the array is the file's, or the key's documented default.
void set_element(toml::table& table, const std::string& part, std::size_t bracket, const std::string& path,
                 const toml::value& value, const Loader& L) {
  const std::string name = part.substr(0, bracket);
  std::size_t used = 0;
  long index = -1;
  try {
    index = std::stol(part.substr(bracket + 1), &used);
  } catch (const std::exception&) {
  }
  if (index < 0 || part.size() != bracket + 1 + used + 1 || part.back() != ']')
    L.fail("--set " + path, "expected key[index] with a whole index >= 0");
  const std::string array_path = path.substr(0, path.size() - (part.size() - bracket));
  if (!table.count(name)) {
    const KeySpec* spec = find_key_spec(array_path);
    if (!spec || spec->default_text.empty() || spec->default_text.front() != '[')
      L.fail("--set " + path, "no such array key (see docs/scene.md)");
    std::istringstream in("v = " + spec->default_text);
    table[name] = toml::parse(in, "default").as_table().at("v");
  }
  auto& target = table[name];
  if (!target.is_array()) L.fail("--set " + path, "not an array");
  if (static_cast<std::size_t>(index) >= target.as_array().size())
    L.fail("--set " + path, "index " + std::to_string(index) + " is past the end (" +
                                std::to_string(target.as_array().size()) + " elements)");
  target.as_array()[static_cast<std::size_t>(index)] = value;
}

void apply_override(toml::value& root, const std::string& assignment, const Loader& L) {
  const auto eq = assignment.find('=');
  if (eq == std::string::npos || eq == 0)
    L.fail("--set " + assignment, "expected section.key=value");
  const std::string path = assignment.substr(0, eq);
  const std::string text = assignment.substr(eq + 1);
  toml::value value;
  try {
    std::istringstream in("v = " + text);
    value = toml::parse(in, "--set").as_table().at("v");
  } catch (const std::exception&) {
    value = toml::value(text);  // a bare word is a string: --set particles.material=glass
  }
  toml::value* node = &root;
  std::size_t start = 0;
  while (true) {
    const std::size_t dot = path.find('.', start);
    const std::string part = path.substr(start, dot == std::string::npos ? std::string::npos : dot - start);
    if (part.empty()) L.fail("--set " + path, "empty key segment");
    if (!node->is_table()) L.fail("--set " + path, "a parent of this key is not a table");
    auto& table = node->as_table();
    if (dot == std::string::npos) {
      const auto bracket = part.find('[');
      if (bracket == std::string::npos) {
        table[part] = value;
        return;
      }
      set_element(table, part, bracket, path, value, L);
      return;
    }
    if (!table.count(part)) table[part] = toml::table{};
    node = &table[part];
    start = dot + 1;
  }
}

Scene build_scene(const toml::value& root, const std::string& source) {
  Loader L(source);
  L.check_known(root, "", "");
  auto at = [&](const std::string& p) { return Loader::lookup(root, p); };
  auto num = [&](const std::string& p, double d) { return L.number(at(p), p, p, d); };
  auto integer = [&](const std::string& p, long long d) { return L.integer(at(p), p, p, d); };
  Scene s;
  s.source = source;
  s.size_m = L.vec3(at("container.size_m"), "container.size_m", "container.size_m", s.size_m);
  s.wall_material = L.string(at("container.wall_material"), "container.wall_material", s.wall_material);
  s.amplitude_m = num("drive.amplitude_m", s.amplitude_m);
  s.frequency_hz = num("drive.frequency_hz", s.frequency_hz);
  s.cycles = static_cast<int>(integer("drive.cycles", s.cycles));
  s.record_cycles = static_cast<int>(integer("drive.record_cycles", s.record_cycles));
  if (s.record_cycles > s.cycles)
    L.fail("drive.record_cycles", "more recorded cycles (" + std::to_string(s.record_cycles) +
                                      ") than simulated ones (drive.cycles = " + std::to_string(s.cycles) + ")");

  s.fill = L.string(at("particles.fill"), "particles.fill", s.fill);
  if (s.fill != "random" && s.fill != "explicit")
    L.fail("particles.fill", "expected \"random\" or \"explicit\", got \"" + s.fill + "\"");
  s.count = static_cast<int>(integer("particles.count", s.count));
  s.diameter_m = num("particles.diameter_m", s.diameter_m);
  if (const auto* v = at("particles.diameter_range_m")) {
    const auto r = L.list(v, "particles.diameter_range_m", "particles.diameter_range_m", 2);
    if (r[0] > r[1]) L.fail("particles.diameter_range_m", "lo must not exceed hi");
    s.diameter_lo_m = r[0];
    s.diameter_hi_m = r[1];
  }
  if (const auto* v = at("particles.diameter_list_m")) {
    if (s.diameter_hi_m > 0) L.fail("particles.diameter_list_m", "give diameter_range_m or diameter_list_m, not both");
    s.diameter_list_m = L.list(v, "particles.diameter_list_m", "particles.diameter_list_m", 0);
  }
  s.particle_material = L.string(at("particles.material"), "particles.material", s.particle_material);
  s.seed = static_cast<std::uint64_t>(integer("particles.seed", static_cast<long long>(s.seed)));
  s.settle_energy_ratio = num("particles.settle_energy_ratio", s.settle_energy_ratio);
  s.settle_max_s = num("particles.settle_max_s", s.settle_max_s);

  if (const auto* ex = at("particles.explicit")) {
    if (s.fill != "explicit") L.fail("particles.explicit", "given, but particles.fill is not \"explicit\"");
    std::size_t i = 0;
    for (const auto& e : ex->as_array()) {
      const std::string key = "particles.explicit[" + std::to_string(i++) + "]";
      const std::string spec = "particles.explicit[]";
      auto field = [&](const char* name) { return Loader::lookup(e, name); };
      ExplicitParticle p;
      if (!field("position_m")) L.fail(key + ".position_m", "required key missing");
      p.position_m = L.vec3(field("position_m"), key + ".position_m", spec + ".position_m", {});
      p.velocity_m_s = L.vec3(field("velocity_m_s"), key + ".velocity_m_s", spec + ".velocity_m_s", {});
      p.angular_velocity_rad_s = L.vec3(field("angular_velocity_rad_s"), key + ".angular_velocity_rad_s",
                                        spec + ".angular_velocity_rad_s", {});
      p.diameter_m = L.number(field("diameter_m"), key + ".diameter_m", spec + ".diameter_m", s.diameter_m);
      s.explicit_particles.push_back(p);
    }
  }
  if (s.fill == "explicit") {
    if (s.explicit_particles.empty()) L.fail("particles.explicit", "fill is \"explicit\" but no [[particles.explicit]] is given");
    if (at("particles.count") && s.count != static_cast<int>(s.explicit_particles.size()))
      L.fail("particles.count", "is " + std::to_string(s.count) + " but " +
                                    std::to_string(s.explicit_particles.size()) + " explicit spheres are listed");
    s.count = static_cast<int>(s.explicit_particles.size());
  }

  // Materials: built-ins, then [materials.NAME] tables (completing or replacing them).
  for (const char* name : {"steel", "perspex", "glass", "aluminium"}) {
    bool found = false;
    s.materials[name] = builtin_material(name, &found);
  }
  if (const auto* mats = at("materials")) {
    if (!mats->is_table()) L.fail("materials", "expected tables [materials.NAME]");
    for (const auto& [name, m] : mats->as_table()) {
      if (!m.is_table()) L.fail("materials." + name, "expected a table");
      Material mat = s.materials.count(name) ? s.materials[name] : Material{name, 0, 0, 0};
      const bool builtin = s.materials.count(name) > 0;
      const std::string pre = "materials." + name + ".";
      for (const char* field : {"density_kg_m3", "youngs_modulus_pa", "poisson"}) {
        const auto* v = Loader::lookup(m, field);
        if (!v && !builtin) L.fail(pre + field, "required for a material that is not built in");
      }
      mat.density_kg_m3 = L.number(Loader::lookup(m, "density_kg_m3"), pre + "density_kg_m3",
                                   "materials.*.density_kg_m3", mat.density_kg_m3);
      mat.youngs_modulus_pa = L.number(Loader::lookup(m, "youngs_modulus_pa"), pre + "youngs_modulus_pa",
                                       "materials.*.youngs_modulus_pa", mat.youngs_modulus_pa);
      mat.poisson = L.number(Loader::lookup(m, "poisson"), pre + "poisson", "materials.*.poisson", mat.poisson);
      s.materials[name] = mat;
    }
  }
  auto known = [&](const std::string& key, const std::string& name) {
    if (!s.materials.count(name)) {
      std::string list;
      for (const auto& [n, m] : s.materials) list += (list.empty() ? "" : ", ") + n;
      L.fail(key, "unknown material \"" + name + "\" (known: " + list + ")");
    }
  };
  known("container.wall_material", s.wall_material);
  known("particles.material", s.particle_material);

  s.pair.restitution = num("contact.restitution", s.pair.restitution);
  s.pair.friction = num("contact.friction", s.pair.friction);
  s.pair.rolling_friction = num("contact.rolling_friction", s.pair.rolling_friction);
  s.wall.restitution = num("contact.wall.restitution", s.pair.restitution);
  s.wall.friction = num("contact.wall.friction", s.pair.friction);
  s.wall.rolling_friction = num("contact.wall.rolling_friction", s.pair.rolling_friction);

  s.gravity_m_s2 = L.vec3(at("gravity.g_m_s2"), "gravity.g_m_s2", "gravity.g_m_s2", s.gravity_m_s2);
  s.stiffness_scale = num("numerics.stiffness_scale", s.stiffness_scale);
  s.overlap_target_over_d = num("numerics.overlap_target_over_d", s.overlap_target_over_d);
  s.max_overlap_over_d = num("numerics.max_overlap_over_d", s.max_overlap_over_d);
  s.rayleigh_fraction = num("numerics.rayleigh_fraction", s.rayleigh_fraction);
  s.contact_time_fraction = num("numerics.contact_time_fraction", s.contact_time_fraction);
  s.step_scale = num("numerics.step_scale", s.step_scale);
  s.dt_s = num("numerics.dt_s", s.dt_s);
  s.skin_over_d = num("numerics.skin_over_d", s.skin_over_d);
  s.max_energy_residual = num("numerics.max_energy_residual", s.max_energy_residual);
  s.frames_per_cycle = static_cast<int>(integer("output.frames_per_cycle", s.frames_per_cycle));
  s.energy_samples_per_cycle = static_cast<int>(integer("output.energy_samples_per_cycle", s.energy_samples_per_cycle));
  s.analyze = L.boolean(at("output.analyze"), "output.analyze", s.analyze);
  if (const auto* v = at("output.fields")) {
    if (!v->is_array()) L.fail("output.fields", "expected a list of field names");
    for (const auto& e : v->as_array()) {
      if (!e.is_string()) L.fail("output.fields", "expected a list of field names (strings)");
      s.fields.push_back(e.as_string().str);
    }
  }
  s.snapshot = L.boolean(at("output.snapshot"), "output.snapshot", s.snapshot);
  s.movie = L.boolean(at("output.movie"), "output.movie", s.movie);
  s.color_by = L.string(at("output.color_by"), "output.color_by", s.color_by);
  if (s.color_by != "speed" && s.color_by != "vz" && s.color_by != "height" && s.color_by != "spin" && s.color_by != "none")
    L.fail("output.color_by", "expected speed, vz, height, spin or none, got \"" + s.color_by + "\"");

  // Geometry cross-checks.
  const double dmax = s.max_diameter_m();
  const double box_min = std::min({s.size_m.x, s.size_m.y, s.size_m.z});
  if (dmax >= box_min)
    L.fail("container.size_m", "the box (smallest side " + std::to_string(box_min) +
                                   " m) is not wider than the largest sphere (" + std::to_string(dmax) + " m)");
  double particle_volume = 0;
  if (s.fill == "explicit") {
    for (const auto& p : s.explicit_particles) particle_volume += std::numbers::pi / 6 * std::pow(p.diameter_m, 3);
  } else {
    const double dm = s.diameter_hi_m > 0 ? 0.5 * (s.diameter_lo_m + s.diameter_hi_m) : s.mean_diameter_m();
    particle_volume = s.count * std::numbers::pi / 6 * dm * dm * dm;
  }
  const double box_volume = s.size_m.x * s.size_m.y * s.size_m.z;
  if (particle_volume > 0.6 * box_volume) {
    std::ostringstream m;
    m << "more particles than fit in the box: their volume is " << particle_volume / box_volume
      << " of the box's, above the 0.6 that a packing can reach";
    L.fail("particles.count", m.str());
  }
  for (std::size_t i = 0; i < s.explicit_particles.size(); ++i) {
    const auto& p = s.explicit_particles[i];
    const double r = p.diameter_m / 2;
    const Vec3 c = p.position_m;
    if (c.x < r || c.y < r || c.z < r || c.x > s.size_m.x - r || c.y > s.size_m.y - r || c.z > s.size_m.z - r)
      L.fail("particles.explicit[" + std::to_string(i) + "].position_m", "the sphere is not inside the box");
  }
  s.stiffness_automatic = s.stiffness_scale == 0;
  if (s.stiffness_automatic && s.overlap_target_over_d >= s.max_overlap_over_d)
    L.fail("numerics.overlap_target_over_d", "the automatic stiffness's overlap target must be below the overlap at "
                                             "which a run stops (numerics.max_overlap_over_d = " +
                                                 std::to_string(s.max_overlap_over_d) + ")");
  if (s.stiffness_automatic) {
    s.stiffness_scale = automatic_stiffness_scale(s, drive_impact_speed_m_s(s));
    s.fill_stiffness_scale = automatic_stiffness_scale(s, settling_impact_speed_m_s(s));
  } else {
    s.fill_stiffness_scale = s.stiffness_scale;
  }
  std::ostringstream text;
  text << root;
  s.text = text.str();
  return s;
}

}  // namespace

namespace {
struct DiameterRange {
  double lo, hi, mean;
};
// The spheres' diameters as the scene defines them: explicit list, uniform range, cycled list, or one.
DiameterRange diameter_range(const Scene& s) {
  std::vector<double> d;
  if (!s.explicit_particles.empty())
    for (const auto& p : s.explicit_particles) d.push_back(p.diameter_m);
  else if (s.diameter_hi_m > 0)
    return {s.diameter_lo_m, s.diameter_hi_m, 0.5 * (s.diameter_lo_m + s.diameter_hi_m)};
  else if (!s.diameter_list_m.empty())
    d = s.diameter_list_m;
  else
    return {s.diameter_m, s.diameter_m, s.diameter_m};
  double sum = 0;
  for (double x : d) sum += x;
  return {*std::min_element(d.begin(), d.end()), *std::max_element(d.begin(), d.end()), sum / d.size()};
}
}  // namespace

double Scene::max_diameter_m() const { return diameter_range(*this).hi; }
double Scene::min_diameter_m() const { return diameter_range(*this).lo; }
double Scene::mean_diameter_m() const { return diameter_range(*this).mean; }

Scene load_scene_text(const std::string& toml_text, const std::string& source_name,
                      const std::vector<std::string>& overrides) {
  toml::value root;
  try {
    std::istringstream in(toml_text);
    root = toml::parse(in, source_name);
  } catch (const toml::exception& e) {
    throw SceneError(source_name + ": not valid TOML:\n" + e.what());
  }
  Loader L(source_name);
  for (const auto& o : overrides) apply_override(root, o, L);
  Scene s = build_scene(root, source_name);
  s.file_text = toml_text;
  s.overrides = overrides;
  return s;
}

Scene load_scene_file(const std::string& path, const std::vector<std::string>& overrides) {
  std::ifstream in(path);
  if (!in) throw SceneError(path + ": cannot open the scene file");
  std::stringstream buf;
  buf << in.rdbuf();
  return load_scene_text(buf.str(), path, overrides);
}

}  // namespace rheomap
