// rheomap frf SCENE.toml --out DIR --from HZ --to HZ: the host's frequency response. The scene's
// host (its [host] section) is run at each frequency (a sweep of drive.frequency_hz, one point
// folder each); each run's steady amplitude and lag with their intervals, as its analysis wrote
// them into its summary.json (maps/analysis/host_response.hpp), the empty host's and the rigid added mass's exact response beside them, the
// peak, the effective damping ratio and the resonance shift: frf.csv, frf.json, frf.png.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>

#include "app/commands.hpp"
#include "app/output_folder.hpp"
#include "app/point_process.hpp"
#include "maps/analysis/host_response.hpp"
#include "maps/analysis/run_summary.hpp"
#include "maps/figures/drawing_errors.hpp"
#include "maps/figures/frf_picture.hpp"
#include "maps/sweep/sweep_run.hpp"
#include "render/image.hpp"

namespace rheomap {
namespace fs = std::filesystem;
namespace {

struct FrfArgs {
  std::string scene, out, cache_dir;
  std::vector<std::string> set;
  std::vector<std::string> design;  // "key=v1,v2,...": the designs compared, every combination
  double from_hz = 0, to_hz = 0;
  int points = 9, jobs = 0;
  bool quiet = false;
};

// "particles.count=20,30,40" (numbers) or "particles.material=steel,glass" (words) as an axis.
SweepAxis design_axis(const std::string& text) {
  const auto eq = text.find('=');
  if (eq == std::string::npos || eq == 0 || eq + 1 == text.size())
    throw SceneError("--design " + text + ": expected KEY=V1,V2,... (a scene key and the values compared)");
  SweepAxis a{text.substr(0, eq), {}, {}};
  if (a.key == "drive.frequency_hz") throw SceneError("--design drive.frequency_hz: the frequencies are --from, --to, --points");
  if (a.key.starts_with("host."))  // every design's response is read against one host's
    throw SceneError("--design " + a.key + ": the designs are of the damper on one host; run frf once per host");
  std::vector<std::string> words;
  for (std::size_t at = eq + 1; at <= text.size();) {
    const std::size_t comma = std::min(text.find(',', at), text.size());
    words.push_back(text.substr(at, comma - at));
    at = comma + 1;
  }
  bool numbers = true;
  for (const auto& w : words) {
    char* end = nullptr;
    const double v = std::strtod(w.c_str(), &end);
    numbers = numbers && !w.empty() && end == w.c_str() + w.size() && std::isfinite(v);
    a.values.push_back(numbers ? v : 0.0);
  }
  if (!numbers) {
    a.values.clear();
    for (const auto& w : words) {
      if (w.empty()) throw SceneError("--design " + text + ": an empty value");
      a.values.push_back(static_cast<double>(a.labels.size())), a.labels.push_back(w);
    }
  }
  return a;
}

// A design's name in the tables: "particles.count = 30, particles.diameter_m = 0.002".
std::string design_name(const SweepSpec& spec, const SweepPoint& p, std::size_t design_axes) {
  std::string name;
  for (std::size_t k = 0; k < design_axes; ++k) {
    const SweepAxis& a = spec.axes[k];
    char v[32];
    std::snprintf(v, sizeof v, "%g", p.values[k]);
    name += (k ? ", " : "") + a.key + " = " + (a.labels.empty() ? std::string(v) : a.labels[static_cast<std::size_t>(p.values[k])]);
  }
  return name;
}

// Each frequency's steady response beside the exact ones, then the peak and the damping ratios.
void print_response(const FrequencyResponse& r, const std::string& design) {
  const HostSpec& host = r.host;
  if (!design.empty()) std::printf("\n%s:\n", design.c_str());
  std::printf("%10s %14s %12s %10s %10s %8s  %s\n", "f [Hz]", "X [mm]", "+- [mm]", "lag [deg]", "+- [deg]", "cycles",
              "X empty / rigid mass [mm]");
  auto interval = [](double hw, double scale) {  // "-": too few stationary cycles for one
    char b[32];
    if (hw < 0) return std::string("-");
    std::snprintf(b, sizeof b, "%.2g", hw * scale);
    return std::string(b);
  };
  for (const auto& q : r.points)
    std::printf("%10.4g %14.5g %12s %10.2f %10s %4d-%-3d  %.5g / %.5g%s\n", q.frequency_hz, 1e3 * q.amplitude_m,
                interval(q.amplitude_half_width_m, 1e3).c_str(), q.lag_rad * 180 / M_PI,
                interval(q.lag_half_width_rad, 180 / M_PI).c_str(), q.warm_up_cycles, q.cycles,
                1e3 * steady_response(host, host.mass_kg, q.frequency_hz).amplitude_m,
                1e3 * steady_response(host, host.mass_kg + r.particle_mass_kg, q.frequency_hz).amplitude_m,
                q.stationary ? "" : "  (not stationary)");
  std::printf("peak %.4g mm at %.4g Hz (empty host %.4g Hz, bed as rigid mass %.4g Hz); effective damping ratio %.3g from "
              "the peak",
              1e3 * r.peak_amplitude_m, r.peak_hz, r.empty_hz, r.rigid_hz, r.zeta_from_peak);
  if (r.zeta_half_power) std::printf(", %.3g from the half-power band", *r.zeta_half_power);
  std::printf(" (the empty host's: %.3g)\n", host.damping_ratio);
}

// The designs by the peak their particles' motion takes off, against the same mass held rigid.
void print_design_ranking(const std::vector<DesignResponse>& designs, const std::vector<int>& order, const std::string& out) {
  std::printf("\nrank  %-44s %10s %14s %16s %12s %8s\n", "design", "peak [Hz]", "peak X [mm]", "rigid mass [mm]",
              "reduction", "zeta");
  int rank = 0;
  for (int d : order) {
    const FrequencyResponse& r = designs[d].response;
    if (r.points.empty()) {
      std::printf("%4d  %-44s  (no frequency ran to the end)\n", ++rank, designs[d].name.c_str());
      continue;
    }
    char reduction[48];
    if (r.peak_half_width_m >= 0)
      std::snprintf(reduction, sizeof reduction, "%.1f +- %.2g %%", 100 * r.reduction_vs_rigid(), 100 * r.peak_half_width_m / r.rigid_peak_m);
    else
      std::snprintf(reduction, sizeof reduction, "%.1f %%", 100 * r.reduction_vs_rigid());
    std::printf("%4d  %-44s %10.4g %14.4g %16.4g %12s %8.3g\n", ++rank, designs[d].name.c_str(), r.peak_hz,
                1e3 * r.peak_amplitude_m, 1e3 * r.rigid_peak_m, reduction, r.zeta_from_peak);
  }
  std::printf("reduction: 1 - peak X / the peak of the same mass held rigid (the damping a design buys beyond its mass)\n"
              "%s/designs.csv, frf_dNN.csv, frf_dNN.json, frf.png\n",
              out.c_str());
}

int frf_command(const FrfArgs& a) {
  SweepSpec spec;
  std::size_t design_axes = 0;
  try {
    if (!(a.from_hz > 0 && a.to_hz > a.from_hz)) throw SceneError("--from and --to: 0 < from < to (Hz)");
    if (a.points < 2) throw SceneError("--points: at least 2");
    spec.source = a.scene + " (frequency response)";
    spec.base_path = fs::absolute(a.scene).lexically_normal().string();
    std::vector<double> f;
    for (int k = 0; k < a.points; ++k) f.push_back(a.from_hz + (a.to_hz - a.from_hz) * k / (a.points - 1));
    for (const auto& d : a.design) spec.axes.push_back(design_axis(d));
    design_axes = spec.axes.size();
    spec.axes.push_back({"drive.frequency_hz", f, {}});  // the last axis: each design's frequencies together
    spec.set = a.set;
    expand_sweep(spec);  // every design's scene loaded and checked: a bad key or value is named here
    for (std::size_t p = 0; p < spec.points.size(); p += a.points) {  // each design's scene, as it will run
      const Scene scene = load_scene_file(a.scene, spec.points[p].overrides);
      const std::string which = design_axes ? a.scene + ": " + design_name(spec, spec.points[p], design_axes) : a.scene;
      if (!scene.host.present())
        throw SceneError(which + ": host.mass_kg: no host; rheomap frf needs a [host] section (docs/scene.md)");
      if (scene.drive.record_cycles < 1)
        throw SceneError(which + ": drive.record_cycles: each frequency's bed is analysed too (its phase, its damping): "
                                 "record at least 1 cycle");
    }
  } catch (const SceneError& e) {
    std::fprintf(stderr, "rheomap frf: %s\n", e.what());
    return 2;
  }
  if (const std::string problem = output_folder_problem(a.out); !problem.empty()) {
    std::fprintf(stderr, "rheomap frf: --out %s\n", problem.c_str());
    return 2;
  }
  bool report = true;
  const int code = run_sweep(spec, a.out, sweep_run_options(a.cache_dir, a.jobs, a.quiet), report);
  if (!report || code == 2) return code;
  // Each design's frequencies are a block of --points consecutive points (the last axis varies fastest).
  std::vector<DesignResponse> designs;
  for (std::size_t first = 0; first < spec.points.size(); first += a.points) {
    std::vector<MeasuredResponse> measured;
    double particle_mass_kg = 0;
    for (std::size_t k = first; k < first + a.points; ++k) {  // from each run's summary: no run file needed
      const fs::path dir = fs::path(a.out) / spec.points[k].folder;
      const auto summary = RunSummary::read(RunSummary::in(dir));
      const auto response = summary ? summary->host_response() : std::nullopt;
      if (!response) {
        std::fprintf(stderr, "rheomap frf: %s: no host response in its summary (left out; `rheomap analyze %s` measures it "
                             "from its run.h5)\n", dir.c_str(), dir.c_str());
        continue;
      }
      measured.push_back(*response);
      particle_mass_kg = summary->total_mass_kg().value_or(0);
    }
    const Scene scene = load_scene_file(a.scene, spec.points[first].overrides);  // its host, designed or not
    designs.push_back({design_axes ? design_name(spec, spec.points[first], design_axes) : "",
                       frequency_response(scene.host, particle_mass_kg, std::move(measured))});
  }
  int drawn = 0;
  for (std::size_t d = 0; d < designs.size(); ++d) {
    const FrequencyResponse& r = designs[d].response;
    if (r.points.empty()) continue;
    char stem[32] = "frf";  // one design: frf.*; several: frf_d00.* ...
    if (design_axes) std::snprintf(stem, sizeof stem, "frf_d%02zu", d);
    r.write_csv((fs::path(a.out) / (std::string(stem) + ".csv")).string());
    r.write_json((fs::path(a.out) / (std::string(stem) + ".json")).string());
    if (!design_axes)
      drawn = exit_code_of_drawing([&] { write_png(frf_picture(r), (fs::path(a.out) / "frf.png").string()); });
    if (!a.quiet) print_response(r, designs[d].name);
  }
  if (std::all_of(designs.begin(), designs.end(), [](const auto& d) { return d.response.points.empty(); })) {
    std::fprintf(stderr, "rheomap frf: no frequency ran to the end (see %s/pNNN)\n", a.out.c_str());
    return 3;
  }
  if (design_axes) {  // the designs compared: ranked by what their particles take off the peak
    const std::vector<int> order = ranked_by_reduction(designs);
    write_design_ranking((fs::path(a.out) / "designs.csv").string(), designs, order);
    drawn = exit_code_of_drawing([&] { write_png(frf_designs_picture(designs), (fs::path(a.out) / "frf.png").string()); });
    if (!a.quiet) print_design_ranking(designs, order, a.out);
  } else if (!a.quiet) {
    std::printf("%s/frf.csv, frf.json, frf.png\n", a.out.c_str());
  }
  return code ? code : drawn;
}

}  // namespace

void add_frf_command(CLI::App& app) {
  auto a = std::make_shared<FrfArgs>();
  auto* cmd = app.add_subcommand("frf", "The host's frequency response: the scene's [host] run at each frequency");
  cmd->add_option("scene", a->scene, "Scene file with a [host] section (TOML)")->required()->check(CLI::ExistingFile);
  cmd->add_option("--out", a->out, "Folder: pNNN/ per frequency, frf.csv, frf.json, frf.png")->required();
  cmd->add_option("--from", a->from_hz, "Lowest frequency (Hz)")->required();
  cmd->add_option("--to", a->to_hz, "Highest frequency (Hz)")->required();
  cmd->add_option("--points", a->points, "Frequencies, evenly spaced from --from to --to (default 9)");
  cmd->add_option("--set", a->set, "Override a scene key at every frequency: section.key=value");
  cmd->add_option("--design", a->design,
                  "Designs compared on the host: KEY=V1,V2,... (repeat for a grid), each run over the frequencies; "
                  "ranked by the peak reduction against the same mass held rigid (designs.csv)");
  cmd->add_option("--jobs", a->jobs, "Frequencies run at once (default: one per core)");
  cmd->add_option("--cache-dir", a->cache_dir, "Where settled fills are cached");
  cmd->add_flag("--quiet", a->quiet, "Print nothing but errors");
  cmd->callback([a] { set_exit_code(frf_command(*a)); });
}

}  // namespace rheomap
