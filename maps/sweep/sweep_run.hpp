#pragma once
// Running a sweep's points into its folder, here or over MPI ranks: for `rheomap sweep` and for
// the ladders of `rheomap accuracy`.
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "maps/sweep/sweep_pool.hpp"
#include "maps/sweep/sweep_spec.hpp"

namespace rheomap {

struct SweepRunOptions {
  std::string cache_dir;  // settled fills
  int jobs = 0;           // 0: one per core (one per rank under mpirun)
  PointLauncher launch;   // how a point's run starts
  // Only these points (folders, as --list prints them) and their replicas; empty: every point.
  std::vector<std::string> only;
  // Another folder of the same sweep (base, set and grid): a point finished there is copied in
  // instead of being run. Empty: none.
  std::filesystem::path reuse;
  // After each finished point; `earlier`: the points done before this call (may be empty).
  std::function<void(const SweepProgress&, std::size_t earlier)> progress;
};

// sweep.json, the shared settle, then every point not yet done. Exit code: 0; 2 bad input or a
// folder that holds another sweep; 3 some point failed. `report_here` is false on MPI ranks other
// than 0 (they have nothing to report or draw).
int run_sweep(const SweepSpec& spec, const std::filesystem::path& out, const SweepRunOptions& opts, bool& report_here);

}  // namespace rheomap
