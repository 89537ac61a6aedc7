#include "sweep_table.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>
#include <stdexcept>

namespace rheomap {
namespace fs = std::filesystem;

bool SweepTable::Point::has_psi() const { return std::isfinite(psi); }

SweepTable read_sweep_table(const fs::path& dir) {
  std::ifstream in(dir / "sweep.json");
  if (!in) throw std::runtime_error(dir.string() + ": no sweep.json (not a sweep folder)");
  nlohmann::json sweep;
  try {
    sweep = nlohmann::json::parse(in);
  } catch (const std::exception& e) {
    throw std::runtime_error((dir / "sweep.json").string() + ": unreadable: " + e.what());
  }
  SweepTable t;
  for (const auto& a : sweep["axes"])
    t.axes.push_back({a["key"], a["values"].get<std::vector<double>>(), a.value("labels", std::vector<std::string>{})});
  for (const auto& p : sweep["points"]) {
    SweepTable::Point q;
    q.index = p["index"];
    q.folder = p["folder"];
    q.values = p["values"].get<std::vector<double>>();
    q.psi = std::numeric_limits<double>::quiet_NaN();
    q.summary = nlohmann::json::object();
    if (std::ifstream s(dir / q.folder / "summary.json"); s) {
      try {
        q.summary = nlohmann::json::parse(s);
      } catch (const std::exception&) {
        q.summary = nlohmann::json::object();  // a summary being written: the point counts as not run
      }
    }
    const auto& j = q.summary;
    q.phase = j.value("status", "") == "failed" ? "failed" : j.value("phase", "");
    if (j.contains("specific_damping_capacity") && j["specific_damping_capacity"].is_number())
      q.psi = j["specific_damping_capacity"].get<double>();
    t.points.push_back(std::move(q));
  }
  return t;
}

SweepPlane sweep_plane(const SweepTable& t, int i3) {
  const int n = static_cast<int>(t.axes.size());
  if (n < 2 || n > 3) throw std::runtime_error("a map needs two or three grid axes");
  auto find = [&](const char* key) {
    for (int a = 0; a < n; ++a)
      if (t.axes[a].key == key) return a;
    return -1;
  };
  SweepPlane p;
  p.ax = 0, p.az = 1;
  if (const int a = find("drive.amplitude_m"), f = find("drive.frequency_hz"); a >= 0 && f >= 0) p.ax = a, p.az = f;
  else if (const int g = find("gamma"), s = find("shaking_strength"); g >= 0 && s >= 0) p.ax = g, p.az = s;
  if (n == 3) p.a3 = 3 - p.ax - p.az, p.i3 = i3;
  p.nx = static_cast<int>(t.axes[p.ax].values.size());
  p.nz = static_cast<int>(t.axes[p.az].values.size());
  p.point.assign(static_cast<std::size_t>(p.nx) * p.nz, -1);
  // A point's grid indices from its number: the last axis varies fastest.
  for (std::size_t q = 0; q < t.points.size(); ++q) {
    int rest = t.points[q].index;
    std::vector<int> idx(n);
    for (int a = n; a-- > 0;) {
      const int size = static_cast<int>(t.axes[a].values.size());
      idx[a] = rest % size;
      rest /= size;
    }
    if (p.a3 >= 0 && idx[p.a3] != i3) continue;
    p.point[static_cast<std::size_t>(idx[p.az]) * p.nx + idx[p.ax]] = static_cast<int>(q);
  }
  return p;
}

const std::vector<std::pair<std::string, render::Rgb>>& phase_colours() {
  static const std::vector<std::pair<std::string, render::Rgb>> c = {
      {"solid", {120, 120, 120}},     {"bouncing_bed", {31, 119, 180}},        {"undulations", {23, 190, 207}},
      {"leidenfrost", {214, 39, 40}}, {"buoyancy_convection", {255, 127, 14}}, {"bidirectional_leidenfrost", {148, 103, 189}},
      {"gas", {188, 189, 34}},        {"failed", {0, 0, 0}}};
  return c;
}

int phase_index(const std::string& phase) {
  const auto& c = phase_colours();
  for (std::size_t k = 0; k < c.size(); ++k)
    if (c[k].first == phase) return static_cast<int>(k);
  return -1;
}

bool is_high_damping_suspended(const std::string& phase) {
  return phase == "leidenfrost" || phase == "buoyancy_convection" || phase == "bidirectional_leidenfrost";
}

std::string axis_title(const std::string& key) {
  if (key == "drive.amplitude_m") return "A [mm]";
  if (key == "drive.frequency_hz") return "f [Hz]";
  if (key == "gamma") return "Gamma = A w^2 / g";
  if (key == "shaking_strength") return "S = A^2 w^2 / (g d)";
  if (key == "container.size_m[0]") return "container length Lx [mm]";
  if (key == "container.size_m[1]") return "gap Ly [mm]";
  if (key == "container.size_m[2]") return "container height Lz [mm]";
  if (key == "particles.diameter_m") return "d [mm]";
  if (key == "particles.count") return "spheres";
  if (key == "particles.material") return "material";
  if (key == "container.wall_material") return "wall material";
  const bool metres = key.size() > 2 && (key.ends_with("_m") || key.find("_m[") != std::string::npos);
  return metres ? key + " [mm]" : key;
}

double axis_scale(const std::string& key) {
  return key.ends_with("_m") || key.find("_m[") != std::string::npos ? 1e3 : 1.0;
}

std::string SweepTable::Axis::text(double v) const {
  const auto k = static_cast<std::size_t>(v);
  if (!labels.empty()) return k < labels.size() ? labels[k] : "?";
  char b[32];
  std::snprintf(b, sizeof b, axis_scale(key) != 1.0 ? "%.3g" : "%.6g", v * axis_scale(key));  // counts in full
  return b;
}

void label_plane(render::PlaneView& view, const SweepTable& t, const SweepPlane& p, double cw, double ch, int font,
                 double inset) {
  const render::Rgb ink{25, 25, 25};
  const auto& ax = t.axes[p.ax];
  const auto& az = t.axes[p.az];
  const int left = static_cast<int>(view.px_x(inset * cw)), bottom = static_cast<int>(view.px_y(inset * ch));
  for (int i = 0; i < p.nx; ++i)
    view.add_text(ax.text(ax.values[i]), static_cast<int>(view.px_x((i + 0.5) * cw)), bottom - 28, font, ink, 1);
  for (int k = 0; k < p.nz; ++k)
    view.add_text(az.text(az.values[k]), left - 12, static_cast<int>(view.px_y((k + 0.5) * ch)) - font / 2, font, ink, 2);
  view.add_text(axis_title(ax.key), static_cast<int>(view.px_x(p.nx * cw / 2)), bottom - 62, font + 2, ink, 1);
  // Above the value column: a long title (S = ...) has no room beside the axis.
  view.add_text(axis_title(az.key), std::max(10, left - 120), static_cast<int>(view.px_y((p.nz - inset) * ch)) + 12,
                font + 2, ink, 0);
}

}  // namespace rheomap
