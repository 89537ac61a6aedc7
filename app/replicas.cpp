#include "app/replicas.hpp"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <thread>

#include "app/point_process.hpp"
#include "maps/analysis/replica_pool.hpp"
#include "maps/analysis/run_summary.hpp"
#include "maps/sweep/replica_set.hpp"
#include "maps/sweep/sweep_pool.hpp"
#include "sim/fill.hpp"

namespace rheomap {
namespace fs = std::filesystem;

int run_replicas(const Scene& s, const std::string& scene_path, const std::vector<std::string>& overrides, const std::string& out,
                 const std::string& cache_dir, bool quiet) {
  // The point's own scene file, as its run.h5 holds it: the replicas run exactly that scene, from
  // any working directory and whatever became of the file since.
  SweepSpec spec;
  spec.source = scene_path;
  spec.base_path = fs::absolute(fs::path(out) / "replica_scene.toml").string();
  std::ofstream(spec.base_path) << s.file_text;
  SweepPoint own;
  own.folder = "";
  own.overrides = overrides;
  own.replicas = s.run_control.replicas;
  own.replicate_multistable = s.run_control.replicate == "multistable";
  own.seed = s.particles.seed;
  std::vector<SweepPoint> replicas = replica_points(own);
  if (own.replicate_multistable) {
    const auto summary = RunSummary::read(RunSummary::in(out));
    if (!(summary && summary->switches_level())) replicas.clear();  // one state: the point's own run is enough
  }
  PoolOptions opts;
  opts.out = out;
  opts.cache_dir = cache_dir.empty() ? default_cache_dir() : cache_dir;
  opts.jobs = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  opts.launch = start_point_process;
  const auto todo = points_to_run(replicas, out);
  if (!quiet && !todo.empty())
    std::fprintf(stderr, "replicas: %zu to run (%zu done earlier), %d at once\n", todo.size(), replicas.size() - todo.size(),
                 opts.jobs);
  if (!quiet) opts.progress = [&](const SweepProgress& p) { print_sweep_progress(p, replicas.size() - todo.size()); };
  const int failed = run_points_locally(spec, todo, opts);
  const ReplicaPool pool = ReplicaPool::of(out, s.run_control.replicas);
  pool.write(out);
  if (!quiet) {
    std::printf("%s: %zu of %d beds pooled", out.c_str(), pool.beds.size(), pool.asked);
    if (pool.psi_half_width_95 >= 0)
      std::printf(": psi %.4g +- %.2g (95 %%, bed-to-bed spread %.2g)", pool.psi_mean, pool.psi_half_width_95, pool.psi_spread);
    std::printf("\n  states: %s%s\n", pool.states_text().c_str(), pool.multistable() ? " (multistable)" : "");
  }
  if (failed != 0) {
    std::fprintf(stderr, "rheomap run: %s\n", failed < 0 ? "a replica could not start" : "a replica failed (see its folder)");
    return 3;
  }
  return 0;
}

}  // namespace rheomap
