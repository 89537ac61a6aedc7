// rheomap sweep SWEEP.toml --out DIR [--jobs N]  (also under mpirun)  and  rheomap map DIR
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <thread>

#include "commands.hpp"
#include "fill.hpp"
#include "progress.hpp"
#include "summary_json.hpp"
#include "sweep_maps.hpp"
#include "sweep_run.hpp"
#include "sweep_pool.hpp"
#include "sweep_spec.hpp"

namespace rheomap {
namespace fs = std::filesystem;
namespace {

struct SweepArgs {
  std::string sweep, out, cache_dir;
  int jobs = 0;
  bool quiet = false, list = false;
};

nlohmann::json sweep_json(const SweepSpec& spec) {
  nlohmann::json sj;
  sj["base"] = spec.base_path;
  sj["set"] = spec.set;
  for (const auto& ax : spec.axes) {
    sj["axes"].push_back({{"key", ax.key}, {"values", ax.values}});
    if (!ax.labels.empty()) sj["axes"].back()["labels"] = ax.labels;
  }
  for (const auto& p : spec.points) sj["points"].push_back({{"index", p.index}, {"folder", p.folder}, {"values", p.values}});
  return sj;
}

// A folder resumes only the sweep it holds: another grid would reuse points run with other keys.
bool holds_another_sweep(const SweepSpec& spec, const fs::path& out) {
  std::ifstream in(out / "sweep.json");
  if (!in) return false;
  try {
    return nlohmann::json::parse(in) != sweep_json(spec);
  } catch (const std::exception&) {
    return true;
  }
}

// sweep.json and the shared settled bed, before any point starts from it.
bool prepare(const SweepSpec& spec, const fs::path& out, const std::string& cache) {
  fs::create_directories(out);
  write_json_atomically((out / "sweep.json").string(), sweep_json(spec));
  FillOptions fo;
  fo.cache_dir = cache;
  FillInfo info;
  try {
    initial_spheres(load_scene_file(spec.base_path, spec.points.front().overrides), fo, info);
  } catch (const SceneError& e) {
    std::fprintf(stderr, "rheomap sweep: %s\n", e.what());
    return false;
  }
  return true;
}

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
  const int code = run_sweep(spec, a.out, {a.cache_dir, a.jobs, a.quiet}, report);
  if (!report || code == 2) return code;
  const int maps = write_maps(a.out, a.quiet);
  return code ? code : maps;
}
}  // namespace

int run_sweep(const SweepSpec& spec, const fs::path& out, const SweepRunOptions& a, bool& report_here) {
  report_here = true;
  if (holds_another_sweep(spec, out)) {
    std::fprintf(stderr, "rheomap sweep: %s holds a different sweep (its sweep.json): give another --out, or delete it\n",
                 out.string().c_str());
    return 2;
  }
  PoolOptions opts;
  opts.out = out;
  opts.cache_dir = a.cache_dir.empty() ? default_cache_dir() : a.cache_dir;
  const bool mpi = launched_by_mpirun();
  // Under mpirun each rank is a core's worth of work; on its own, one point per core.
  opts.jobs = a.jobs > 0 ? a.jobs : mpi ? 1 : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  std::size_t earlier = 0;
  opts.progress = [&](const SweepProgress& p) {
    if (a.quiet) return;
    const double eta = p.eta_s();
    std::fprintf(stderr, "sweep: %zu done (%zu earlier), %zu running, %zu left, %s elapsed, ETA %s%s\n", p.done,
                 p.earlier + earlier, p.running, p.left, format_duration(p.elapsed_s).c_str(),
                 p.done ? format_duration(eta).c_str() : "?", p.failed ? (", " + std::to_string(p.failed) + " failed").c_str() : "");
  };
  int failed = 0;
  if (mpi) {
    int rank = 0;
    failed = run_points_over_mpi(spec, spec.points, opts, [&] { return prepare(spec, out, opts.cache_dir); }, rank);
    report_here = rank == 0;  // rank 0 reports and draws
    if (rank != 0) return 0;
    if (failed == -2) return 2;
  } else {
    if (!prepare(spec, out, opts.cache_dir)) return 2;
    const auto todo = points_to_run(spec.points, out);
    earlier = spec.points.size() - todo.size();
    failed = run_points_locally(spec, todo, opts);
    if (failed < 0) {
      std::fprintf(stderr, "rheomap sweep: cannot start a run\n");
      return 3;
    }
  }
  if (failed > 0) std::fprintf(stderr, "rheomap sweep: %d point(s) failed (see their folders)\n", failed);
  return failed ? 3 : 0;
}

void add_sweep_commands(CLI::App& app) {
  auto a = std::make_shared<SweepArgs>();
  auto* cmd = app.add_subcommand("sweep", "Run a grid of scenes: DIR/pNNN/, sweep.csv, phase_map.png, damping_contour.png, "
                                          "montage.png (resumable; under mpirun, points go to the ranks)");
  cmd->add_option("sweep", a->sweep, "Sweep file (TOML: base, [grid], [set])")->required();
  cmd->add_option("--out", a->out, "Sweep folder (required unless --list)");
  cmd->add_flag("--list", a->list, "Check every point's scene and list the points; run nothing");
  cmd->add_option("--jobs", a->jobs, "Points run at once (default: one per core; under mpirun one per rank)");
  cmd->add_option("--cache-dir", a->cache_dir, "Where settled fills are cached");
  cmd->add_flag("--quiet", a->quiet, "No progress lines");
  cmd->callback([a] { set_exit_code(sweep_command(*a)); });
  auto dir = std::make_shared<std::string>();
  auto quiet = std::make_shared<bool>(false);
  auto* map = app.add_subcommand("map", "Redraw a sweep's sweep.csv and pictures from its summaries (and rank design sweeps by psi)");
  map->add_option("dir", *dir, "Sweep folder")->required();
  map->add_flag("--quiet", *quiet, "Print nothing");
  map->callback([=] { set_exit_code(write_maps(*dir, *quiet)); });
}

}  // namespace rheomap
