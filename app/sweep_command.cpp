// rheomap sweep SWEEP.toml --out DIR [--jobs N]  and  rheomap map DIR
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <nlohmann/json.hpp>
#include <thread>

#include "commands.hpp"
#include "drawing_errors.hpp"
#include "fill.hpp"
#include "plane_view.hpp"
#include "progress.hpp"
#include "run_reader.hpp"
#include "snapshot.hpp"
#include "summary_json.hpp"
#include "sweep_spec.hpp"

extern char** environ;

namespace rheomap {
namespace fs = std::filesystem;
namespace {

// A point is done when its summary carries the analysis (the run writes it last, then analyses).
bool point_done(const fs::path& dir) {
  std::ifstream in(dir / "summary.json");
  if (!in) return false;
  try {
    const auto j = nlohmann::json::parse(in);
    return j.contains("phase") || j.value("status", "") == "failed";
  } catch (const std::exception&) {
    return false;
  }
}

pid_t start_point(const SweepSpec& spec, const SweepPoint& p, const fs::path& out, const std::string& cache) {
  // This very program, by its real path, so `ps` shows what runs.
  static const std::string self = fs::read_symlink("/proc/self/exe").string();
  std::vector<std::string> args = {self, "run", spec.base_path, "--out", (out / p.folder).string(), "--quiet",
                                   "--cache-dir", cache, "--set", "output.analyze=true"};
  for (const auto& o : p.overrides) args.insert(args.end(), {"--set", o});
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  pid_t pid = 0;
  if (posix_spawn(&pid, self.c_str(), nullptr, nullptr, argv.data(), environ) != 0) return -1;
  return pid;
}

// The phases' colours, one per name, the same in every map.
const std::vector<std::pair<std::string, render::Rgb>> kPhaseColours = {
    {"solid", {120, 120, 120}},        {"bouncing_bed", {31, 119, 180}},           {"undulations", {23, 190, 207}},
    {"leidenfrost", {214, 39, 40}},    {"buoyancy_convection", {255, 127, 14}},    {"bidirectional_leidenfrost", {148, 103, 189}},
    {"gas", {188, 189, 34}},           {"failed", {0, 0, 0}}};

nlohmann::json read_summary(const fs::path& p) {
  std::ifstream in(p / "summary.json");
  if (!in) return {};
  try {
    return nlohmann::json::parse(in);
  } catch (const std::exception&) {
    return {};
  }
}

std::string axis_title(const std::string& key) {
  if (key == "drive.amplitude_m") return "A [mm]";
  if (key == "drive.frequency_hz") return "f [Hz]";
  return key;
}
double axis_scale(const std::string& key) { return key == "drive.amplitude_m" ? 1e3 : 1.0; }

// Under each column and beside each row of a grid of cells (cell (i, k) spans [i cw, (i+1) cw) x
// [k ch, (k+1) ch)): the axis values, and the axes' titles.
void label_grid(render::PlaneView& view, const nlohmann::json& axes, int ax, int az, double cw, double ch, int font) {
  const int nx = static_cast<int>(axes[ax]["values"].size()), nz = static_cast<int>(axes[az]["values"].size());
  for (int i = 0; i < nx; ++i) {
    char b[32];
    std::snprintf(b, sizeof b, "%.3g", axes[ax]["values"][i].get<double>() * axis_scale(axes[ax]["key"]));
    view.add_text(b, static_cast<int>(view.px_x((i + 0.5) * cw)), static_cast<int>(view.px_y(0)) - 28, font, {25, 25, 25}, 1);
  }
  for (int k = 0; k < nz; ++k) {
    char b[32];
    std::snprintf(b, sizeof b, "%.3g", axes[az]["values"][k].get<double>() * axis_scale(axes[az]["key"]));
    view.add_text(b, static_cast<int>(view.px_x(0)) - 12, static_cast<int>(view.px_y((k + 0.5) * ch)) - font / 2, font,
                  {25, 25, 25}, 2);
  }
  view.add_text(axis_title(axes[ax]["key"]), static_cast<int>(view.px_x(nx * cw / 2)), static_cast<int>(view.px_y(0)) - 62,
                font + 2, {25, 25, 25}, 1);
  view.add_text(axis_title(axes[az]["key"]), static_cast<int>(view.px_x(0)) - 90, static_cast<int>(view.px_y(nz * ch / 2)),
                font + 2, {25, 25, 25}, 2);
}

int write_montage(const fs::path& out, const nlohmann::json& sweep, int ax, int az, const std::vector<int>& cat,
                  const std::vector<std::string>& psi_text, const std::vector<render::Rgb>& palette, bool quiet);

int write_damping_contour(const fs::path& out, const nlohmann::json& sweep, int ax, int az, const std::vector<int>& cat,
                          const std::vector<double>& psi, bool quiet);

int write_maps(const fs::path& out, bool quiet) {
  std::ifstream in(out / "sweep.json");
  if (!in) {
    std::fprintf(stderr, "rheomap map: %s: no sweep.json (not a sweep folder)\n", out.string().c_str());
    return 2;
  }
  const auto sweep = nlohmann::json::parse(in);
  const auto& axes = sweep["axes"];
  // sweep.csv: a row per point.
  {
    std::ofstream csv(out / "sweep.csv.tmp");
    csv << "point";
    for (const auto& a : axes) csv << "," << a["key"].get<std::string>();
    csv << ",gamma,shaking_strength,phase,specific_damping_capacity,loss_factor,dissipated_per_cycle_J,"
           "energy_balance_residual,wall_s,status\n";
    for (const auto& p : sweep["points"]) {
      const auto j = read_summary(out / p["folder"].get<std::string>());
      csv << p["folder"].get<std::string>();
      for (const auto& v : p["values"]) csv << "," << v.get<double>();
      auto num = [&](const char* k) {
        if (!j.contains(k) || j[k].is_null()) return std::string("");
        char b[32];
        std::snprintf(b, sizeof b, "%.6g", j[k].get<double>());
        return std::string(b);
      };
      csv << "," << num("gamma") << "," << num("shaking_strength") << "," << j.value("phase", "") << ","
          << num("specific_damping_capacity") << "," << num("loss_factor") << "," << num("dissipated_per_cycle_J") << ","
          << num("energy_balance_residual") << "," << num("wall_s") << "," << j.value("status", "missing") << "\n";
    }
  }
  fs::rename(out / "sweep.csv.tmp", out / "sweep.csv");
  if (axes.size() != 2) {
    if (!quiet) std::printf("%s/sweep.csv (a phase map needs two grid axes)\n", out.string().c_str());
    return 0;
  }
  // phase_map.png: one cell per point, A across and f up when both are swept.
  int ax = 0, az = 1;
  if (axes[1]["key"] == "drive.amplitude_m") ax = 1, az = 0;
  const int nx = static_cast<int>(axes[ax]["values"].size()), nz = static_cast<int>(axes[az]["values"].size());
  std::vector<int> cat(static_cast<std::size_t>(nx) * nz, -1);
  std::vector<std::string> psi_text(cat.size());
  std::vector<double> psi(cat.size(), std::numeric_limits<double>::quiet_NaN());
  std::map<std::string, int> index;
  std::vector<render::Rgb> palette;
  std::vector<std::string> names;
  for (std::size_t k = 0; k < kPhaseColours.size(); ++k) index[kPhaseColours[k].first] = static_cast<int>(k), palette.push_back(kPhaseColours[k].second);
  std::vector<char> used(palette.size(), 0);
  for (const auto& p : sweep["points"]) {
    const int n = p["index"].get<int>();
    const int i0 = n / static_cast<int>(axes[1]["values"].size()), i1 = n % static_cast<int>(axes[1]["values"].size());
    const int i = ax == 0 ? i0 : i1, k = az == 0 ? i0 : i1;
    const auto j = read_summary(out / p["folder"].get<std::string>());
    const std::string phase = j.value("status", "") == "failed" ? "failed" : j.value("phase", "");
    if (!index.count(phase)) continue;
    cat[static_cast<std::size_t>(k) * nx + i] = index[phase];
    used[index[phase]] = 1;
    if (j.contains("specific_damping_capacity") && !j["specific_damping_capacity"].is_null()) {
      char b[32];
      std::snprintf(b, sizeof b, "psi %.2f", j["specific_damping_capacity"].get<double>());
      psi_text[static_cast<std::size_t>(k) * nx + i] = b;
      psi[static_cast<std::size_t>(k) * nx + i] = j["specific_damping_capacity"].get<double>();
    }
  }
  std::vector<render::Rgb> legend_colours;
  for (std::size_t k = 0; k < used.size(); ++k)
    if (used[k]) names.push_back(kPhaseColours[k].first), legend_colours.push_back(palette[k]);
  const int map_code = exit_code_of_drawing([&] {
    const int W = 1280, H = 800;
    render::HeadlessContext ctx(render::GlBackend::Egl, W, H);
    render::PlaneView view(ctx, {0, 0, double(nx), double(nz)}, {150, 110, W - 330, H - 90});
    view.add_category_field({nx, nz, 0, 0, 1, 1}, cat, palette);
    view.add_rectangle({0, 0, double(nx), double(nz)}, {40, 40, 40}, 1.5);
    const int font = std::max(10, static_cast<int>(std::min(view.px_per_m() / 5, 18.0)));
    for (int i = 0; i < nx; ++i)
      for (int k = 0; k < nz; ++k)
        if (!psi_text[static_cast<std::size_t>(k) * nx + i].empty())
          view.add_text(psi_text[static_cast<std::size_t>(k) * nx + i], static_cast<int>(view.px_x(i + 0.5)),
                        static_cast<int>(view.px_y(k + 0.5)) - font / 2, font, {255, 255, 255}, 1);
    label_grid(view, axes, ax, az, 1.0, 1.0, font);
    view.add_text("Phase map (psi: specific damping capacity)", 150, H - 50, 20, {20, 20, 20});
    view.add_legend(names, legend_colours, W - 300, H - 110);
    render::write_png(view.render(), (out / "phase_map.png").string());
    if (!quiet) std::printf("%s/sweep.csv, %s/phase_map.png\n", out.string().c_str(), out.string().c_str());
  });
  if (map_code) return map_code;
  const int contour_code = write_damping_contour(out, sweep, ax, az, cat, psi, quiet);
  return contour_code ? contour_code : write_montage(out, sweep, ax, az, cat, psi_text, palette, quiet);
}

// Filled contours of psi over the grid, labelled iso-lines, and the phase boundaries over them.
int write_damping_contour(const fs::path& out, const nlohmann::json& sweep, int ax, int az, const std::vector<int>& cat,
                          const std::vector<double>& psi, bool quiet) {
  const auto& axes = sweep["axes"];
  const int nx = static_cast<int>(axes[ax]["values"].size()), nz = static_cast<int>(axes[az]["values"].size());
  if (nx < 2 || nz < 2) return 0;  // contours need a plane
  double lo = 1e300, hi = -1e300;
  for (double v : psi)
    if (std::isfinite(v)) lo = std::min(lo, v), hi = std::max(hi, v);
  if (!(hi > lo)) return 0;
  // Levels in round steps, about 8 bands.
  const double raw = (hi - lo) / 8, p10 = std::pow(10.0, std::floor(std::log10(raw)));
  const double step = raw / p10 <= 1 ? p10 : raw / p10 <= 2 ? 2 * p10 : raw / p10 <= 5 ? 5 * p10 : 10 * p10;
  std::vector<double> levels;
  for (double l = std::floor(lo / step) * step; l <= hi + step * 1e-9; l += step) levels.push_back(l);
  levels.push_back(levels.back() + step);
  std::vector<double> filled = psi;  // missing points take the mean: contours need every node
  double mean = 0;
  int n = 0;
  for (double v : psi)
    if (std::isfinite(v)) mean += v, ++n;
  for (double& v : filled)
    if (!std::isfinite(v)) v = mean / n;
  return exit_code_of_drawing([&] {
    const int W = 1280, H = 800;
    render::HeadlessContext ctx(render::GlBackend::Egl, W, H);
    render::PlaneView view(ctx, {0, 0, double(nx), double(nz)}, {150, 110, W - 330, H - 90});
    const render::PlaneGrid nodes{nx, nz, 0.5, 0.5, 1, 1};
    view.add_filled_contours(nodes, filled, levels, render::ColourMap::Sequential);
    std::vector<double> inner(levels.begin() + 1, levels.end() - 1);
    const int font = std::max(10, static_cast<int>(std::min(view.px_per_m() / 6, 16.0)));
    view.add_iso_lines(nodes, filled, inner, {20, 20, 20}, font);
    // Phase boundaries: the edges between cells of different phases (cells [i, i+1] x [k, k+1]).
    for (int k = 0; k < nz; ++k)
      for (int i = 0; i < nx; ++i) {
        const int c = cat[static_cast<std::size_t>(k) * nx + i];
        if (i + 1 < nx && cat[static_cast<std::size_t>(k) * nx + i + 1] != c)
          view.add_polyline({i + 1.0, i + 1.0}, {double(k), k + 1.0}, {255, 255, 255}, 5);
        if (k + 1 < nz && cat[static_cast<std::size_t>(k + 1) * nx + i] != c)
          view.add_polyline({double(i), i + 1.0}, {k + 1.0, k + 1.0}, {255, 255, 255}, 5);
      }
    view.add_rectangle({0, 0, double(nx), double(nz)}, {40, 40, 40}, 1.5);
    label_grid(view, axes, ax, az, 1.0, 1.0, font);
    view.add_colour_bar(render::ColourMap::Sequential, levels.front(), levels.back(), "psi [-]", {W - 300, 160, W - 220, H - 140});
    view.add_text("Specific damping capacity psi; white lines: phase boundaries", 150, H - 50, 20, {20, 20, 20});
    render::write_png(view.render(), (out / "damping_contour.png").string());
    if (!quiet) std::printf("%s/damping_contour.png\n", out.string().c_str());
  });
}

// The paper's visual method: a snapshot per point, framed in its phase's colour, psi on it,
// the points placed on the (A, f) grid.
int write_montage(const fs::path& out, const nlohmann::json& sweep, int ax, int az, const std::vector<int>& cat,
                  const std::vector<std::string>& psi_text, const std::vector<render::Rgb>& palette, bool quiet) {
  const auto& axes = sweep["axes"];
  const int nx = static_cast<int>(axes[ax]["values"].size()), nz = static_cast<int>(axes[az]["values"].size());
  const int tw = 320, th = 180, border = 6;
  std::vector<render::Image> thumbs(cat.size());
  return exit_code_of_drawing([&] {
    {
      render::HeadlessContext ctx(render::GlBackend::Egl, tw, th);
      for (const auto& p : sweep["points"]) {
        const fs::path run_file = out / p["folder"].get<std::string>() / "run.h5";
        if (!fs::exists(run_file)) continue;
        const RunReader run(run_file.string());
        if (run.frames() == 0) continue;
        const int n = p["index"].get<int>();
        const int i0 = n / static_cast<int>(axes[1]["values"].size()), i1 = n % static_cast<int>(axes[1]["values"].size());
        const std::size_t cell = static_cast<std::size_t>(az == 0 ? i0 : i1) * nx + (ax == 0 ? i0 : i1);
        const Scene& sc = run.scene();
        render::SnapshotStyle st;
        st.box_width_m = sc.size_m.x;
        st.box_height_m = sc.size_m.z;
        st.travel_m = sc.driven() ? sc.amplitude_m : 0.0;
        render::SnapshotRenderer draw(ctx, st);
        const RunFrame f = run.frame(run.frames() - 1);
        std::vector<float> x(run.particles()), z(run.particles()), r(run.radius_m().begin(), run.radius_m().end());
        for (std::size_t k = 0; k < x.size(); ++k) x[k] = f.position[3 * k], z[k] = f.position[3 * k + 2];
        render::Image img = draw.draw(x, z, r, {}, f.box_z_m, "");
        const render::Rgb c = cat[cell] >= 0 ? palette[cat[cell]] : render::Rgb{255, 255, 255};
        for (int y = 0; y < th; ++y)
          for (int xx = 0; xx < tw; ++xx)
            if (y < border || y >= th - border || xx < border || xx >= tw - border) {
              unsigned char* px = &img.rgb[(static_cast<std::size_t>(y) * tw + xx) * 3];
              px[0] = c.r, px[1] = c.g, px[2] = c.b;
            }
        thumbs[cell] = std::move(img);
      }
    }
    const int W = 1600, H = 1000;
    render::HeadlessContext ctx(render::GlBackend::Egl, W, H);
    const double cw = 1.7, ch = 1.0;  // a thumbnail of 1.6 x 0.9 world units and its gap
    render::PlaneView view(ctx, {0, 0, nx * cw, nz * ch}, {150, 110, W - 60, H - 90});
    const int font = std::max(10, static_cast<int>(std::min(view.px_per_m() * 0.12, 18.0)));
    for (int k = 0; k < nz; ++k)
      for (int i = 0; i < nx; ++i) {
        const std::size_t cell = static_cast<std::size_t>(k) * nx + i;
        if (thumbs[cell].rgb.empty()) continue;
        view.add_image({i * cw + 0.05, k * ch + 0.05, i * cw + 1.65, k * ch + 0.95}, thumbs[cell]);
        if (!psi_text[cell].empty())
          view.add_text(psi_text[cell], static_cast<int>(view.px_x(i * cw + 0.15)), static_cast<int>(view.px_y(k * ch + 0.8)),
                        font, {20, 20, 20});
      }
    label_grid(view, axes, ax, az, cw, ch, font);
    view.add_text("Montage: the last frame of each point, framed in its phase's colour (legend: phase_map.png)", 150, H - 50, 20,
                  {20, 20, 20});
    render::write_png(view.render(), (out / "montage.png").string());
    if (!quiet) std::printf("%s/montage.png\n", out.string().c_str());
  });
}

struct SweepArgs {
  std::string sweep, out, cache_dir;
  int jobs = 0;
  bool quiet = false;
};

int sweep_command(const SweepArgs& a) {
  SweepSpec spec;
  try {
    spec = load_sweep(a.sweep);
  } catch (const SceneError& e) {
    std::fprintf(stderr, "rheomap sweep: %s\n", e.what());
    return 2;
  }
  const auto points = spec.points();
  const fs::path out = a.out;
  fs::create_directories(out);
  nlohmann::json sj;
  sj["base"] = spec.base_path;
  sj["set"] = spec.set;
  for (const auto& ax : spec.axes) sj["axes"].push_back({{"key", ax.key}, {"values", ax.values}});
  for (const auto& p : points) sj["points"].push_back({{"index", p.index}, {"folder", p.folder}, {"values", p.values}});
  write_json_atomically((out / "sweep.json").string(), sj);
  const std::string cache = a.cache_dir.empty() ? default_cache_dir() : a.cache_dir;
  // Settle the shared bed once, here, before the points start from it.
  {
    FillOptions fo;
    fo.cache_dir = cache;
    FillInfo info;
    try {
      initial_spheres(load_scene_file(spec.base_path, points.front().overrides), fo, info);
    } catch (const SceneError& e) {
      std::fprintf(stderr, "rheomap sweep: %s\n", e.what());
      return 2;
    }
  }
  const int jobs = a.jobs > 0 ? a.jobs : std::max(1u, std::thread::hardware_concurrency());
  std::vector<const SweepPoint*> todo;
  for (const auto& p : points)
    if (!point_done(out / p.folder)) todo.push_back(&p);
  const std::size_t skipped = points.size() - todo.size();
  std::map<pid_t, const SweepPoint*> running;
  std::size_t next = 0, done = 0, failed = 0;
  const auto t0 = std::chrono::steady_clock::now();
  auto report = [&] {
    if (a.quiet) return;
    const double el = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    const double eta = done ? el / done * (todo.size() - done) : 0;  // at the pace so far
    std::fprintf(stderr, "sweep: %zu done (%zu earlier), %zu running, %zu left, %s elapsed, ETA %s\n", done, skipped,
                 running.size(), todo.size() - done - running.size(), format_duration(el).c_str(),
                 done ? format_duration(eta).c_str() : "?");
  };
  while (done < todo.size()) {
    while (running.size() < static_cast<std::size_t>(jobs) && next < todo.size()) {
      const pid_t pid = start_point(spec, *todo[next], out, cache);
      if (pid < 0) {
        std::fprintf(stderr, "rheomap sweep: cannot start a run\n");
        return 3;
      }
      running[pid] = todo[next++];
    }
    int status = 0;
    const pid_t pid = ::waitpid(-1, &status, 0);
    if (pid < 0) break;
    if (!running.count(pid)) continue;
    if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
      ++failed;
      std::fprintf(stderr, "rheomap sweep: point %s failed (see its folder)\n", running[pid]->folder.c_str());
    }
    running.erase(pid);
    ++done;
    while (running.size() < static_cast<std::size_t>(jobs) && next < todo.size()) {
      const pid_t again = start_point(spec, *todo[next], out, cache);
      if (again < 0) break;
      running[again] = todo[next++];
    }
    report();
  }
  const int code = write_maps(out, a.quiet);
  return failed ? 3 : code;
}
}  // namespace

void add_sweep_commands(CLI::App& app) {
  auto a = std::make_shared<SweepArgs>();
  auto* cmd = app.add_subcommand("sweep", "Run a grid of scenes: DIR/pNNN/, sweep.csv, phase_map.png (resumable)");
  cmd->add_option("sweep", a->sweep, "Sweep file (TOML: base, [grid], [set])")->required();
  cmd->add_option("--out", a->out, "Sweep folder")->required();
  cmd->add_option("--jobs", a->jobs, "Points run at once (default: one per core)");
  cmd->add_option("--cache-dir", a->cache_dir, "Where settled fills are cached");
  cmd->add_flag("--quiet", a->quiet, "No progress lines");
  cmd->callback([a] { set_exit_code(sweep_command(*a)); });
  auto dir = std::make_shared<std::string>();
  auto quiet = std::make_shared<bool>(false);
  auto* map = app.add_subcommand("map", "Redraw a sweep's sweep.csv and phase_map.png from its summaries");
  map->add_option("dir", *dir, "Sweep folder")->required();
  map->add_flag("--quiet", *quiet, "Print nothing");
  map->callback([=] { set_exit_code(write_maps(*dir, *quiet)); });
}

}  // namespace rheomap
