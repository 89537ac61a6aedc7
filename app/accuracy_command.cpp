// rheomap accuracy SCENE.toml --out DIR: the scene over a ladder of stiffness scales and time
// steps (a sweep of their grid), each setting's psi, bed height and packing-fraction profile
// against the stiffest setting at the smallest step, and the reference's twin for psi's
// run-to-run spread; accuracy.csv, work_precision.png and the cheapest setting within the tolerance.
#include <cmath>
#include <cstdio>
#include <filesystem>

#include "app/commands.hpp"
#include "app/output_folder.hpp"
#include "app/point_process.hpp"
#include "maps/analysis/accuracy.hpp"
#include "maps/analysis/replica_pool.hpp"
#include "maps/figures/drawing_errors.hpp"
#include "maps/figures/work_precision_picture.hpp"
#include "maps/sweep/accuracy_ladder.hpp"
#include "maps/sweep/sweep_run.hpp"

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
  int replicas = 1;  // beds of the reference (its replicas measure psi's bed-to-bed spread)
};

int accuracy_command(AccuracyArgs a) {
  SweepSpec spec;
  std::size_t ladder = 0;
  double psi_floor = 0, scene_amplitude_m = 0, scene_frequency_hz = 0;
  try {
    const Scene scene = load_scene_file(a.scene, a.set);
    psi_floor = scene.run_control.psi_floor;
    scene_amplitude_m = scene.drive.amplitude_m, scene_frequency_hz = scene.drive.frequency_hz;
    if (a.stiffness.empty()) a.stiffness = default_stiffness_ladder(scene);
    spec = accuracy_study(a.scene, a.set, a.stiffness, a.step, a.twin, ladder);
  } catch (const SceneError& e) {
    std::fprintf(stderr, "rheomap accuracy: %s\n", e.what());
    return 2;
  }
  if (const std::string problem = output_folder_problem(a.out); !problem.empty()) {
    std::fprintf(stderr, "rheomap accuracy: --out %s\n", problem.c_str());
    return 2;
  }
  // The reference's replicas: the stiffest setting at the finest step, on other beds.
  SweepPoint* reference_point = nullptr;
  for (auto& p : spec.points) p.replicas = 1, p.replicate_multistable = false;  // one bed each, but
  for (std::size_t k = 0; k < ladder; ++k) {
    SweepPoint& p = spec.points[k];
    if (!reference_point || p.values[1] > reference_point->values[1] ||
        (p.values[1] == reference_point->values[1] && p.values[0] < reference_point->values[0]))
      reference_point = &p;
  }
  if (reference_point) reference_point->replicas = a.replicas, reference_point->replicate_multistable = false;
  bool report = true;
  const int code = run_sweep(spec, a.out, sweep_run_options(a.cache_dir, a.jobs, a.quiet), report);
  if (!report || code == 2) return code;
  std::vector<AccuracySetting> s;
  // A study here without its run files (a fresh clone) is judged again from what its table kept.
  const KeptProfiles kept = read_kept_profiles(fs::path(a.out) / "accuracy.csv");
  for (const auto& p : spec.points) {
    s.push_back(read_accuracy_setting(fs::path(a.out) / p.folder, p.values[1], p.values[0], kept));
    s.back().twin = s.size() > ladder;
  }
  for (const auto& x : s)
    if (x.failure == kNoProfile) {  // judged without it, the table and picture would be rewritten as failed
      std::fprintf(stderr, "rheomap accuracy: %s/%s: %s: the study is left as it is\n", a.out.c_str(), x.folder.c_str(), kNoProfile);
      return 3;
    }
  const int ref = accuracy_reference(s);
  if (ref < 0) {
    std::fprintf(stderr, "rheomap accuracy: no setting ran to the end (see %s/pNNN)\n", a.out.c_str());
    return 3;
  }
  compare_to_reference(s, ref);
  const auto pool = ReplicaPool::read(fs::path(a.out) / s[ref].folder);
  const AccuracyRule rule =
      judge_settings(s, ref, a.tol, psi_floor, pool ? static_cast<int>(pool->beds.size()) : 0, pool ? pool->psi_spread : 0.0);
  write_accuracy_csv(fs::path(a.out) / "accuracy.csv", s, ref);
  char point[96];
  std::snprintf(point, sizeof point, "A = %g mm, f = %g Hz", scene_amplitude_m * 1e3, scene_frequency_hz);
  const int drawn =
      exit_code_of_drawing([&] { draw_work_precision(fs::path(a.out) / "work_precision.png", s, ref, point, rule); });
  const int best = cheapest_within(s);
  if (!a.quiet) {
    std::printf("%-10s %-6s %10s %8s %8s %8s %8s %8s  %-10s %s\n", "stiffness", "step", "steps", "psi",
                "psi err", "h err",
                "phi err", "overlap", "verdict", "phase");
    for (const auto& x : s)
      if (!x.ok)
        std::printf("%-10g x%-5g failed: %s\n", x.stiffness_scale, x.step_scale, x.failure.c_str());
      else
        std::printf("%-10g x%-5g %10.3g %8.4f %7.1f%% %7.1f%% %7.1f%% %7.1f%%  %-10s %s%s\n", x.stiffness_scale, x.step_scale,
                    x.steps, x.psi, 100 * x.psi_error, 100 * x.height_error, 100 * x.profile_error, 100 * x.max_overlap_over_d,
                    verdict_name(x.verdict), phase_name(x.phase).c_str(),
                    &x == &s[ref] ? "  (reference)"
                    : x.twin      ? "  (the reference's twin)"
                                  : "");
    std::printf("psi's tolerance: max(%g %% of the reference's %.4g, %g) = %.4g\n", 100 * a.tol, s[ref].psi, psi_floor,
                rule.psi_tolerance);
    if (rule.bed_spread >= 0)
      std::printf("psi's bed-to-bed spread at the reference: %.3g (standard deviation, %s)%s\n", rule.bed_spread,
                  pool && pool->beds.size() >= 2 ? (std::to_string(rule.spread_beds) + " beds: its replicas").c_str()
                                                 : "from its twin at 1.02 x its step: one difference of two beds",
                  rule.resolved() ? ": within the tolerance, the comparisons are resolved"
                                  : ": ABOVE the tolerance, every comparison is unresolved (no single run can show a "
                                    "setting within or outside it)");
    else
      std::printf("psi's bed-to-bed spread: not measured (no twin, no replicas): the comparisons assume it is small\n");
    if (best >= 0)
      std::printf(
          "cheapest within (psi to the tolerance, height and profile to %g %%, same phase): stiffness_scale = %g, "
          "step_scale = %g (%.3g steps%s)\n",
          100 * a.tol, s[best].stiffness_scale, s[best].step_scale, s[best].steps,
          s[best].cpu_s >= 0 ? (", " + std::to_string(std::lround(s[best].cpu_s)) + " s of CPU").c_str() : "");
    else
      std::printf("no setting is within: %s\n", rule.resolved() ? "every one misses" : "the point is unresolved");
    std::printf("%s/accuracy.csv, %s/work_precision.png\n", a.out.c_str(), a.out.c_str());
  }
  return code ? code : drawn;
}
}  // namespace

void add_accuracy_command(CLI::App& app) {
  auto a = std::make_shared<AccuracyArgs>();
  auto* cmd =
      app.add_subcommand("accuracy", "Error against the steps run: the scene over a ladder of stiffness scales and time steps");
  cmd->add_option("scene", a->scene, "Scene file (TOML)")->required()->check(CLI::ExistingFile);
  cmd->add_option("--out", a->out, "Study folder: pNNN/ per setting, accuracy.csv, work_precision.png")->required();
  cmd->add_option("--tol", a->tol, "Tolerance on the relative errors in psi, bed height and profile (default 0.03)")
      ->check(CLI::PositiveNumber);
  cmd->add_option("--stiffness", a->stiffness,
                  "Stiffness scales of the ladder (default: 0.5, 1 and 2 x the scene's automatic scale; "
                  "0.25, 0.5 and 1 x where 2 x would pass the real moduli)")
      ->delimiter(',');
  cmd->add_option("--step", a->step, "Time-step multipliers of the ladder, numerics.step_scale (default 2,1,0.5)")
      ->delimiter(',');
  cmd->add_option("--set", a->set, "Override a scene key for every setting: section.key=value");
  cmd->add_option("--jobs", a->jobs, "Settings run at once (default: one per core)");
  cmd->add_option("--cache-dir", a->cache_dir, "Where settled fills are cached");
  cmd->add_flag("--quiet", a->quiet, "Print nothing but errors");
  char twin_help[200];
  std::snprintf(twin_help, sizeof twin_help,
                "Skip the reference's twin (the reference again at %g x its step, whose "
                "distance from the reference is psi's run-to-run spread)",
                kTwinStepFactor);
  cmd->add_flag("!--no-twin", a->twin, twin_help);
  cmd->add_option("--replicas", a->replicas,
                  "Beds of the reference setting (1-1000, default 1): their psi's standard deviation is the bed-to-bed "
                  "spread the comparisons are judged against (else the twin's distance)")
      ->check(CLI::Range(1, 1000));
  cmd->callback([a] { set_exit_code(accuracy_command(*a)); });
}

}  // namespace rheomap
