#include "maps/sweep/sweep_spec.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <numbers>
#include <set>
#include <sstream>
#include <toml.hpp>

#include "sim/drive.hpp"
#include "sim/fill.hpp"
#include "sim/scene_schema.hpp"
#include "sim/time_step.hpp"
#include "sim/toml_text.hpp"

namespace rheomap {
namespace {

std::string format_value(const toml::value& v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

std::vector<double> axis_values(const toml::value& v, const std::string& where) {
  auto number = [&](const toml::value& x) {
    if (x.is_floating()) return x.as_floating();
    if (x.is_integer()) return static_cast<double>(x.as_integer());
    throw SceneError(where + ": expected numbers");
  };
  std::vector<double> out;
  if (v.is_array()) {
    for (const auto& x : v.as_array()) out.push_back(number(x));
  } else if (v.is_table()) {
    const auto& t = v.as_table();
    const bool lin = t.count("linspace"), log = t.count("logspace");
    if (lin == log || t.size() != 1)
      throw SceneError(where + ": expected { linspace = [lo, hi, n] } or { logspace = [lo, hi, n] }");
    const auto& a = t.at(lin ? "linspace" : "logspace");
    if (!a.is_array() || a.as_array().size() != 3) throw SceneError(where + ": expected [lo, hi, n]");
    const double lo = number(a.as_array()[0]), hi = number(a.as_array()[1]);
    const auto& nv = a.as_array()[2];
    if (!nv.is_integer() || nv.as_integer() < 1) throw SceneError(where + ": n must be a positive integer");
    const long n = nv.as_integer();
    if (static_cast<std::size_t>(n) > kMostSweepPoints)
      throw SceneError(where + ": n = " + std::to_string(n) + " values, beyond the " + std::to_string(kMostSweepPoints) +
                       " points a sweep may hold");
    if (log && (lo <= 0 || hi <= 0)) throw SceneError(where + ": logspace needs lo, hi > 0");
    for (long k = 0; k < n; ++k) {
      const double u = n == 1 ? 0.0 : static_cast<double>(k) / (n - 1);
      out.push_back(lin ? lo + u * (hi - lo) : lo * std::pow(hi / lo, u));
    }
  } else {
    throw SceneError(where + ": expected a list of values or a { linspace | logspace } table");
  }
  if (out.empty()) throw SceneError(where + ": the grid axis is empty");
  return out;
}

std::string override_text(const std::string& key, double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  std::string text = buf;
  const KeySpec* spec = find_key_spec(key);
  if (text.find_first_of(".eE") == std::string::npos && !(spec && spec->kind == KeyKind::Integer))
    text += ".0";  // a float key given a whole number stays a float
  return key + "=" + text;
}

bool is_drive_axis(const std::string& k) {
  return k == kGammaAxis || k == kShakingStrengthAxis || k == "drive.amplitude_m" || k == "drive.frequency_hz";
}

// A and f from the point's two drive values (at least one dimensionless), its g and d.
std::pair<double, double> amplitude_and_frequency(const std::map<std::string, double>& drive, double g, double d) {
  auto has = [&](const char* k) { return drive.count(k) > 0; };
  double a = 0, w = 0;
  if (has(kGammaAxis) && has(kShakingStrengthAxis)) {
    a = drive::amplitude_for_gamma_and_shaking_strength(drive.at(kGammaAxis), drive.at(kShakingStrengthAxis), d);
    w = drive::omega_for_gamma(drive.at(kGammaAxis), a, g);
  } else if (has("drive.frequency_hz")) {
    const double f = drive.at("drive.frequency_hz");
    w = drive::omega_rad_s(f);
    a = has(kGammaAxis) ? drive::amplitude_for_gamma(drive.at(kGammaAxis), f, g)
                        : drive::amplitude_for_shaking_strength(drive.at(kShakingStrengthAxis), f, g, d);
  } else {
    a = drive.at("drive.amplitude_m");
    w = has(kGammaAxis) ? drive::omega_for_gamma(drive.at(kGammaAxis), a, g)
                        : drive::omega_for_shaking_strength(drive.at(kShakingStrengthAxis), a, g, d);
  }
  return {a, drive::frequency_hz(w)};
}

std::vector<SweepPoint> grid_points(const SweepSpec& s, const std::string& path) {
  std::vector<SweepPoint> out;
  std::size_t total = 1;
  for (const auto& a : s.axes) {
    if (total && a.values.size() > kMostSweepPoints / total)
      throw SceneError(path + ": the grid's axes make more than the " + std::to_string(kMostSweepPoints) +
                       " points a sweep may hold");
    total *= a.values.size();
  }
  bool dimensionless = false;
  for (const auto& a : s.axes) dimensionless |= a.key == kGammaAxis || a.key == kShakingStrengthAxis;
  for (std::size_t n = 0; n < total; ++n) {
    SweepPoint p;
    p.index = static_cast<int>(n);
    p.folder = point_folder(n);
    p.overrides = s.set;
    std::size_t rest = n;
    std::vector<std::size_t> idx(s.axes.size());
    for (std::size_t a = s.axes.size(); a-- > 0;) {
      idx[a] = rest % s.axes[a].values.size();
      rest /= s.axes[a].values.size();
    }
    std::map<std::string, double> drive;
    for (std::size_t a = 0; a < s.axes.size(); ++a) {
      const double v = s.axes[a].values[idx[a]];
      p.values.push_back(v);
      if (!s.axes[a].labels.empty())
        p.overrides.push_back(s.axes[a].key + "=\"" + s.axes[a].labels[idx[a]] + "\"");
      else if (dimensionless && is_drive_axis(s.axes[a].key))
        drive[s.axes[a].key] = v;
      else
        p.overrides.push_back(override_text(s.axes[a].key, v));
    }
    if (dimensionless) {
      Scene sc;
      try {
        sc = load_scene_file(s.base_path, p.overrides);
      } catch (const SceneError& e) {
        throw SceneError(path + ": point " + p.folder + ": " + e.what());
      }
      const auto [a, f] = amplitude_and_frequency(drive, norm(sc.gravity_m_s2), sc.particles.mean_diameter_m());
      if (!(a > 0 && f > 0 && std::isfinite(a) && std::isfinite(f)))
        throw SceneError(path + ": point " + p.folder + ": gamma / shaking_strength give no positive A and f (g = 0?)");
      p.overrides.push_back(override_text("drive.amplitude_m", a));
      p.overrides.push_back(override_text("drive.frequency_hz", f));
    }
    out.push_back(p);
  }
  return out;
}
int positive_int(const toml::value& v, const std::string& where) {
  if (!v.is_integer() || v.as_integer() < 2 || v.as_integer() > 100000)
    throw SceneError(where + ": expected a whole number of points >= 2 (both ends of the axis)");
  return static_cast<int>(v.as_integer());
}

// [refine]: coarse = N or [N_a, N_b] (points of the first grid along the two axes), psi_tolerance
// (relative, > 0); the floor is the base scene's run_control.psi_floor.
RefineSettings refine_settings(const toml::value& t, const SweepSpec& s, const std::string& path) {
  const std::string where = path + ": refine";
  if (!t.is_table()) throw SceneError(where + ": expected a table (coarse, psi_tolerance)");
  if (s.axes.size() != 2)
    throw SceneError(where + ": a refined map is a plane: the grid needs exactly two axes (it has " +
                     std::to_string(s.axes.size()) + ")");
  for (const auto& a : s.axes) {
    if (!a.labels.empty()) throw SceneError(where + ": grid." + a.key + ": a refined map needs numeric axes, not words");
    if (a.values.size() < 2) throw SceneError(where + ": grid." + a.key + ": a refined axis needs at least two values");
  }
  RefineSettings r;
  r.psi_floor = load_scene_file(s.base_path, s.set).run_control.psi_floor;
  for (const auto& [k, v] : t.as_table()) {
    if (k == "coarse") {
      if (v.is_array()) {
        if (v.as_array().size() != 2) throw SceneError(where + ".coarse: expected N or [N_a, N_b]");
        r.coarse_a = positive_int(v.as_array()[0], where + ".coarse");
        r.coarse_b = positive_int(v.as_array()[1], where + ".coarse");
      } else {
        r.coarse_a = r.coarse_b = positive_int(v, where + ".coarse");
      }
    } else if (k == "psi_tolerance") {
      const double x = v.is_floating() ? v.as_floating() : v.is_integer() ? static_cast<double>(v.as_integer()) : -1;
      if (!(x > 0) || !std::isfinite(x)) throw SceneError(where + ".psi_tolerance: expected a number > 0 (relative, e.g. 0.1)");
      r.psi_tolerance = x;
    } else {
      throw SceneError(where + "." + k + ": unknown key (coarse, psi_tolerance)");
    }
  }
  return r;
}

// [warm_start]: along = a grid axis (numeric), direction = "up" | "down".
SweepWarmStart warm_start_settings(const toml::value& t, const SweepSpec& s, const std::string& path) {
  const std::string where = path + ": warm_start";
  if (!t.is_table()) throw SceneError(where + ": expected a table (along, direction)");
  SweepWarmStart w;
  for (const auto& [k, v] : t.as_table()) {
    if (k == "along") {
      if (!v.is_string()) throw SceneError(where + ".along: expected a grid axis's key");
      w.along = v.as_string().str;
    } else if (k == "direction") {
      if (!v.is_string() || (v.as_string().str != "up" && v.as_string().str != "down"))
        throw SceneError(where + ".direction: expected \"up\" or \"down\"");
      w.up = v.as_string().str == "up";
    } else {
      throw SceneError(where + "." + k + ": unknown key (along, direction)");
    }
  }
  const auto axis = std::find_if(s.axes.begin(), s.axes.end(), [&](const SweepAxis& a) { return a.key == w.along; });
  if (axis == s.axes.end()) throw SceneError(where + ".along: \"" + w.along + "\" is no axis of [grid]");
  // The same bed, the drive changed: along any other key the neighbour's spheres are not this point's.
  if (!is_drive_axis(w.along))
    throw SceneError(where + ".along: \"" + w.along +
                     "\" is not a drive axis (drive.amplitude_m, drive.frequency_hz, gamma, shaking_strength): a warm "
                     "start keeps the bed and changes the drive");
  for (const auto& p : s.points)
    if (load_scene_file(s.base_path, p.overrides).particles.fill == "explicit")
      throw SceneError(where + ": point " + p.folder + " has explicit spheres: a warm start needs a fill");
  return w;
}

}  // namespace

void expand_sweep(SweepSpec& s) {
  int drive_axes = 0, dimensionless = 0;
  for (const auto& a : s.axes) {
    drive_axes += is_drive_axis(a.key);
    dimensionless += a.key == kGammaAxis || a.key == kShakingStrengthAxis;
  }
  if (dimensionless && drive_axes != 2)
    throw SceneError(s.source +
                     ": [grid]: gamma and shaking_strength need exactly two drive axes (gamma, shaking_strength, "
                     "drive.amplitude_m, drive.frequency_hz) to fix A and f");
  for (const auto& a : s.axes)
    if (dimensionless && is_drive_axis(a.key))
      for (double v : a.values)
        if (!(v > 0))
          throw SceneError(s.source + ": grid." + a.key + ": with gamma / shaking_strength every drive value must be > 0");
  s.points = grid_points(s, s.source);
  // Every point's scene must load, and every distinct random fill must fit in its box (the
  // insertion takes milliseconds; settling is left to the runs): a point that could not start
  // stops the sweep before anything runs.
  std::set<std::string> fills;
  for (auto& p : s.points) {
    try {
      const Scene sc = load_scene_file(s.base_path, p.overrides);
      if (sc.particles.fill == "random" && fills.insert(fill_cache_key(sc)).second) random_insertion(sc);
      p.replicas = sc.run_control.replicas;
      p.replicate_multistable = sc.run_control.replicate == "multistable";
      p.seed = sc.particles.seed;
      if (sc.drive.driven()) {
        p.driven_steps = sc.drive.cycles / sc.drive.frequency_hz / choose_time_step(sc, drive_impact_speed_m_s(sc)).dt_s;
        const double g = norm(sc.gravity_m_s2);
        // Without gravity no bed rests on the floor: every step costs a step in flight.
        p.cost = p.driven_steps * (g > 0 ? dense_step_weight(drive::gamma(sc.drive.amplitude_m, sc.drive.frequency_hz, g)) : 1.0);
      }
    } catch (const SceneError& e) {
      throw SceneError(s.source + ": point " + p.folder + ": " + e.what());
    }
  }
}

std::string point_folder(std::size_t index) {
  char name[32];
  std::snprintf(name, sizeof name, "p%03zu", index);
  return name;
}

double dense_step_weight(double gamma) { return gamma > 0 ? std::min(6.5, 1 + 2.5 / gamma) : 6.5; }  // 0: at rest

SweepSpec load_sweep(const std::string& path) {
  if (std::filesystem::is_directory(path)) throw SceneError(path + ": a folder, not a sweep file (give its .toml file)");
  if (!std::filesystem::exists(path)) throw SceneError(path + ": no such sweep file");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw SceneError(path + ": cannot open the sweep file");
  std::stringstream text;
  text << in.rdbuf();
  const toml::value root = parse_toml_text(text.str(), path);
  SweepSpec s;
  s.source = path;
  for (const auto& [k, v] : root.as_table())
    if (k != "base" && k != "grid" && k != "set" && k != "refine" && k != "warm_start")
      throw SceneError(path + ": " + k + ": unknown key (base, [grid], [set], [refine], [warm_start])");
  if (!root.contains("base") || !root.at("base").is_string())
    throw SceneError(path + ": base: the base scene (a path) is required");
  // Absolute: the folder's sweep.json must name the same base from any working directory.
  s.base_path = std::filesystem::absolute(std::filesystem::path(path).parent_path() / root.at("base").as_string().str)
                    .lexically_normal()
                    .string();
  if (!root.contains("grid") || !root.at("grid").is_table() || root.at("grid").as_table().empty())
    throw SceneError(path + ": [grid]: the grid is empty: give at least one axis");
  for (const auto& [k, v] : root.at("grid").as_table()) {
    if (v.is_array() && !v.as_array().empty() && v.as_array().front().is_string()) {
      SweepAxis words{k, {}, {}};  // e.g. "particles.material" = ["steel", "glass"]
      for (const auto& w : v.as_array()) {
        if (!w.is_string()) throw SceneError(path + ": grid." + k + ": expected all words or all numbers");
        words.values.push_back(static_cast<double>(words.labels.size()));
        words.labels.push_back(w.as_string().str);
      }
      s.axes.push_back(words);
    } else {
      s.axes.push_back({k, axis_values(v, path + ": grid." + k), {}});
    }
  }
  std::sort(s.axes.begin(), s.axes.end(), [](auto& a, auto& b) { return a.key < b.key; });  // a stable order
  if (root.contains("set")) {
    if (!root.at("set").is_table()) throw SceneError(path + ": [set]: expected a table of scene keys");
    for (const auto& [k, v] : root.at("set").as_table()) s.set.push_back(k + "=" + format_value(v));
  }
  expand_sweep(s);
  if (root.contains("refine")) s.refine = refine_settings(root.at("refine"), s, path);
  if (root.contains("warm_start")) s.warm_start = warm_start_settings(root.at("warm_start"), s, path);
  if (s.refine && s.warm_start) throw SceneError(path + ": [warm_start] with [refine]: a refined map starts each point cold");
  return s;
}

}  // namespace rheomap
