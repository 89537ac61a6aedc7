// Sweeps over MPI ranks: rank 0 deals the points out one at a time as ranks ask (dynamic, so a
// slow point never holds up a rank's queue), from a fixed round or from an offer that grows as
// points finish; every rank runs its points as child processes, exactly as a local sweep does, so
// the outputs are the same.
#include "maps/sweep/sweep_pool.hpp"

#define OMPI_SKIP_MPICXX 1  // the C API only: no libmpi_cxx
#include <mpi.h>
#include <sys/wait.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <map>
#include <set>
#include <sstream>
#include <thread>

namespace rheomap {
namespace {
constexpr int kTagAsk = 1;   // worker -> 0: {1 when it has just finished a point else -1, that run's exit status ok}
constexpr int kTagGive = 2;  // 0 -> worker: a point as text (point_message), or "" for "no more"

// MPI started, rank 0's `prepare` told to every rank (false: all stop), `body` on every rank, MPI
// finished: body's result, or -2 where prepare failed.
int in_mpi(const std::function<bool()>& prepare, int& rank, const std::function<int(int ranks)>& body) {
  MPI_Init(nullptr, nullptr);
  int ranks = 1;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  MPI_Comm_size(MPI_COMM_WORLD, &ranks);
  int go = 1;
  if (rank == 0) go = prepare() ? 1 : 0;
  MPI_Bcast(&go, 1, MPI_INT, 0, MPI_COMM_WORLD);
  int result = -2;
  try {
    if (go) result = body(ranks);
  } catch (const std::exception& e) {
    // The other ranks wait on this one: end them all rather than leave them hanging.
    std::fprintf(stderr, "rheomap sweep: rank %d: %s\n", rank, e.what());
    MPI_Abort(MPI_COMM_WORLD, 3);
  }
  MPI_Barrier(MPI_COMM_WORLD);
  MPI_Finalize();
  return result;
}

// An offered point travels as text: its folder, then its overrides, a line each ("": stop).
std::string point_message(const SweepPoint& p) {
  std::string m = p.folder;
  for (const auto& o : p.overrides) m += "\n" + o;
  return m;
}
SweepPoint point_of_message(const std::string& m) {
  SweepPoint p;
  std::istringstream in(m);
  std::getline(in, p.folder);
  for (std::string line; std::getline(in, line);) p.overrides.push_back(line);
  return p;
}
void give(int to, const std::string& m) {
  MPI_Send(m.data(), static_cast<int>(m.size()), MPI_CHAR, to, kTagGive, MPI_COMM_WORLD);
}

// Rank 0: its own opts.jobs points and one a worker at a time, each as soon as `offer` has it; a
// worker asking while nothing is ready waits for a point to finish. `open_ended`: what is offered
// may grow as points finish (the progress line's "left" is then a lower bound).
int serve_offers_as_rank0(const SweepSpec& spec, const std::function<std::vector<SweepPoint>()>& offer, const PoolOptions& opts,
                          int ranks, bool open_ended, std::size_t earlier) {
  std::map<pid_t, SweepPoint> mine;
  std::map<int, SweepPoint> at_worker;
  std::set<std::string> started;
  std::vector<int> idle;
  int workers_left = ranks - 1;
  SweepProgress pr;
  pr.open_ended = open_ended;
  pr.earlier = earlier;
  const auto t0 = std::chrono::steady_clock::now();
  std::vector<SweepPoint> ready;
  auto ask_offer = [&] {
    ready.clear();
    for (auto& p : offer())
      if (!started.count(p.folder)) ready.push_back(std::move(p));
    std::stable_sort(ready.begin(), ready.end(), [](const SweepPoint& a, const SweepPoint& b) { return a.cost > b.cost; });
  };
  auto finished = [&](bool ok, double cost) {
    ++pr.done;
    pr.cost_done += cost;
    if (!ok) ++pr.failed;
    pr.elapsed_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    pr.running = mine.size() + at_worker.size();
    pr.left = ready.size();
    pr.cost_total = pr.cost_done;
    for (const auto& [pid, p] : mine) pr.cost_total += p.cost;
    for (const auto& [to, p] : at_worker) pr.cost_total += p.cost;
    for (const auto& p : ready) pr.cost_total += p.cost;
    if (opts.progress) opts.progress(pr);
  };
  ask_offer();
  for (;;) {
    bool busy = false;
    while (mine.size() < static_cast<std::size_t>(opts.jobs) && !ready.empty()) {
      SweepPoint p = ready.front();
      ready.erase(ready.begin());
      started.insert(p.folder);
      const pid_t pid = start_point(spec, p, opts);
      if (pid < 0) {
        finished(false, p.cost);
        continue;
      }
      mine.emplace(pid, std::move(p));
    }
    while (!idle.empty() && !ready.empty()) {
      const int to = idle.back();
      idle.pop_back();
      started.insert(ready.front().folder);
      give(to, point_message(ready.front()));
      at_worker.emplace(to, ready.front());
      ready.erase(ready.begin());
    }
    if (mine.empty() && at_worker.empty() && ready.empty()) {
      for (int to : idle) give(to, "");  // nothing runs and nothing is offered: done
      workers_left -= static_cast<int>(idle.size());
      idle.clear();
      if (workers_left == 0) break;
    }
    int flag = 0;
    MPI_Status st;
    MPI_Iprobe(MPI_ANY_SOURCE, kTagAsk, MPI_COMM_WORLD, &flag, &st);
    if (flag) {
      busy = true;
      int msg[2];
      MPI_Recv(msg, 2, MPI_INT, st.MPI_SOURCE, kTagAsk, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
      if (msg[0] >= 0 && at_worker.count(st.MPI_SOURCE)) {
        const double cost = at_worker.at(st.MPI_SOURCE).cost;
        at_worker.erase(st.MPI_SOURCE);
        ask_offer();
        finished(msg[1] != 0, cost);
      }
      idle.push_back(st.MPI_SOURCE);
    }
    if (!mine.empty()) {
      int status = 0;
      const pid_t pid = ::waitpid(-1, &status, WNOHANG);
      if (pid > 0 && mine.count(pid)) {
        const double cost = mine.at(pid).cost;
        const bool ok = point_ended(opts.out / mine.at(pid).folder, status);
        mine.erase(pid);
        ask_offer();
        finished(ok, cost);
        busy = true;
      }
    }
    if (!busy) std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  return static_cast<int>(pr.failed);
}

void serve_offers_as_worker(const SweepSpec& spec, const PoolOptions& opts) {
  int msg[2] = {-1, 1};
  for (;;) {
    MPI_Send(msg, 2, MPI_INT, 0, kTagAsk, MPI_COMM_WORLD);
    MPI_Status st;
    MPI_Probe(0, kTagGive, MPI_COMM_WORLD, &st);
    int count = 0;
    MPI_Get_count(&st, MPI_CHAR, &count);
    std::string m(static_cast<std::size_t>(count), '\0');
    MPI_Recv(m.data(), count, MPI_CHAR, 0, kTagGive, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
    if (m.empty()) return;
    const SweepPoint p = point_of_message(m);
    const pid_t pid = start_point(spec, p, opts);
    int status = 0;
    const bool ok = pid > 0 && ::waitpid(pid, &status, 0) == pid && point_ended(opts.out / p.folder, status);
    msg[0] = 0, msg[1] = ok ? 1 : 0;
  }
}
}  // namespace

int run_offered_over_mpi(const SweepSpec& spec, const std::function<std::vector<SweepPoint>()>& offer, const PoolOptions& opts,
                         const std::function<bool()>& prepare, int& rank) {
  return in_mpi(prepare, rank, [&](int ranks) {
    if (rank == 0) return serve_offers_as_rank0(spec, offer, opts, ranks, true, 0);
    serve_offers_as_worker(spec, opts);
    return 0;
  });
}

int run_points_over_mpi(const SweepSpec& spec, const std::vector<SweepPoint>& points, const PoolOptions& opts,
                        const std::function<bool()>& prepare, int& rank, const std::vector<SweepPoint>& candidates,
                        const std::function<std::vector<int>()>& second) {
  return in_mpi(prepare, rank, [&](int ranks) {
    int result = 0;
    // A round is an offer that does not grow: its points not yet done when it starts.
    auto serve = [&](const std::vector<SweepPoint>& round) {
      if (rank != 0) return serve_offers_as_worker(spec, opts);
      std::vector<SweepPoint> todo;
      for (const SweepPoint* p : points_to_run(round, opts.out)) todo.push_back(*p);
      result += serve_offers_as_rank0(
          spec, [&] { return todo; }, opts, ranks, false, round.size() - todo.size());
    };
    serve(points);
    if (second) {
      // Every first-round summary is on disk: rank 0 picks, every rank builds the same list.
      MPI_Barrier(MPI_COMM_WORLD);
      std::vector<int> picked = rank == 0 ? second() : std::vector<int>{};
      int n = static_cast<int>(picked.size());
      MPI_Bcast(&n, 1, MPI_INT, 0, MPI_COMM_WORLD);
      picked.resize(n);
      if (n > 0) MPI_Bcast(picked.data(), n, MPI_INT, 0, MPI_COMM_WORLD);
      std::vector<SweepPoint> round;
      for (int k : picked) {
        round.push_back(candidates.at(static_cast<std::size_t>(k)));
        round.back().index = static_cast<int>(round.size()) - 1;
      }
      if (n > 0) serve(round);
    }
    return result;
  });
}
}  // namespace rheomap
