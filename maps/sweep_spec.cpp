#include "sweep_spec.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <sstream>
#include <toml.hpp>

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
    if (lin == log || t.size() != 1) throw SceneError(where + ": expected { linspace = [lo, hi, n] } or { logspace = [lo, hi, n] }");
    const auto& a = t.at(lin ? "linspace" : "logspace");
    if (!a.is_array() || a.as_array().size() != 3) throw SceneError(where + ": expected [lo, hi, n]");
    const double lo = number(a.as_array()[0]), hi = number(a.as_array()[1]);
    const auto& nv = a.as_array()[2];
    if (!nv.is_integer() || nv.as_integer() < 1) throw SceneError(where + ": n must be a positive integer");
    const long n = nv.as_integer();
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
}  // namespace

std::vector<SweepPoint> SweepSpec::points() const {
  std::vector<SweepPoint> out;
  std::size_t total = 1;
  for (const auto& a : axes) total *= a.values.size();
  for (std::size_t n = 0; n < total; ++n) {
    SweepPoint p;
    p.index = static_cast<int>(n);
    char name[16];
    std::snprintf(name, sizeof name, "p%03zu", n);
    p.folder = name;
    p.overrides = set;
    std::size_t rest = n;
    // The last axis varies fastest.
    std::vector<std::size_t> idx(axes.size());
    for (std::size_t a = axes.size(); a-- > 0;) {
      idx[a] = rest % axes[a].values.size();
      rest /= axes[a].values.size();
    }
    for (std::size_t a = 0; a < axes.size(); ++a) {
      const double v = axes[a].values[idx[a]];
      p.values.push_back(v);
      char buf[64];
      std::snprintf(buf, sizeof buf, "%.17g", v);
      std::string text = buf;
      if (text.find_first_of(".eE") == std::string::npos && axes[a].key != "drive.cycles" &&
          axes[a].key != "drive.record_cycles" && axes[a].key != "particles.count" && axes[a].key != "particles.seed")
        text += ".0";  // a float key given a whole number stays a float
      p.overrides.push_back(axes[a].key + "=" + text);
    }
    out.push_back(p);
  }
  return out;
}

SweepSpec load_sweep(const std::string& path) {
  toml::value root;
  try {
    root = toml::parse(path);
  } catch (const std::exception& e) {
    throw SceneError(path + ": cannot read the sweep file: " + e.what());
  }
  SweepSpec s;
  s.source = path;
  for (const auto& [k, v] : root.as_table())
    if (k != "base" && k != "grid" && k != "set") throw SceneError(path + ": " + k + ": unknown key (base, [grid], [set])");
  if (!root.contains("base") || !root.at("base").is_string()) throw SceneError(path + ": base: the base scene (a path) is required");
  s.base_path = (std::filesystem::path(path).parent_path() / root.at("base").as_string().str).lexically_normal().string();
  if (!root.contains("grid") || !root.at("grid").is_table() || root.at("grid").as_table().empty())
    throw SceneError(path + ": [grid]: the grid is empty: give at least one axis");
  for (const auto& [k, v] : root.at("grid").as_table()) s.axes.push_back({k, axis_values(v, path + ": grid." + k)});
  std::sort(s.axes.begin(), s.axes.end(), [](auto& a, auto& b) { return a.key < b.key; });  // a stable order
  if (root.contains("set")) {
    if (!root.at("set").is_table()) throw SceneError(path + ": [set]: expected a table of scene keys");
    for (const auto& [k, v] : root.at("set").as_table()) s.set.push_back(k + "=" + format_value(v));
  }
  // Every point's scene must load: an unknown key or a bad value stops the sweep before it runs.
  for (const auto& p : s.points()) {
    try {
      load_scene_file(s.base_path, p.overrides);
    } catch (const SceneError& e) {
      throw SceneError(path + ": point " + p.folder + ": " + e.what());
    }
  }
  return s;
}

}  // namespace rheomap
