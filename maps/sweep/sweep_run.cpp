#include "maps/sweep/sweep_run.hpp"

#include <algorithm>
#include <cstdio>
#include <map>
#include <thread>

#include "maps/sweep/refined_sweep.hpp"
#include "maps/sweep/replica_set.hpp"
#include "maps/sweep/sweep_manifest.hpp"
#include "sim/fill.hpp"

namespace rheomap {
namespace fs = std::filesystem;
namespace {

// A folder resumes only the sweep it holds: another grid would reuse points run with other keys.
bool holds_another_sweep(const SweepSpec& spec, const fs::path& out) {
  try {
    const auto held = SweepManifest::read(out);
    return held && !held->same_points(SweepManifest::of(spec));
  } catch (const std::exception&) {
    return true;
  }
}

// sweep.json and the shared settled bed, before any point starts from it.
bool prepare(const SweepSpec& spec, const std::vector<SweepPoint>& first, const fs::path& out, const std::string& cache) {
  fs::create_directories(out);
  SweepManifest::of(spec).write(out);
  FillOptions fo;
  fo.cache_dir = cache;
  FillInfo info;
  try {
    // Every bed that two or more points of the first round share (an (A, f) map's, a replica
    // seed's), before two points could settle it at once; a bed of one point only (a design
    // sweep's, an accuracy ladder's) its point settles, in parallel with the others.
    std::map<std::string, std::vector<const SweepPoint*>> sharing;
    for (const auto& p : first) {
      const Scene sc = load_scene_file(spec.base_path, p.overrides);
      if (sc.particles.fill == "random") sharing[fill_cache_key(sc)].push_back(&p);
    }
    for (const auto& [key, points] : sharing)
      if (points.size() > 1) initial_spheres(load_scene_file(spec.base_path, points.front()->overrides), fo, info);
  } catch (const SceneError& e) {
    std::fprintf(stderr, "rheomap sweep: %s\n", e.what());
    return false;
  }
  return true;
}

// The points of `todo` finished in `from`, copied into `out` (their own files, not their replicas'
// folders, which come as points of their own; no checkpoint): how many. Copies, not links: a run
// or a picture written later in `out` must not write into `from`.
int reuse_points(const std::vector<SweepPoint>& todo, const fs::path& out, const fs::path& from) {
  if (from.empty()) return 0;
  int n = 0;
  for (const auto& p : todo) {
    if (point_done(out / p.folder) || !point_done(from / p.folder)) continue;
    fs::create_directories(out / p.folder);
    for (const auto& e : fs::directory_iterator(from / p.folder))
      if (e.is_regular_file() && e.path().filename() != "checkpoint.bin")
        fs::copy_file(e.path(), out / p.folder / e.path().filename(), fs::copy_options::overwrite_existing);
    ++n;
  }
  return n;
}

// The replicas of p that may start now: every one where p always replicates, where it replicates
// when multistable only once p's own run has finished switching level; those not yet done.
void add_replicas(const SweepPoint& p, const fs::path& out, std::vector<SweepPoint>& offer) {
  if (p.replicas < 2) return;
  if (p.replicate_multistable) {
    const auto s = RunSummary::read(RunSummary::in(out / p.folder));
    if (!point_done(out / p.folder) || !s || !s->switches_level()) return;
  }
  for (auto& r : replica_points(p))
    if (!point_done(out / r.folder)) offer.push_back(r);
}

// What a refined map may start now: the plan's points not yet run, and their replicas. A point
// whose replicas have all finished is pooled first, so that the plan sees the states they found.
std::vector<SweepPoint> refined_offer(const SweepSpec& spec, const fs::path& out) {
  for (const auto& p : spec.points) {
    if (p.replicas < 2 || fs::exists(ReplicaPool::in(out / p.folder)) || !point_done(out / p.folder)) continue;
    const auto beds = replica_points(p);
    if (std::all_of(beds.begin(), beds.end(), [&](const SweepPoint& r) { return point_done(out / r.folder); }))
      ReplicaPool::of(out / p.folder, p.replicas).write(out / p.folder);
  }
  const int na = static_cast<int>(spec.axes[0].values.size()), nb = static_cast<int>(spec.axes[1].values.size());
  std::vector<std::string> folders;
  for (const auto& p : spec.points) folders.push_back(p.folder);
  const RefinedPlan plan = folder_plan(*spec.refine, na, nb, out, folders);
  std::vector<SweepPoint> offer;
  for (int k : plan.missing) offer.push_back(spec.points[k]);
  for (int k : plan.wanted) add_replicas(spec.points[k], out, offer);
  return offer;
}

// The point a warm-started point starts from: its neighbour one step back along the axis (-1: the
// first of its line).
int warm_predecessor(const SweepSpec& spec, const SweepPoint& p) {
  std::size_t stride = 1, axis = 0;
  for (std::size_t a = spec.axes.size(); a-- > 0;) {
    if (spec.axes[a].key == spec.warm_start->along) {
      axis = a;
      break;
    }
    stride *= spec.axes[a].values.size();
  }
  const int n = static_cast<int>(spec.axes[axis].values.size());
  const int i = static_cast<int>(p.index / stride % n);
  const int step = spec.warm_start->up ? -1 : 1;
  if (i + step < 0 || i + step >= n) return -1;
  return p.index + step * static_cast<int>(stride);
}

// What a warm-started sweep may start now: each point whose predecessor has finished (from its final
// state; from the settled bed where it failed), the first of each line at once; and the replicas
// (cold: the settled beds of their own seeds).
std::vector<SweepPoint> warm_offer(const SweepSpec& spec, const fs::path& out) {
  std::vector<SweepPoint> offer;
  for (const auto& p : spec.points) {
    if (point_done(out / p.folder)) {
      add_replicas(p, out, offer);
      continue;
    }
    const int before = warm_predecessor(spec, p);
    if (before < 0) {
      offer.push_back(p);
      continue;
    }
    const fs::path from = out / spec.points[before].folder;
    if (!point_done(from)) continue;
    SweepPoint q = p;
    const auto s = RunSummary::read(RunSummary::in(from));
    if (s && !s->failed())
      q.overrides.push_back("particles.start_from=\"" + fs::absolute(from).lexically_normal().string() + "\"");
    offer.push_back(q);
  }
  return offer;
}

// A sweep whose points start as `offer` (a refined map's plan, a warm start's lines) makes them
// ready, on this machine.
int run_offered_sweep(const SweepSpec& spec, const fs::path& out, const PoolOptions& opts, const fs::path& reuse,
                      std::size_t& earlier, const std::function<std::vector<SweepPoint>()>& offer, bool mpi, bool& report_here) {
  int reused = 0;
  const auto ready_now = [&] {
    // Points reused change what is ready: ask again until what is offered must be run.
    for (;;) {
      auto ready = offer();
      const int n = reuse_points(ready, out, reuse);
      reused += n;
      if (n == 0) return ready;
    }
  };
  int failed = 0;
  if (mpi) {
    int rank = 0;
    failed = run_offered_over_mpi(
        spec, ready_now, opts, [&] { return prepare(spec, spec.points, out, opts.cache_dir); }, rank);
    report_here = rank == 0;
    if (rank != 0) return 0;
    if (failed == -2) return 2;
  } else {
    if (!prepare(spec, spec.points, out, opts.cache_dir)) return 2;
    earlier = 0;
    for (const auto& p : spec.points) earlier += point_done(out / p.folder);
    failed = run_points_as_offered(spec, ready_now, opts);
  }
  if (reused > 0) std::fprintf(stderr, "rheomap sweep: %d point(s) taken from %s\n", reused, reuse.string().c_str());
  if (failed < 0) {
    std::fprintf(stderr, "rheomap sweep: cannot start a run\n");
    return 3;
  }
  std::vector<SweepPoint> run;
  for (const auto& p : spec.points)
    if (fs::exists(out / p.folder)) run.push_back(p);
  pool_replicas(run, out);
  if (failed > 0) std::fprintf(stderr, "rheomap sweep: %d point(s) failed (see their folders)\n", failed);
  // A warm-started line stops where a point ended without a summary: the rest of it never started.
  int stranded = 0;
  if (spec.warm_start)
    for (const auto& p : spec.points) stranded += !point_done(out / p.folder);
  if (stranded > 0)
    std::fprintf(stderr, "rheomap sweep: %d point(s) not run: the point before them on their line ended without a summary\n",
                 stranded);
  return failed || stranded ? 3 : 0;
}

}  // namespace

int run_sweep(const SweepSpec& spec, const fs::path& out, const SweepRunOptions& a, bool& report_here) {
  report_here = true;
  if (holds_another_sweep(spec, out)) {
    std::fprintf(stderr, "rheomap sweep: %s holds a different sweep (its sweep.json): give another --out, or delete it\n",
                 out.string().c_str());
    return 2;
  }
  if (!a.reuse.empty()) {
    std::optional<SweepManifest> there;
    try {
      there = SweepManifest::read(a.reuse);
    } catch (const std::exception&) {
    }
    if (!there || !there->same_points(SweepManifest::of(spec))) {
      std::fprintf(stderr,
                   "rheomap sweep: --reuse: %s holds no folder of this sweep (its sweep.json: another base, set or grid)\n",
                   a.reuse.string().c_str());
      return 2;
    }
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
  if (spec.refine || spec.warm_start) {
    const char* what = spec.refine ? "a refined map ([refine])" : "a warm-started sweep ([warm_start])";
    if (!a.only.empty()) {
      std::fprintf(stderr, "rheomap sweep: --points: %s chooses the order of its points\n", what);
      return 2;
    }
    if (spec.refine)
      return run_offered_sweep(
          spec, out, opts, a.reuse, earlier, [&] { return refined_offer(spec, out); }, mpi, report_here);
    return run_offered_sweep(
        spec, out, opts, a.reuse, earlier, [&] { return warm_offer(spec, out); }, mpi, report_here);
  }
  int failed = 0;
  // Two rounds: the points with the replicas that always run, then the replicas of the points whose
  // own run switches level.
  std::vector<SweepPoint> chosen = spec.points;
  if (!a.only.empty()) {
    for (const auto& name : a.only)
      if (std::none_of(spec.points.begin(), spec.points.end(), [&](const SweepPoint& p) { return p.folder == name; })) {
        std::fprintf(stderr, "rheomap sweep: --points: %s is no point of this sweep (rheomap sweep --list names them)\n",
                     name.c_str());
        return 2;
      }
    std::erase_if(chosen, [&](const SweepPoint& p) { return std::find(a.only.begin(), a.only.end(), p.folder) == a.only.end(); });
  }
  const std::vector<SweepPoint> first = first_round(chosen), candidates = multistable_candidates(chosen);
  if (mpi) {
    int rank = 0;
    failed = run_points_over_mpi(
        spec, first, opts, [&] { return prepare(spec, first, out, opts.cache_dir) && reuse_points(first, out, a.reuse) >= 0; },
        rank, candidates, [&] { return multistable_wanted(candidates, out); });
    report_here = rank == 0;  // rank 0 reports and draws
    if (rank != 0) return 0;
    if (failed == -2) return 2;
  } else {
    if (!prepare(spec, first, out, opts.cache_dir)) return 2;
    std::vector<SweepPoint> round = first;
    for (int r = 0; r < 2 && failed >= 0; ++r) {
      if (r == 1) {
        round.clear();
        for (int k : multistable_wanted(candidates, out)) round.push_back(candidates[k]);
      }
      if (const int n = reuse_points(round, out, a.reuse); n > 0)
        std::fprintf(stderr, "rheomap sweep: %d point(s) taken from %s\n", n, a.reuse.string().c_str());
      const auto todo = points_to_run(round, out);
      earlier = round.size() - todo.size();
      const int f = run_points_locally(spec, todo, opts);
      failed = f < 0 ? f : failed + f;
    }
    if (failed < 0) {
      std::fprintf(stderr, "rheomap sweep: cannot start a run\n");
      return 3;
    }
  }
  pool_replicas(chosen, out);
  if (failed > 0) std::fprintf(stderr, "rheomap sweep: %d point(s) failed (see their folders)\n", failed);
  return failed ? 3 : 0;
}

}  // namespace rheomap
