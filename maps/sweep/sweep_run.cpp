#include "maps/sweep/sweep_run.hpp"

#include <algorithm>
#include <cstdio>
#include <thread>

#include "maps/sweep/sweep_manifest.hpp"
#include "sim/fill.hpp"

namespace rheomap {
namespace fs = std::filesystem;
namespace {

// A folder resumes only the sweep it holds: another grid would reuse points run with other keys.
bool holds_another_sweep(const SweepSpec& spec, const fs::path& out) {
  try {
    const auto held = SweepManifest::read(out);
    return held && !(*held == SweepManifest::of(spec));
  } catch (const std::exception&) {
    return true;
  }
}

// sweep.json and the shared settled bed, before any point starts from it.
bool prepare(const SweepSpec& spec, const fs::path& out, const std::string& cache) {
  fs::create_directories(out);
  SweepManifest::of(spec).write(out);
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
  opts.launch = a.launch;
  const bool mpi = launched_by_mpirun();
  // Under mpirun each rank is a core's worth of work; on its own, one point per core.
  opts.jobs = a.jobs > 0 ? a.jobs : mpi ? 1 : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  std::size_t earlier = 0;
  opts.progress = [&](const SweepProgress& p) {
    if (a.progress) a.progress(p, earlier);
  };
  int failed = 0;
  if (mpi) {
    int rank = 0;
    failed = run_points_over_mpi(
        spec, spec.points, opts, [&] { return prepare(spec, out, opts.cache_dir); }, rank);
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

}  // namespace rheomap
