// rheomap sweep SWEEP.toml --out DIR [--jobs N]  (also under mpirun)  and  rheomap map DIR
#include <cstdio>

#include "app/commands.hpp"
#include "app/output_folder.hpp"
#include "app/point_process.hpp"
#include "maps/figures/sweep_maps.hpp"
#include "maps/sweep/sweep_run.hpp"
#include "maps/sweep/sweep_spec.hpp"

namespace rheomap {
namespace {

struct SweepArgs {
  std::string sweep, out, cache_dir, reuse;
  std::vector<std::string> points;
  int jobs = 0;
  bool quiet = false, list = false;
};

int sweep_command(const SweepArgs& a) {
  SweepSpec spec;
  try {
    spec = load_sweep(a.sweep);
  } catch (const SceneError& e) {
    std::fprintf(stderr, "rheomap sweep: %s\n", e.what());
    return 2;
  }
  if (!a.list && a.out.empty()) {
    std::fprintf(stderr, "rheomap sweep: --out DIR is required\n");
    return 1;
  }
  if (const std::string problem = a.list ? "" : output_folder_problem(a.out); !problem.empty()) {
    std::fprintf(stderr, "rheomap sweep: --out %s\n", problem.c_str());
    return 2;
  }
  if (a.list) {  // every point's scene has loaded: print them, run nothing
    for (const auto& p : spec.points) {
      std::printf("%s", p.folder.c_str());
      for (std::size_t k = spec.set.size(); k < p.overrides.size(); ++k) std::printf("  %s", p.overrides[k].c_str());
      std::printf("\n");
    }
    std::printf("%zu points, base %s\n", spec.points.size(), spec.base_path.c_str());
    return 0;
  }
  bool report = true;
  SweepRunOptions run = sweep_run_options(a.cache_dir, a.jobs, a.quiet);
  run.only = a.points;
  run.reuse = a.reuse;
  const int code = run_sweep(spec, a.out, run, report);
  if (!report || code == 2) return code;
  const int maps = write_maps(a.out, a.quiet);
  return code ? code : maps;
}
}  // namespace

void add_sweep_commands(CLI::App& app) {
  auto a = std::make_shared<SweepArgs>();
  auto* cmd = app.add_subcommand("sweep",
                                 "Run a grid of scenes: DIR/pNNN/, sweep.csv, phase_map.png, damping_contour.png, "
                                 "montage.png (resumable; under mpirun, points go to the ranks)");
  cmd->add_option("sweep", a->sweep, "Sweep file (TOML: base, [grid], [set])")->required();
  cmd->add_option("--out", a->out, "Sweep folder (required unless --list)");
  cmd->add_flag("--list", a->list, "Check every point's scene and list the points; run nothing");
  cmd->add_option("--jobs", a->jobs, "Points run at once (default: one per core; under mpirun one per rank)");
  cmd->add_option("--cache-dir", a->cache_dir, "Where settled fills are cached");
  cmd->add_option("--points", a->points,
                  "Run only these points (folders as --list names them, comma-separated) and their replicas, "
                  "first; a later sweep into the same folder runs the others")
      ->delimiter(',');
  cmd->add_option("--reuse", a->reuse,
                  "Another folder of this sweep (same base, set and grid, e.g. the full grid of a refined map): its "
                  "finished points are copied in instead of run");
  cmd->add_flag("--quiet", a->quiet, "No progress lines");
  cmd->callback([a] { set_exit_code(sweep_command(*a)); });
  auto dir = std::make_shared<std::string>();
  auto quiet = std::make_shared<bool>(false);
  auto* map =
      app.add_subcommand("map", "Redraw a sweep's sweep.csv and pictures from its summaries (and rank design sweeps by psi)");
  map->add_option("dir", *dir, "Sweep folder")->required();
  map->add_flag("--quiet", *quiet, "Print nothing");
  map->callback([=] { set_exit_code(write_maps(*dir, *quiet)); });
}

}  // namespace rheomap
