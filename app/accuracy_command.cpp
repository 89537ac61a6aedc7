// rheomap accuracy SCENE.toml --out DIR: the scene over a ladder of stiffness scales and time
// steps (a sweep of their grid), each setting's psi, bed height and packing-fraction profile
// against the stiffest setting at the smallest step, and the reference's twin for psi's
// run-to-run spread; accuracy.csv, work_precision.png and the cheapest setting within the tolerance.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "accuracy.hpp"
#include "chart.hpp"
#include "commands.hpp"
#include "drawing_errors.hpp"
#include "h5.hpp"
#include "headless_context.hpp"
#include "image.hpp"
#include "sweep_run.hpp"
#include "time_step.hpp"

namespace rheomap {
namespace fs = std::filesystem;
namespace {

struct AccuracyArgs {
  std::string scene, out, cache_dir;
  std::vector<std::string> set;
  std::vector<double> stiffness;  // empty: half, one and two times the scene's automatic scale (documented in --help)
  std::vector<double> step{2.0, 1.0, 0.5};
  double tol = 0.03;
  int jobs = 0;
  bool quiet = false;
  bool twin = true;  // run the reference's twin, for psi's run-to-run spread
};

// One setting's measurements from its summary and fields.
AccuracySetting read_setting(const fs::path& dir, double stiffness, double step) {
  AccuracySetting a;
  a.stiffness_scale = stiffness, a.step_scale = step, a.folder = dir.filename().string();
  std::ifstream in(dir / "summary.json");
  if (!in) {
    a.failure = "no summary.json";
    return a;
  }
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(in);
  } catch (const std::exception&) {
    return a;
  }
  if (j.value("status", "") == "failed") {
    a.failure = j.value("error", "failed");
    a.max_overlap_over_d = j.value("max_overlap_over_d", 0.0);
    return a;
  }
  if (!j.contains("phase") || !j["specific_damping_capacity"].is_number()) {
    a.failure = "not analysed (no phase or psi in summary.json)";
    return a;
  }
  a.psi = j["specific_damping_capacity"];
  const auto& de = j["damping"]["dissipated_per_cycle_J"];
  const double mean = de.value("mean", 0.0), spread = de.value("spread", 0.0), cycles = de.value("cycles", 1.0);
  a.psi_standard_error = mean != 0 ? std::fabs(a.psi) * spread / std::fabs(mean) / std::sqrt(cycles) : 0;
  a.phase = j["phase"];
  a.wall_s = j.value("drive_wall_s", j.value("wall_s", 0.0)), a.dt_s = j.value("dt_s", 0.0);  // settling is cached: not a cost per run
  a.max_overlap_over_d = j.value("max_overlap_over_d", 0.0), a.residual = j.value("energy_balance_residual", 0.0);
  try {
    h5::Handle f = h5::open_file_read((dir / "fields.h5").string());
    a.phi_profile = h5::read_doubles(f, "profiles/packing_fraction");
    a.mean_height_m = profile_centroid_m(a.phi_profile, h5::read_double_attribute(f, "dz_m"));
  } catch (const h5::Error&) {
    return a;
  }
  a.ok = true;
  return a;
}

void write_csv(const fs::path& file, const std::vector<AccuracySetting>& s, int ref) {
  std::ofstream csv(file.string() + ".tmp");
  csv << "stiffness_scale,step_scale,dt_s,wall_s,psi,psi_standard_error,psi_error,mean_height_mm,height_error,"
         "profile_error,phase,phase_changed,max_overlap_over_d,energy_balance_residual,folder,role\n";
  for (const auto& x : s) {
    const char* role = x.twin ? "twin" : &x == &s[ref] ? "reference" : "ladder";
    char b[512];
    std::snprintf(b, sizeof b, "%g,%g,%.6g,%.4g,%.6g,%.3g,%.4g,%.5g,%.4g,%.4g,%s,%s,%.4g,%.3g,%s,%s\n", x.stiffness_scale,
                  x.step_scale, x.dt_s, x.wall_s, x.psi, x.psi_standard_error, x.psi_error, 1e3 * x.mean_height_m,
                  x.height_error, x.profile_error, x.ok ? x.phase.c_str() : "failed", x.phase_changed ? "yes" : "no",
                  x.max_overlap_over_d, x.residual, x.folder.c_str(), role);
    csv << b;
  }
  csv.close();
  fs::rename(file.string() + ".tmp", file);
}

// Error against run time, one curve per knob through the reference's neighbours, the rest grey.
void draw_work_precision(const fs::path& file, const std::vector<AccuracySetting>& s, int ref) {
  const double stiff = s[ref].stiffness_scale, fine = s[ref].step_scale;
  std::vector<render::Image> panels;
  for (int panel = 0; panel < 2; ++panel) {
    auto error = [&](const AccuracySetting& x) { return panel == 0 ? x.psi_error : x.profile_error; };
    char a[64], b[64];
    std::snprintf(a, sizeof a, "step (stiffness %.3g)", stiff);
    std::snprintf(b, sizeof b, "stiffness (step x%g)", fine);
    render::PointSeries steps{a, {}, {}, {}, {31, 119, 180}};
    render::PointSeries stiffs{b, {}, {}, {}, {214, 39, 40}};
    render::PointSeries rest{"other settings", {}, {}, {}, {150, 150, 150}, false};
    render::PointSeries twin{"reference's twin", {}, {}, {}, {44, 160, 44}, false};
    for (const auto& x : s) {
      if (!x.ok || !(error(x) > 0)) continue;  // a log axis has no 0 (the reference, against itself)
      char label[32];
      if (x.twin) {
        std::snprintf(label, sizeof label, "twin x%g", x.step_scale);
        twin.x.push_back(x.wall_s), twin.y.push_back(error(x)), twin.labels.push_back(label);
      } else if (x.stiffness_scale == stiff) {
        std::snprintf(label, sizeof label, "x%g", x.step_scale);
        steps.x.push_back(x.wall_s), steps.y.push_back(error(x)), steps.labels.push_back(label);
      } else if (x.step_scale == fine) {
        std::snprintf(label, sizeof label, "%.3g", x.stiffness_scale);  // automatic scales have many digits
        stiffs.x.push_back(x.wall_s), stiffs.y.push_back(error(x)), stiffs.labels.push_back(label);
      } else {
        rest.x.push_back(x.wall_s), rest.y.push_back(error(x));
      }
    }
    // A series with no point would stand in the legend for nothing drawn.
    std::vector<render::PointSeries> drawn;
    for (auto* series : {&steps, &stiffs, &rest, &twin})
      if (!series->x.empty()) drawn.push_back(std::move(*series));
    render::HeadlessContext ctx(render::GlBackend::Egl, 1000, 640);
    panels.push_back(render::draw_log_log(
        ctx, panel == 0 ? "Relative error in psi against run time (the reference, error 0, not drawn)"
                        : "Error in the packing-fraction profile phi(z) (rms / peak)",
        "log10 wall time [s]", panel == 0 ? "log10 psi error" : "log10 phi error",
        drawn));
  }
  render::write_png(render::tile(panels, 2), file.string());
}

// Half, one and two times the automatic stiffness scale, or a quarter, a half and one where twice is beyond the real moduli.
std::vector<double> default_stiffness_ladder(const Scene& s) {
  const double a = automatic_stiffness_scale(s, drive_impact_speed_m_s(s));
  return 2 * a <= 1 ? std::vector<double>{a / 2, a, 2 * a} : std::vector<double>{a / 4, a / 2, a};
}

int accuracy_command(AccuracyArgs a) {
  try {
    if (a.stiffness.empty()) a.stiffness = default_stiffness_ladder(load_scene_file(a.scene, a.set));
    for (double k : a.stiffness)
      if (!(k > 0 && k <= 1)) throw SceneError("--stiffness: every scale must be in (0, 1], got " + std::to_string(k));
    for (double k : a.step)
      if (!(k > 0 && k <= 10)) throw SceneError("--step: every multiplier must be in (0, 10], got " + std::to_string(k));
  } catch (const SceneError& e) {
    std::fprintf(stderr, "rheomap accuracy: %s\n", e.what());
    return 2;
  }
  SweepSpec spec;
  spec.source = a.scene + " (accuracy ladder)";
  spec.base_path = fs::absolute(a.scene).lexically_normal().string();
  spec.axes = {{"numerics.step_scale", a.step, {}}, {"numerics.stiffness_scale", a.stiffness, {}}};
  spec.set = a.set;
  spec.set.push_back("output.analyze=true");
  try {
    if (a.stiffness.empty() || a.step.empty()) throw SceneError(a.scene + ": the ladders need at least one value each");
    expand_sweep(spec);
  } catch (const SceneError& e) {
    std::fprintf(stderr, "rheomap accuracy: %s\n", e.what());
    return 2;
  }
  const std::size_t ladder = spec.points.size();
  if (a.twin) {
    // The ladder's reference (stiffest, then finest) once more at kTwinStepFactor x its step.
    const double stiff = *std::max_element(a.stiffness.begin(), a.stiffness.end());
    const double fine = *std::min_element(a.step.begin(), a.step.end());
    SweepSpec t;
    t.source = spec.source + " (the reference's twin)";
    t.base_path = spec.base_path;
    t.axes = {{"numerics.step_scale", {fine * kTwinStepFactor}, {}}, {"numerics.stiffness_scale", {stiff}, {}}};
    t.set = spec.set;
    try {
      expand_sweep(t);
    } catch (const SceneError& e) {
      std::fprintf(stderr, "rheomap accuracy: %s\n", e.what());
      return 2;
    }
    SweepPoint p = t.points.front();
    p.index = static_cast<int>(ladder);
    p.folder = point_folder(ladder);
    spec.points.push_back(p);
  }
  bool report = true;
  const int code = run_sweep(spec, a.out, {a.cache_dir, a.jobs, a.quiet}, report);
  if (!report || code == 2) return code;
  std::vector<AccuracySetting> s;
  for (const auto& p : spec.points) {
    s.push_back(read_setting(fs::path(a.out) / p.folder, p.values[1], p.values[0]));
    s.back().twin = s.size() > ladder;
  }
  const int ref = accuracy_reference(s);
  if (ref < 0) {
    std::fprintf(stderr, "rheomap accuracy: no setting ran to the end (see %s/pNNN)\n", a.out.c_str());
    return 3;
  }
  compare_to_reference(s, ref);
  write_csv(fs::path(a.out) / "accuracy.csv", s, ref);
  const int drawn = exit_code_of_drawing([&] { draw_work_precision(fs::path(a.out) / "work_precision.png", s, ref); });
  const int best = cheapest_within(s, a.tol);
  if (!a.quiet) {
    std::printf("%-10s %-6s %10s %8s %8s %8s %8s %8s  %s\n", "stiffness", "step", "wall [s]", "psi", "psi err", "h err",
                "phi err", "overlap", "phase");
    for (const auto& x : s)
      if (!x.ok)
        std::printf("%-10g x%-5g failed: %s\n", x.stiffness_scale, x.step_scale, x.failure.c_str());
      else
        std::printf("%-10g x%-5g %10.1f %8.3f %7.1f%% %7.1f%% %7.1f%% %7.1f%%  %s%s\n", x.stiffness_scale, x.step_scale, x.wall_s,
                    x.psi, 100 * x.psi_error, 100 * x.height_error, 100 * x.profile_error, 100 * x.max_overlap_over_d,
                    x.phase.c_str(), &x == &s[ref] ? "  (reference)" : x.twin ? "  (the reference's twin)" : "");
    std::printf("psi's own standard error over the recorded cycles at the reference: %.1f %%\n",
                100 * s[ref].psi_standard_error / std::fabs(s[ref].psi));
    const double spread = run_to_run_spread(s);
    if (spread >= 0) {
      std::printf("psi's run-to-run spread (the reference against its twin at %g x its step): %.1f %% (errors below it are "
                  "the bed's chaos, not the numerics)\n", kTwinStepFactor, 100 * spread);
      if (spread > a.tol)
        std::printf("the spread exceeds the tolerance (%g %%): no single run can show a setting within it; record more "
                    "cycles (drive.record_cycles) or compare the settings' psi over several seeds\n", 100 * a.tol);
    }
    std::printf("cheapest within %g %% (psi, height, profile; same phase): stiffness_scale = %g, step_scale = %g (%.1f s)\n",
                100 * a.tol, s[best].stiffness_scale, s[best].step_scale, s[best].wall_s);
    std::printf("%s/accuracy.csv, %s/work_precision.png\n", a.out.c_str(), a.out.c_str());
  }
  return code ? code : drawn;
}
}  // namespace

void add_accuracy_command(CLI::App& app) {
  auto a = std::make_shared<AccuracyArgs>();
  auto* cmd = app.add_subcommand("accuracy", "Error against run time: the scene over a ladder of stiffness scales and time steps");
  cmd->add_option("scene", a->scene, "Scene file (TOML)")->required()->check(CLI::ExistingFile);
  cmd->add_option("--out", a->out, "Study folder: pNNN/ per setting, accuracy.csv, work_precision.png")->required();
  cmd->add_option("--tol", a->tol, "Tolerance on the relative errors in psi, bed height and profile (default 0.03)")
      ->check(CLI::PositiveNumber);
  cmd->add_option("--stiffness", a->stiffness, "Stiffness scales of the ladder (default: 0.5, 1 and 2 x the scene's automatic scale; "
                  "0.25, 0.5 and 1 x where 2 x would pass the real moduli)")->delimiter(',');
  cmd->add_option("--step", a->step, "Time-step multipliers of the ladder, numerics.step_scale (default 2,1,0.5)")->delimiter(',');
  cmd->add_option("--set", a->set, "Override a scene key for every setting: section.key=value");
  cmd->add_option("--jobs", a->jobs, "Settings run at once (default: one per core)");
  cmd->add_option("--cache-dir", a->cache_dir, "Where settled fills are cached");
  cmd->add_flag("--quiet", a->quiet, "Print nothing but errors");
  char twin_help[200];
  std::snprintf(twin_help, sizeof twin_help, "Skip the reference's twin (the reference again at %g x its step, whose "
                "distance from the reference is psi's run-to-run spread)", kTwinStepFactor);
  cmd->add_flag("!--no-twin", a->twin, twin_help);
  cmd->callback([a] { set_exit_code(accuracy_command(*a)); });
}

}  // namespace rheomap
