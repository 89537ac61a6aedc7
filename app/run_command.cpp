// rheomap run SCENE.toml --out DIR [--set k=v ...]

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <iostream>

#include "app/analyze_command.hpp"
#include "app/commands.hpp"
#include "app/output_folder.hpp"
#include "app/progress.hpp"
#include "app/replicas.hpp"
#include "maps/analysis/analysis_request.hpp"
#include "maps/analysis/phase_classifier.hpp"
#include "maps/analysis/run_summary.hpp"
#include "maps/figures/run_pictures.hpp"
#include "sim/checkpoint.hpp"
#include "sim/h5.hpp"
#include "sim/process_cpu.hpp"
#include "sim/run.hpp"
#include "sim/run_file.hpp"
#include "sim/run_reader.hpp"
#include "sim/stiffness_raise.hpp"

namespace rheomap {
namespace {
// The run's CPU time over all the processes it took: the earlier ones' (killed, then resumed) and
// this one's from its start.
struct RunCpu {
  double before_s = 0;
  double now() const { return before_s + process_cpu_s(); }
};

int g_exit = 0;

struct RunArgs {
  std::string scene, out, cache_dir, resume;
  std::vector<std::string> set;
  bool quiet = false, no_cache = false, render = false;
  double checkpoint_every_s = 60;
  int threads = 0;
  std::string gl = "egl";
};

// The scene a checkpointed run was started with: its file's text and overrides, as run.h5 holds them.
// `finished`: the run itself is over (its summary written), which only a replica set may resume;
// `ended`: its driving is over but it kept its final state for its analysis to decide on.
Scene scene_of_run(const std::string& dir, RunFileScene& given, bool& finished, bool& ended) {
  namespace fs = std::filesystem;
  ended = fs::exists(RunSummary::in(dir)) && fs::exists(checkpoint_path(dir));
  finished = fs::exists(RunSummary::in(dir)) && !ended;
  try {
    given = read_run_file_scene(run_file_path(dir).string());
  } catch (const h5::Error& e) {
    throw SceneError(std::string(e.what()) + ": nothing to resume");
  }
  Scene s = load_scene_text(given.file_text, given.source, given.overrides);
  if (finished && s.run_control.replicas <= 1)
    throw SceneError(dir + ": the run there has finished (summary.json): nothing to resume");
  return s;
}

// The replica set after the point's own run, where the scene asks for one.
int replicas_after(const RunArgs& a, const Scene& scene, const std::string& scene_path,
                   const std::vector<std::string>& overrides) {
  if (scene.run_control.replicas <= 1) return 0;
  return run_replicas(scene, scene_path, overrides, a.out, a.no_cache ? "" : a.cache_dir, a.quiet);
}

// The scene again with numerics.stiffness_raise = `raise` (its earlier value, given or raised, replaced).
Scene raised_scene(const Scene& s, double raise) {
  std::vector<std::string> overrides;
  for (const auto& o : s.overrides)
    if (o.rfind("numerics.stiffness_raise=", 0) != 0) overrides.push_back(o);
  char b[64];
  std::snprintf(b, sizeof b, "numerics.stiffness_raise=%.17g", raise);
  overrides.push_back(b);
  return load_scene_text(s.file_text, s.source, overrides);
}

// Drive the scene (or resume it), write summary.json and print what the run did; `recorded`: the
// cycles its frames cover. An overlap stop at the automatic stiffness drives it again, stiffer, from
// the settled bed (sim/stiffness_raise.hpp): `scene` is then the one that ran. Returns the exit code.
int drive_and_summarise(Scene& scene, const RunOptions& opt, const RunArgs& a, int& recorded, RunCpu& cpu) {
  ProgressLine progress(a.quiet);
  RunOptions o = opt;
  o.progress = [&](const RunProgress& p) { progress.update(p); };
  RunResult r;
  // The stops that raised the stiffness, in order: a lengthened recording's run's first (its summary
  // is this run's; any other summary in the folder is an earlier run's, removed as this one starts).
  std::vector<std::string> raised_after;
  if (opt.recording_extension_cycles > 0)
    if (const auto earlier = RunSummary::read(RunSummary::in(a.out))) raised_after = earlier->stiffness_raised_after();
  try {
    for (;;) {
      r = run_scene(scene, o);
      // A lengthened recording continues a finished run: driven again from the start it would not be one.
      const double raise = o.recording_extension_cycles > 0 ? 0.0 : stiffness_raise_for_rerun(scene, r);
      if (raise == 0) break;
      progress.finish();
      const double before = scene.numerics.stiffness_scale;
      scene = raised_scene(scene, raise);
      raised_after.push_back(r.error);
      if (!a.quiet)
        std::printf("%s: stopped at the automatic stiffness (scale %.3g): %s; driven again from the start at "
                    "numerics.stiffness_raise = %.3g (scale %.3g)\n",
                    a.out.c_str(), before, r.error.substr(0, r.error.find(':')).c_str(), raise,
                    scene.numerics.stiffness_scale);
      o.resume = false;
    }
  } catch (const SceneError& e) {
    progress.finish();
    std::fprintf(stderr, "rheomap run: %s\n", e.what());
    return 2;
  } catch (const CheckpointError& e) {
    progress.finish();
    std::fprintf(stderr, "rheomap run: %s\n", e.what());
    return 2;
  } catch (const h5::Error& e) {
    progress.finish();
    std::fprintf(stderr, "rheomap run: %s\n", e.what());
    return 3;
  }
  progress.finish();
  recorded = r.recorded_cycles;
  cpu.before_s = r.cpu_before_s;
  RunSummary summary = RunSummary::of_run(scene, r);
  summary.set_process_cpu_s(cpu.now());
  summary.set_stiffness_raised_after(raised_after);
  summary.write(RunSummary::in(a.out));
  if (!a.quiet) {
    std::printf("%s: %s, A = %.3g mm, f = %.3g Hz, Gamma = %.3g, S = %.3g\n", a.out.c_str(), r.status.c_str(),
                scene.drive.amplitude_m * 1e3, scene.drive.frequency_hz, summary.gamma().value_or(0.0),
                summary.shaking_strength().value_or(0.0));
    std::printf(
        "  %zu spheres, stiffness scale %.3g (%s), dt = %.3g s (%s-limited), %ld steps, %.2e particle-steps/s, "
        "%.1f s wall\n",
        r.particles, scene.numerics.stiffness_scale,
        !scene.numerics.stiffness_automatic ? "set"
        : scene.numerics.stiffness_raise > 1 ? "automatic, raised"
                                             : "automatic",
        r.time_step.dt_s,
        r.time_step.limited_by.c_str(), r.steps, r.particle_steps_per_s, r.wall_s);
    std::printf(
        "  dissipated per recorded cycle %.4g J; ledger residual %.2e; largest overlap %.3g %% of d "
        "(Hertz predicts %.3g %%)\n",
        r.dissipated_per_cycle_J, r.energy_balance_residual, 100 * r.max_overlap_over_d, 100 * r.hertz_overlap_over_d);
    std::printf("  %zu of at most %d cycles (run_control %s: %s", r.cycles.size(), scene.drive.cycles,
                scene.run_control.mode.c_str(), stop_reason_name(r.stop));
    if (r.judged_at_cycle >= 0 && static_cast<int>(r.cycles.size()) == r.judged_at_cycle + recorded)
      std::printf(" after cycle %d, then %d recorded", r.judged_at_cycle, recorded);
    else if (r.judged_at_cycle >= 0)
      std::printf(" after cycle %d, inside the last %d recorded", r.judged_at_cycle, recorded);
    std::printf(")\n");
    if (recorded > scene.drive.record_cycles)
      std::printf("  recording lengthened to %d cycles where rolls were suspected (run_control.roll_check_cycles)\n", recorded);
    for (const auto& w : summary.warnings()) std::printf("  warning: %s\n", w.c_str());
  }
  if (r.status != "ok") {
    std::fprintf(stderr, "rheomap run: failed: %s\n", r.error.c_str());
    return 3;
  }
  return 0;
}

int run_command(RunArgs a) {
  Scene scene;
  std::string scene_path = a.scene;
  std::vector<std::string> overrides = a.set;
  bool finished = false, ended = false;
  try {
    if (!a.resume.empty()) {
      if (!a.scene.empty() || !a.set.empty() || !a.out.empty())
        throw SceneError("--resume DIR continues the run in DIR with its own scene: give no scene, --set or --out");
      a.out = a.resume;
      RunFileScene given;
      scene = scene_of_run(a.out, given, finished, ended);
      scene_path = given.source, overrides = given.overrides;
    } else {
      if (a.scene.empty() || a.out.empty()) throw SceneError("a scene and --out DIR are needed (or --resume DIR)");
      scene = load_scene_file(a.scene, a.set);
      if (const std::string problem = output_folder_problem(a.out); !problem.empty()) throw SceneError("--out " + problem);
    }
  } catch (const SceneError& e) {
    std::fprintf(stderr, "rheomap run: %s\n", e.what());
    return 2;
  }
  if (finished) return replicas_after(a, scene, scene_path, overrides);  // the point's own run is done
  AnalysisRequest analysis;
  try {
    analysis = analysis_request(scene);
  } catch (const SceneError& e) {
    std::fprintf(stderr, "rheomap run: %s\n", e.what());
    return 2;
  }
  const PictureRequest pictures = picture_request(scene);
  RunOptions opt;
  opt.out_dir = a.out;
  opt.stale_files = {RunSummary::in(a.out).string()};
  opt.resume = !a.resume.empty();
  opt.checkpoint_every_s = a.checkpoint_every_s;
  opt.threads = a.threads > 0 ? a.threads
                              : automatic_threads(scene.particles.explicit_particles.empty()
                                                      ? static_cast<std::size_t>(scene.particles.count)
                                                      : scene.particles.explicit_particles.size());
  opt.fill.cache_dir = a.no_cache ? "" : (a.cache_dir.empty() ? default_cache_dir() : a.cache_dir);
  // The final state is kept until the analysis is written (and has said whether the recording must go
  // on): a kill before the end then resumes, never leaves a run without its analysis.
  const bool may_lengthen = analysis.analyze && scene.run_control.roll_check_cycles > 0 && scene.drive.record_cycles > 0;
  opt.keep_final_checkpoint = may_lengthen || a.checkpoint_every_s > 0;
  const std::string checkpoint = checkpoint_path(a.out).string();
  int recorded = scene.drive.record_cycles;
  RunCpu cpu;
  // Killed after its driving ended, before its analysis had decided: not driven again.
  if (!ended) {
    if (const int code = drive_and_summarise(scene, opt, a, recorded, cpu); code != 0) return code;
  } else {
    if (auto s = RunSummary::read(RunSummary::in(a.out))) cpu.before_s = s->process_cpu_s().value_or(0.0);
    try {
      recorded = RunReader(run_file_path(a.out).string()).recorded_cycles();
    } catch (const h5::Error& e) {
      std::fprintf(stderr, "rheomap run: %s\n", e.what());
      return 2;
    }
  }
  // A run whose analysis fails is not lengthened: its final state goes.
  auto analysed = [&](OrderParameters* order) {
    const int code = analyze_run_dir(a.out, analysis.fields, a.quiet, order);
    if (code != 0) std::filesystem::remove(checkpoint);
    return code;
  };
  if (analysis.analyze || scene.run_control.replicas > 1) {  // the replicas are pooled by their analyses
    OrderParameters order;
    if (const int code = analysed(&order); code != 0) return code;
    // Once: a lengthened recording is not lengthened again.
    if (may_lengthen && recorded <= scene.drive.record_cycles && rolls_to_confirm(order)) {
      if (!a.quiet)
        std::printf("  rolls to confirm (convection %.3g, noise %.3g, persistence %.3g): %d cycles more recorded\n",
                    order.convection, order.convection_noise, order.convection_persistence, scene.run_control.roll_check_cycles);
      // Its final state kept too, until its own analysis is written (a kill before that resumes there).
      RunOptions longer = opt;
      longer.resume = true;
      longer.cpu_before_s = cpu.before_s;  // the final state's checkpoint counts this process already
      longer.recording_extension_cycles = scene.run_control.roll_check_cycles;
      if (const int code = drive_and_summarise(scene, longer, a, recorded, cpu); code != 0) return code;
      if (const int code = analysed(nullptr); code != 0) return code;
      if (auto s = RunSummary::read(RunSummary::in(a.out))) {
        s->add_lengthening(order, scene.drive.record_cycles);
        s->write(RunSummary::in(a.out));
      }
    }
  }
  if (auto s = RunSummary::read(RunSummary::in(a.out))) {
    s->set_process_cpu_s(cpu.now());
    s->write(RunSummary::in(a.out));
  }
  std::filesystem::remove(checkpoint);  // nothing more to record
  // The replicas start at the stiffness the point's run ended at (its raise, where an overlap stop raised it).
  if (const int code = replicas_after(a, scene, scene_path, scene.overrides); code != 0) return code;
  // Pictures only when asked for, and only what the scene's [output] names.
  if (a.render && (pictures.snapshot || pictures.movie)) {
    RenderRequest req;
    req.dir = a.out;
    req.snapshot = pictures.snapshot;
    req.movie = pictures.movie;
    req.colour_by = pictures.colour_by;
    req.gl = a.gl;
    req.quiet = a.quiet;
    return render_run(req);
  }
  return 0;
}
}  // namespace

int exit_code() { return g_exit; }
void set_exit_code(int code) { g_exit = code; }

void add_run_command(CLI::App& app) {
  auto args = std::make_shared<RunArgs>();
  auto* cmd = app.add_subcommand("run", "Simulate a scene and write DIR/run.h5, run.xdmf and summary.json");
  cmd->add_option("scene", args->scene, "Scene file (TOML; see docs/scene.md)");
  cmd->add_option("--out", args->out, "Output folder");
  cmd->add_option("--resume", args->resume,
                  "Continue the killed run in DIR from its last checkpoint (same result as never stopping)");
  cmd->add_option("--checkpoint-every", args->checkpoint_every_s,
                  "Seconds of wall time between checkpoints (DIR/checkpoint.bin, removed when the run and its analysis "
                  "are done); 0: none")
      ->check(CLI::NonNegativeNumber);
  cmd->add_option("--threads", args->threads,
                  "Threads for the force loop (default 0: every core this process may use from 10 000 spheres on, "
                  "else one; a sweep runs each point on one). The count changes results only by round-off; "
                  "--resume keeps the run's own")
      ->check(CLI::NonNegativeNumber);
  cmd->add_option("--set", args->set, "Override a scene key: section.key=value (repeatable)");
  cmd->add_option("--cache-dir", args->cache_dir,
                  "Where settled fills are cached (default $RHEOMAP_CACHE, else ~/.cache/rheomap)");
  cmd->add_flag("--no-cache", args->no_cache, "Settle afresh and do not store the fill");
  cmd->add_flag("--quiet", args->quiet, "No progress line and no printed summary");
  cmd->add_flag("--render", args->render, "Then draw what the scene's [output] asks for (snapshot, movie)");
  cmd->add_option("--gl", args->gl, "With --render: egl (default) or osmesa");
  cmd->callback([args] { set_exit_code(run_command(*args)); });
}

void add_scene_keys_command(CLI::App& app) {
  auto* cmd = app.add_subcommand("scene-keys", "Print the scene reference (docs/scene.md) as Markdown");
  cmd->callback([] { std::cout << scene_reference_markdown(); });
}

}  // namespace rheomap
