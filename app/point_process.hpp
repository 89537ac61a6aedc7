#pragma once
// How the app runs one point of a sweep: this very program as a child `rheomap run` (or `run
// --resume`), and the sweep's progress line.
#include <sys/types.h>

#include <string>

#include "maps/sweep/sweep_pool.hpp"
#include "maps/sweep/sweep_run.hpp"

namespace rheomap {

// `rheomap run BASE --out DIR --quiet --cache-dir C --set output.analyze=true --threads 1 --set ...
// --set run_control.replicas=1` (one bed: replicas are points of their own),
// or `rheomap run --resume DIR --quiet` for a point with a checkpoint. Its pid, or -1.
pid_t start_point_process(const PointJob& job);

// "sweep: 3 done (0 earlier), 2 running, 4 left, 1 min 2 s elapsed, ETA 2 min", on stderr.
void print_sweep_progress(const SweepProgress& p, std::size_t earlier);

// What `sweep` and `accuracy` run their points with: these processes, the progress line unless quiet.
SweepRunOptions sweep_run_options(const std::string& cache_dir, int jobs, bool quiet);

}  // namespace rheomap
