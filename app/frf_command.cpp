// rheomap frf SCENE.toml --out DIR --from HZ --to HZ: the host's frequency response. The scene's
// host (its [host] section) is run at each frequency (a sweep of drive.frequency_hz, one point
// folder each); each run's steady amplitude and lag with their intervals (maps/analysis/
// host_response.hpp), the empty host's and the rigid added mass's exact response beside them, the
// peak, the effective damping ratio and the resonance shift: frf.csv, frf.json, frf.png.
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <string>

#include "app/commands.hpp"
#include "app/output_folder.hpp"
#include "app/point_process.hpp"
#include "maps/analysis/host_response.hpp"
#include "maps/figures/drawing_errors.hpp"
#include "maps/figures/frf_picture.hpp"
#include "maps/sweep/sweep_run.hpp"
#include "render/image.hpp"
#include "sim/run_file.hpp"

namespace rheomap {
namespace fs = std::filesystem;
namespace {

struct FrfArgs {
  std::string scene, out, cache_dir;
  std::vector<std::string> set;
  double from_hz = 0, to_hz = 0;
  int points = 9, jobs = 0;
  bool quiet = false;
};

int frf_command(const FrfArgs& a) {
  SweepSpec spec;
  HostSpec host;
  try {
    if (!(a.from_hz > 0 && a.to_hz > a.from_hz)) throw SceneError("--from and --to: 0 < from < to (Hz)");
    if (a.points < 2) throw SceneError("--points: at least 2");
    const Scene scene = load_scene_file(a.scene, a.set);
    if (!scene.host.present())
      throw SceneError(a.scene + ": host.mass_kg: no host; rheomap frf needs a [host] section (docs/scene.md)");
    if (scene.drive.record_cycles < 1)
      throw SceneError(a.scene + ": drive.record_cycles: each frequency's bed is analysed too (its phase, its damping): "
                                 "record at least 1 cycle");
    host = scene.host;
    spec.source = a.scene + " (frequency response)";
    spec.base_path = fs::absolute(a.scene).lexically_normal().string();
    std::vector<double> f;
    for (int k = 0; k < a.points; ++k) f.push_back(a.from_hz + (a.to_hz - a.from_hz) * k / (a.points - 1));
    spec.axes = {{"drive.frequency_hz", f, {}}};
    spec.set = a.set;
    expand_sweep(spec);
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
  std::vector<MeasuredResponse> measured;
  double particle_mass_kg = 0;
  for (const auto& p : spec.points) {
    try {
      const RunReader run(run_file_path((fs::path(a.out) / p.folder).string()).string());
      measured.push_back(measure_host_response(run));
      particle_mass_kg = run.total_mass_kg();
    } catch (const h5::Error& e) {
      std::fprintf(stderr, "rheomap frf: %s (left out)\n", e.what());
    }
  }
  if (measured.empty()) {
    std::fprintf(stderr, "rheomap frf: no frequency ran to the end (see %s/pNNN)\n", a.out.c_str());
    return 3;
  }
  const FrequencyResponse r = frequency_response(host, particle_mass_kg, measured);
  r.write_csv((fs::path(a.out) / "frf.csv").string());
  r.write_json((fs::path(a.out) / "frf.json").string());
  const int drawn = exit_code_of_drawing([&] { write_png(frf_picture(r), (fs::path(a.out) / "frf.png").string()); });
  if (!a.quiet) {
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
                  1e3 * steady_response(host, host.mass_kg + particle_mass_kg, q.frequency_hz).amplitude_m,
                  q.stationary ? "" : "  (not stationary)");
    std::printf("peak %.4g mm at %.4g Hz (empty host %.4g Hz, bed as rigid mass %.4g Hz); effective damping ratio %.3g from "
                "the peak",
                1e3 * r.peak_amplitude_m, r.peak_hz, r.empty_hz, r.rigid_hz, r.zeta_from_peak);
    if (r.zeta_half_power) std::printf(", %.3g from the half-power band", *r.zeta_half_power);
    std::printf(" (the empty host's: %.3g)\n%s/frf.csv, frf.json, frf.png\n", host.damping_ratio, a.out.c_str());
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
  cmd->add_option("--jobs", a->jobs, "Frequencies run at once (default: one per core)");
  cmd->add_option("--cache-dir", a->cache_dir, "Where settled fills are cached");
  cmd->add_flag("--quiet", a->quiet, "Print nothing but errors");
  cmd->callback([a] { set_exit_code(frf_command(*a)); });
}

}  // namespace rheomap
