#include "maps/sweep/sweep_pool.hpp"

#include <sys/wait.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <map>
#include <set>

#include "maps/analysis/run_summary.hpp"
#include "sim/checkpoint.hpp"

namespace rheomap {
namespace fs = std::filesystem;

bool point_done(const fs::path& dir) {
  const auto s = RunSummary::read(RunSummary::in(dir));
  // A checkpoint beside an analysed run: its analysis may still lengthen the recording.
  return s && (s->analysed() || s->failed()) && !fs::exists(checkpoint_path(dir));
}

std::vector<const SweepPoint*> points_to_run(const std::vector<SweepPoint>& points, const fs::path& out) {
  std::vector<const SweepPoint*> todo;
  for (const auto& p : points)
    if (!point_done(out / p.folder)) todo.push_back(&p);
  std::stable_sort(todo.begin(), todo.end(), [](const SweepPoint* a, const SweepPoint* b) { return a->cost > b->cost; });
  return todo;
}

pid_t start_point(const SweepSpec& spec, const SweepPoint& p, const PoolOptions& opts) {
  const fs::path dir = opts.out / p.folder;
  // A point killed mid-run goes on from its checkpoint (the sweep's folder holds only this sweep).
  const PointJob job{spec.base_path, p.overrides, dir, opts.cache_dir, fs::exists(checkpoint_path(dir))};
  return opts.launch ? opts.launch(job) : -1;
}

bool exited_ok(int status) { return WIFEXITED(status) && WEXITSTATUS(status) == 0; }

fs::path point_log_path(const fs::path& dir) { return dir / "run.log"; }

bool point_ended(const fs::path& dir, int status) {
  const fs::path log = point_log_path(dir);
  std::error_code ec;
  if (exited_ok(status)) {
    if (fs::exists(log, ec) && fs::file_size(log, ec) == 0) fs::remove(log, ec);
    return true;
  }
  std::string last, line;
  for (std::ifstream in(log); std::getline(in, line);)
    if (!line.empty()) last = line;
  const std::string how = WIFEXITED(status)     ? "exit " + std::to_string(WEXITSTATUS(status))
                          : WIFSIGNALED(status) ? "killed by signal " + std::to_string(WTERMSIG(status))
                                                : "stopped";
  std::fprintf(stderr, "rheomap: the run in %s failed (%s)%s%s; its log: %s\n", dir.string().c_str(), how.c_str(),
               last.empty() ? "" : ": ", last.c_str(), log.string().c_str());
  return false;
}

int run_points_locally(const SweepSpec& spec, const std::vector<const SweepPoint*>& todo, const PoolOptions& opts) {
  std::map<pid_t, const SweepPoint*> running;
  std::size_t next = 0;
  SweepProgress pr = SweepProgress::of(todo);
  const auto t0 = std::chrono::steady_clock::now();
  auto fill_slots = [&] {
    while (running.size() < static_cast<std::size_t>(opts.jobs) && next < todo.size()) {
      const pid_t pid = start_point(spec, *todo[next], opts);
      if (pid < 0) return false;
      running[pid] = todo[next++];
    }
    return true;
  };
  if (!fill_slots()) return -1;
  while (!running.empty()) {
    int status = 0;
    const pid_t pid = ::waitpid(-1, &status, 0);
    if (pid < 0) break;
    if (!running.count(pid)) continue;
    pr.cost_done += running[pid]->cost;
    const bool ok = point_ended(opts.out / running[pid]->folder, status);
    running.erase(pid);
    ++pr.done;
    if (!ok) ++pr.failed;
    if (!fill_slots()) return -1;
    pr.running = running.size();
    pr.left = todo.size() - next;
    pr.elapsed_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    if (opts.progress) opts.progress(pr);
  }
  return static_cast<int>(pr.failed);
}

int run_points_as_offered(const SweepSpec& spec, const std::function<std::vector<SweepPoint>()>& offer, const PoolOptions& opts) {
  std::map<pid_t, SweepPoint> running;
  std::set<std::string> started;
  std::vector<SweepPoint> waiting;  // offered, not yet started: the dearest first
  SweepProgress pr;
  pr.open_ended = true;
  const auto t0 = std::chrono::steady_clock::now();
  auto ask = [&] {
    waiting.clear();
    for (auto& p : offer())
      if (!started.count(p.folder)) waiting.push_back(std::move(p));
    std::stable_sort(waiting.begin(), waiting.end(), [](const SweepPoint& a, const SweepPoint& b) { return a.cost > b.cost; });
  };
  auto fill_slots = [&] {
    while (running.size() < static_cast<std::size_t>(opts.jobs) && !waiting.empty()) {
      const pid_t pid = start_point(spec, waiting.front(), opts);
      if (pid < 0) return false;
      started.insert(waiting.front().folder);
      running.emplace(pid, waiting.front());
      waiting.erase(waiting.begin());
    }
    return true;
  };
  ask();
  if (!fill_slots()) return -1;
  while (!running.empty()) {
    int status = 0;
    const pid_t pid = ::waitpid(-1, &status, 0);
    if (pid < 0) break;
    const auto it = running.find(pid);
    if (it == running.end()) continue;
    pr.cost_done += it->second.cost;
    const bool ok = point_ended(opts.out / it->second.folder, status);
    running.erase(it);
    ++pr.done;
    if (!ok) ++pr.failed;
    ask();
    if (!fill_slots()) return -1;
    pr.running = running.size();
    pr.left = waiting.size();
    pr.cost_total = pr.cost_done;
    for (const auto& [id, p] : running) pr.cost_total += p.cost;
    for (const auto& p : waiting) pr.cost_total += p.cost;
    pr.elapsed_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    if (opts.progress) opts.progress(pr);
  }
  return static_cast<int>(pr.failed);
}

bool launched_by_mpirun() {
  for (const char* v : {"OMPI_COMM_WORLD_SIZE", "PMI_SIZE"})  // OpenMPI, MPICH
    if (const char* s = std::getenv(v); s && std::atoi(s) > 1) return true;
  return false;
}

}  // namespace rheomap
