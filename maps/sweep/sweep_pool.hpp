#pragma once
// Running a sweep's points: each point is a child process that the caller starts (so a crash or a
// kill loses only that point), a fixed number at a time on this machine, or handed out to MPI ranks.
#include <sys/types.h>

#include <cstddef>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "maps/sweep/sweep_spec.hpp"

namespace rheomap {

// What a progress line shows.
struct SweepProgress {
  std::size_t done = 0, earlier = 0, running = 0, left = 0, failed = 0;
  double elapsed_s = 0;
  double cost_done = 0, cost_total = 0;  // SweepPoint::cost of the points finished / to run here
  bool open_ended = false;               // a refined map: more points may be asked for than `left` says

  // Progress at the start of running `todo`.
  static SweepProgress of(const std::vector<const SweepPoint*>& todo) {
    SweepProgress pr;
    for (const SweepPoint* p : todo) pr.cost_total += p->cost;
    return pr;
  }

  // Seconds still to go at the pace so far: by cost (points differ 30-fold), else by points.
  double eta_s() const {
    if (done == 0) return 0;
    if (cost_done > 0 && cost_total > cost_done) return elapsed_s * (cost_total - cost_done) / cost_done;
    return elapsed_s / done * (running + left);
  }
};

// One point to run: its scene (the base file and the point's overrides) into its folder, with the
// analysis; `resume`: the folder holds a checkpoint of it to continue from.
struct PointJob {
  const std::string& scene;
  const std::vector<std::string>& overrides;
  std::filesystem::path dir;
  const std::string& cache_dir;
  bool resume = false;
};
// Starts a point's run as a child process: its pid, or -1 when it cannot start. The app supplies
// it (the library knows no command line).
using PointLauncher = std::function<pid_t(const PointJob&)>;

struct PoolOptions {
  std::filesystem::path out;                           // the sweep folder; point k runs in out / folder
  std::string cache_dir;                               // settled fills
  int jobs = 1;                                        // points at once on this process's machine
  std::function<void(const SweepProgress&)> progress;  // after each finished point (may be empty)
  PointLauncher launch;
};

// A point counts as done when its summary carries the analysis (written last) or a failure.
bool point_done(const std::filesystem::path& point_dir);

// The points still to run, the dearest (SweepPoint::cost) first, so that the last to finish is a
// short one and no core waits long at the end; equal ones in sweep order.
std::vector<const SweepPoint*> points_to_run(const std::vector<SweepPoint>& points, const std::filesystem::path& out);

// One point through opts.launch: its pid, or -1 when it cannot start.
pid_t start_point(const SweepSpec& spec, const SweepPoint& p, const PoolOptions& opts);
bool exited_ok(int wait_status);
// Where a point's run writes what it says on stderr (its errors: a sweep's runs are quiet).
std::filesystem::path point_log_path(const std::filesystem::path& point_dir);
// A point's run has ended with `wait_status`: true when it succeeded. Its log is removed where it
// succeeded with nothing to say, else kept; a failure is reported on stderr with the log's last line.
bool point_ended(const std::filesystem::path& point_dir, int wait_status);

// Runs `todo` here, opts.jobs at a time; returns how many failed (-1: a run could not start).
int run_points_locally(const SweepSpec& spec, const std::vector<const SweepPoint*>& todo, const PoolOptions& opts);

// Runs what `offer` gives, opts.jobs at a time: it is asked at the start and whenever a point
// finishes for the points that may start now (a refined map's plan grows as its points finish);
// a point already started is not started again. Ends when nothing runs and nothing new is offered.
// Returns how many failed (-1: a run could not start).
int run_points_as_offered(const SweepSpec& spec, const std::function<std::vector<SweepPoint>()>& offer, const PoolOptions& opts);

// run_points_as_offered over MPI ranks: rank 0 runs `prepare` (false stops every rank), then asks
// `offer` whenever a point finishes and hands the ready points out, opts.jobs to itself and one to
// each worker that asks (a worker asking while nothing is ready waits). The failures on rank 0 (-2:
// prepare failed), 0 elsewhere.
int run_offered_over_mpi(const SweepSpec& spec, const std::function<std::vector<SweepPoint>()>& offer, const PoolOptions& opts,
                         const std::function<bool()>& prepare, int& rank);

// Under mpirun: true when this process is one of several MPI ranks (read from the launcher's
// environment, so a plain run never starts MPI).
bool launched_by_mpirun();

// Rank 0 runs `prepare` (sweep.json, the shared settle; false stops every rank), then hands the
// points not yet done out one at a time as ranks ask for work, running opts.jobs of them itself
// (a point's `index` is its place in `points`). Then, where `second` is given, a second round the
// same way: the `candidates` that `second` picks on rank 0 (their indices; broadcast to all).
// Every rank returns when all are done: the failures on rank 0 (-2: prepare failed), 0 elsewhere;
// `rank` says which this is.
int run_points_over_mpi(const SweepSpec& spec, const std::vector<SweepPoint>& points, const PoolOptions& opts,
                        const std::function<bool()>& prepare, int& rank, const std::vector<SweepPoint>& candidates = {},
                        const std::function<std::vector<int>()>& second = {});

}  // namespace rheomap
