// TOML -> Scene: overrides, unknown-key and type checks, ranges, cross-checks.
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <numbers>
#include <sstream>
#include <toml.hpp>

#include "sim/scene.hpp"
#include "sim/toml_text.hpp"
#include "sim/scene_schema.hpp"
#include "sim/time_step.hpp"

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
    const bool ok = std::isfinite(x) && (k.lo_open ? x > k.lo : x >= k.lo) && (k.hi_open ? x < k.hi : x <= k.hi);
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
    const std::string dflt = spec ? default_text(*spec) : "";
    if (dflt.empty() || dflt.front() != '[') L.fail("--set " + path, "no such array key (see docs/scene.md)");
    std::istringstream in("v = " + dflt);
    table[name] = toml::parse(in, "default").as_table().at("v");
  }
  auto& target = table[name];
  if (!target.is_array()) L.fail("--set " + path, "not an array");
  if (static_cast<std::size_t>(index) >= target.as_array().size())
    L.fail("--set " + path,
           "index " + std::to_string(index) + " is past the end (" + std::to_string(target.as_array().size()) + " elements)");
  target.as_array()[static_cast<std::size_t>(index)] = value;
}

void apply_override(toml::value& root, const std::string& assignment, const Loader& L) {
  const auto eq = assignment.find('=');
  if (eq == std::string::npos || eq == 0) L.fail("--set " + assignment, "expected section.key=value");
  const std::string path = assignment.substr(0, eq);
  const std::string text = assignment.substr(eq + 1);
  if (const long at = first_invalid_utf8(assignment); at >= 0) L.fail("--set " + path, "not UTF-8 text");
  toml::value value;
  try {
    value = parse_toml_text("v = " + text, "--set").as_table().at("v");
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

// The bound keys (scene_schema.hpp), in the schema's order: each read with its checks into its member.
void read_bound_keys(const toml::value& root, const Loader& L, Scene& s) {
  for (const KeySpec& k : scene_keys()) {
    const toml::value* v = Loader::lookup(root, k.path);
    const std::string& key = k.path;
    auto word = [&](const std::string& w) {
      if (k.choices.empty() || std::find(k.choices.begin(), k.choices.end(), w) != k.choices.end()) return w;
      std::string list;
      for (const auto& c : k.choices) list += (list.empty() ? "" : ", ") + c;
      L.fail(key, "expected one of " + list + ", got \"" + w + "\"");
    };
    struct Read {
      const toml::value* v;
      const KeySpec& k;
      const Loader& L;
      Scene& s;
      const std::function<std::string(const std::string&)>& word;
      void operator()(std::monostate) const {}
      void operator()(double& (*f)(Scene&)) const { f(s) = L.number(v, k.path, k.path, f(s)); }
      void operator()(int& (*f)(Scene&)) const { f(s) = static_cast<int>(L.integer(v, k.path, k.path, f(s))); }
      void operator()(std::uint64_t& (*f)(Scene&)) const {
        f(s) = static_cast<std::uint64_t>(L.integer(v, k.path, k.path, static_cast<long long>(f(s))));
      }
      void operator()(std::string& (*f)(Scene&)) const { f(s) = word(L.string(v, k.path, f(s))); }
      void operator()(Vec3& (*f)(Scene&)) const { f(s) = L.vec3(v, k.path, k.path, f(s)); }
      // A request keeps its value, typed, for the layer that reads it; absent, the documented default.
      void operator()(Request) const {
        toml::value given;
        if (v) {
          given = *v;
        } else {
          std::istringstream in("v = " + k.default_text);
          given = toml::parse(in, "default").as_table().at("v");
        }
        switch (k.kind) {
          case KeyKind::Boolean: s.requests[k.path] = L.boolean(&given, k.path, false); break;
          case KeyKind::String: s.requests[k.path] = word(L.string(&given, k.path, "")); break;
          case KeyKind::StringList: {
            if (!given.is_array()) L.fail(k.path, "expected a list of strings");
            std::vector<std::string> list;
            for (const auto& e : given.as_array()) {
              if (!e.is_string()) L.fail(k.path, "expected a list of strings");
              list.push_back(e.as_string().str);
            }
            s.requests[k.path] = list;
            break;
          }
          default: L.fail(k.path, "a request must be a boolean, a string or a list of strings");
        }
      }
    };
    const std::function<std::string(const std::string&)> check_word = word;
    std::visit(Read{v, k, L, s, check_word}, k.bind);
  }
}

// The particle keys the schema does not bind: diameter ranges and lists, the explicit spheres.
void read_particles(const toml::value& root, const Loader& L, Scene& s) {
  auto at = [&](const std::string& p) { return Loader::lookup(root, p); };
  ParticleSpec& ps = s.particles;
  if (const auto* v = at("particles.diameter_range_m")) {
    const auto r = L.list(v, "particles.diameter_range_m", "particles.diameter_range_m", 2);
    if (r[0] > r[1]) L.fail("particles.diameter_range_m", "lo must not exceed hi");
    ps.diameter_lo_m = r[0];
    ps.diameter_hi_m = r[1];
  }
  if (const auto* v = at("particles.diameter_list_m")) {
    if (ps.diameter_hi_m > 0) L.fail("particles.diameter_list_m", "give diameter_range_m or diameter_list_m, not both");
    ps.diameter_list_m = L.list(v, "particles.diameter_list_m", "particles.diameter_list_m", 0);
  }
  if (const auto* ex = at("particles.explicit")) {
    if (ps.fill != "explicit") L.fail("particles.explicit", "given, but particles.fill is not \"explicit\"");
    std::size_t i = 0;
    for (const auto& e : ex->as_array()) {
      const std::string key = "particles.explicit[" + std::to_string(i++) + "]";
      const std::string spec = "particles.explicit[]";
      auto field = [&](const char* name) { return Loader::lookup(e, name); };
      ExplicitParticle p;
      if (!field("position_m")) L.fail(key + ".position_m", "required key missing");
      p.position_m = L.vec3(field("position_m"), key + ".position_m", spec + ".position_m", {});
      p.velocity_m_s = L.vec3(field("velocity_m_s"), key + ".velocity_m_s", spec + ".velocity_m_s", {});
      p.angular_velocity_rad_s =
          L.vec3(field("angular_velocity_rad_s"), key + ".angular_velocity_rad_s", spec + ".angular_velocity_rad_s", {});
      p.diameter_m = L.number(field("diameter_m"), key + ".diameter_m", spec + ".diameter_m", ps.diameter_m);
      ps.explicit_particles.push_back(p);
    }
  }
  if (ps.fill == "explicit") {
    if (ps.explicit_particles.empty())
      L.fail("particles.explicit", "fill is \"explicit\" but no [[particles.explicit]] is given");
    if (at("particles.count") && ps.count != static_cast<int>(ps.explicit_particles.size()))
      L.fail("particles.count", "is " + std::to_string(ps.count) + " but " + std::to_string(ps.explicit_particles.size()) +
                                    " explicit spheres are listed");
    ps.count = static_cast<int>(ps.explicit_particles.size());
  }
}

// Materials: built-ins, then [materials.NAME] tables (completing or replacing them); the named ones must exist.
void read_materials(const toml::value& root, const Loader& L, Scene& s) {
  auto at = [&](const std::string& p) { return Loader::lookup(root, p); };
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
      mat.density_kg_m3 =
          L.number(Loader::lookup(m, "density_kg_m3"), pre + "density_kg_m3", "materials.*.density_kg_m3", mat.density_kg_m3);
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
  known("container.wall_material", s.container.wall_material);
  known("particles.material", s.particles.material);
}

// The box holds the spheres: wider than the largest, room for their volume, explicit ones inside.
void check_geometry(const Loader& L, const Scene& s) {
  const double dmax = s.particles.max_diameter_m();
  const double box_min = std::min({s.container.size_m.x, s.container.size_m.y, s.container.size_m.z});
  if (dmax >= box_min)
    L.fail("container.size_m", "the box (smallest side " + std::to_string(box_min) +
                                   " m) is not wider than the largest sphere (" + std::to_string(dmax) + " m)");
  double particle_volume = 0;
  if (s.particles.fill == "explicit") {
    for (const auto& p : s.particles.explicit_particles) particle_volume += std::numbers::pi / 6 * std::pow(p.diameter_m, 3);
  } else {
    const double dm = s.particles.diameter_hi_m > 0 ? 0.5 * (s.particles.diameter_lo_m + s.particles.diameter_hi_m)
                                                    : s.particles.mean_diameter_m();
    particle_volume = s.particles.count * std::numbers::pi / 6 * dm * dm * dm;
  }
  const double box_volume = s.container.size_m.x * s.container.size_m.y * s.container.size_m.z;
  if (particle_volume > 0.6 * box_volume) {
    std::ostringstream m;
    m << "more particles than fit in the box: their volume is " << particle_volume / box_volume
      << " of the box's, above the 0.6 that a packing can reach";
    L.fail("particles.count", m.str());
  }
  for (std::size_t i = 0; i < s.particles.explicit_particles.size(); ++i) {
    const auto& p = s.particles.explicit_particles[i];
    const double r = p.diameter_m / 2;
    const Vec3 c = p.position_m;
    if (c.x < r || c.y < r || c.z < r || c.x > s.container.size_m.x - r || c.y > s.container.size_m.y - r ||
        c.z > s.container.size_m.z - r)
      L.fail("particles.explicit[" + std::to_string(i) + "].position_m", "the sphere is not inside the box");
  }
}

// A host drives the box instead of a prescribed motion: one or the other, its excitation whole. Its
// design amplitude (drive.amplitude_m: what the step and the stiffness are chosen for) is the larger
// steady amplitude at f of the empty host and of the host with the bed as a rigid added mass.
void check_host(const toml::value& root, const Loader& L, Scene& s) {
  HostSpec& h = s.host;
  if (!h.present()) {
    for (const char* key : {"host.natural_frequency_hz", "host.damping_ratio", "host.excitation", "host.force_amplitude_N",
                            "host.base_amplitude_m"})
      if (Loader::lookup(root, key)) L.fail(key, "given without a host (host.mass_kg > 0)");
    if (s.particles.count == 0 && s.particles.fill != "explicit")
      L.fail("particles.count", "no spheres: 0 is only for a host's empty box (host.mass_kg > 0)");
    return;
  }
  if (!(h.natural_frequency_hz > 0)) L.fail("host.natural_frequency_hz", "required with a host (host.mass_kg > 0), > 0");
  if (s.recording.energy_samples_per_cycle < 8)  // the per-cycle fit of the host's motion needs them
    L.fail("output.energy_samples_per_cycle", "at least 8 with a host (host.mass_kg > 0): each cycle's motion is fitted from them");
  const char* used = h.base() ? "host.base_amplitude_m" : "host.force_amplitude_N";
  const char* other = h.base() ? "host.force_amplitude_N" : "host.base_amplitude_m";
  if (!((h.base() ? h.base_amplitude_m : h.force_amplitude_N) > 0))
    L.fail(used, std::string("required with host.excitation = \"") + h.excitation + "\", > 0");
  if (Loader::lookup(root, other)) L.fail(other, std::string("given with host.excitation = \"") + h.excitation + "\"");
  if (Loader::lookup(root, "drive.amplitude_m"))
    L.fail("drive.amplitude_m",
           "a scene with a host (host.mass_kg > 0) is driven through it: the box's motion follows from host.excitation, "
           "not from a prescribed amplitude");
  if (std::abs(s.gravity_m_s2.x) + std::abs(s.gravity_m_s2.y) > 0)
    L.fail("gravity.g_m_s2", "a host moves the box along z: gravity must be along z too");
  // The bed's mass as designed (the run weighs its actual spheres).
  double bed_kg = 0;
  const double rho = s.material(s.particles.material).density_kg_m3;
  if (s.particles.fill == "explicit")
    for (const auto& p : s.particles.explicit_particles) bed_kg += rho * std::numbers::pi / 6 * std::pow(p.diameter_m, 3);
  else
    bed_kg = s.particles.count * rho * std::numbers::pi / 6 * std::pow(s.particles.mean_diameter_m(), 3);
  s.drive.amplitude_m = std::max(steady_response(h, h.mass_kg, s.drive.frequency_hz).amplitude_m,
                                 steady_response(h, h.mass_kg + bed_kg, s.drive.frequency_hz).amplitude_m);
}

// An automatic stiffness (0) resolved from the drive, and the settling bed's own.
void resolve_stiffness(const Loader& L, Scene& s) {
  s.numerics.stiffness_automatic = s.numerics.stiffness_scale == 0;
  if (s.numerics.stiffness_automatic && s.numerics.overlap_target_over_d >= s.numerics.max_overlap_over_d)
    L.fail("numerics.overlap_target_over_d",
           "the automatic stiffness's overlap target must be below the overlap at "
           "which a run stops (numerics.max_overlap_over_d = " +
               std::to_string(s.numerics.max_overlap_over_d) + ")");
  s.numerics.automatic_stiffness_scale = automatic_stiffness_scale(s, drive_impact_speed_m_s(s));
  if (!s.numerics.stiffness_automatic && s.numerics.stiffness_raise != 1)
    L.fail("numerics.stiffness_raise", "raises the automatic stiffness only: leave it 1 where numerics.stiffness_scale is set");
  if (s.numerics.stiffness_automatic) {
    s.numerics.stiffness_scale = std::min(1.0, s.numerics.stiffness_raise * s.numerics.automatic_stiffness_scale);
    if (s.numerics.stiffness_scale > 1 - 1e-12) s.numerics.stiffness_scale = 1;  // raised to 1 / scale: the real moduli
    s.numerics.fill_stiffness_scale = automatic_stiffness_scale(s, settling_impact_speed_m_s(s));
  } else {
    s.numerics.fill_stiffness_scale = s.numerics.stiffness_scale;
  }
}

Scene build_scene(const toml::value& root, const std::string& source) {
  Loader L(source);
  L.check_known(root, "", "");
  auto at = [&](const std::string& p) { return Loader::lookup(root, p); };
  auto num = [&](const std::string& p, double d) { return L.number(at(p), p, p, d); };
  Scene s;
  s.source = source;
  read_bound_keys(root, L, s);
  DriveSpec& drive = s.drive;
  if (drive.record_cycles > drive.cycles)
    L.fail("drive.record_cycles", "more recorded cycles (" + std::to_string(drive.record_cycles) +
                                      ") than simulated ones (drive.cycles = " + std::to_string(drive.cycles) + ")");

  read_particles(root, L, s);
  read_materials(root, L, s);
  ContactSpecs& c = s.contact;
  c.wall.restitution = num("contact.wall.restitution", c.pair.restitution);
  c.wall.friction = num("contact.wall.friction", c.pair.friction);
  c.wall.rolling_friction = num("contact.wall.rolling_friction", c.pair.rolling_friction);

  check_host(root, L, s);
  check_geometry(L, s);
  if (!s.particles.start_from.empty()) {
    const std::filesystem::path from = s.particles.start_from;
    if (!std::filesystem::exists(from) && !std::filesystem::exists(from / "run.h5"))
      L.fail("particles.start_from", "no such run folder or run file: " + s.particles.start_from);
    if (s.particles.fill == "explicit")
      L.fail("particles.start_from", "given with particles.fill = \"explicit\": one start only");
  }
  resolve_stiffness(L, s);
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
DiameterRange diameter_range(const ParticleSpec& s) {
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

double ParticleSpec::max_diameter_m() const { return diameter_range(*this).hi; }
double ParticleSpec::min_diameter_m() const { return diameter_range(*this).lo; }
double ParticleSpec::mean_diameter_m() const { return diameter_range(*this).mean; }

Scene load_scene_text(const std::string& toml_text, const std::string& source_name, const std::vector<std::string>& overrides) {
  toml::value root = parse_toml_text(toml_text, source_name);
  Loader L(source_name);
  for (const auto& o : overrides) apply_override(root, o, L);
  Scene s = build_scene(root, source_name);
  s.file_text = toml_text;
  s.overrides = overrides;
  return s;
}

Scene load_scene_file(const std::string& path, const std::vector<std::string>& overrides) {
  if (std::filesystem::is_directory(path)) throw SceneError(path + ": a folder, not a scene file (give its .toml file)");
  std::ifstream in(path);
  if (!in) throw SceneError(path + ": cannot open the scene file");
  std::stringstream buf;
  buf << in.rdbuf();
  return load_scene_text(buf.str(), path, overrides);
}

}  // namespace rheomap
