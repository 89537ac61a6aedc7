#pragma once
// Running a sweep's points into its folder, here or over MPI ranks: for `rheomap sweep` and for
// the ladders of `rheomap accuracy`.
#include <filesystem>
#include <string>

#include "sweep_spec.hpp"

namespace rheomap {

struct SweepRunOptions {
  std::string cache_dir;  // empty: the default cache
  int jobs = 0;           // 0: one per core (one per rank under mpirun)
  bool quiet = false;
};

// sweep.json, the shared settle, then every point not yet done. Exit code: 0; 2 bad input or a
// folder that holds another sweep; 3 some point failed. `report_here` is false on MPI ranks other
// than 0 (they have nothing to report or draw).
int run_sweep(const SweepSpec& spec, const std::filesystem::path& out, const SweepRunOptions& opts, bool& report_here);

}  // namespace rheomap
