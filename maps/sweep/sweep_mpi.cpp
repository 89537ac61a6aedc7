// Sweeps over MPI ranks: rank 0 deals the points out one at a time as ranks ask (dynamic, so a
// slow point never holds up a rank's queue); every rank runs its points as child processes,
// exactly as a local sweep does, so the outputs are the same.
#include "maps/sweep/sweep_pool.hpp"

#define OMPI_SKIP_MPICXX 1  // the C API only: no libmpi_cxx
#include <mpi.h>
#include <sys/wait.h>

#include <chrono>
#include <map>
#include <thread>

namespace rheomap {
namespace {
constexpr int kTagAsk = 1;   // worker -> 0: {point index just finished or -1, its exit status ok}
constexpr int kTagGive = 2;  // 0 -> worker: a point index, or -1 for "no more"

int serve_as_rank0(const SweepSpec& spec, const std::vector<SweepPoint>& points, const PoolOptions& opts, int ranks) {
  const auto todo = points_to_run(points, opts.out);
  SweepProgress pr = SweepProgress::of(todo);
  pr.earlier = points.size() - todo.size();
  std::size_t next = 0;
  int workers_left = ranks - 1;
  std::map<pid_t, const SweepPoint*> mine;
  const auto t0 = std::chrono::steady_clock::now();
  auto finished = [&](bool ok, double cost) {
    ++pr.done;
    pr.cost_done += cost;
    if (!ok) ++pr.failed;
    pr.left = todo.size() - next;
    pr.elapsed_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    if (opts.progress) opts.progress(pr);
  };
  while (workers_left > 0 || !mine.empty() || next < todo.size()) {
    bool busy = false;
    while (mine.size() < static_cast<std::size_t>(opts.jobs) && next < todo.size()) {
      const pid_t pid = start_point(spec, *todo[next++], opts);
      if (pid < 0) {
        finished(false, todo[next - 1]->cost);  // counted as failed; the workers must still be told when to stop
        continue;
      }
      mine[pid] = todo[next - 1];
      ++pr.running;
    }
    int flag = 0;
    MPI_Status st;
    MPI_Iprobe(MPI_ANY_SOURCE, kTagAsk, MPI_COMM_WORLD, &flag, &st);
    if (flag) {
      busy = true;
      int msg[2];
      MPI_Recv(msg, 2, MPI_INT, st.MPI_SOURCE, kTagAsk, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
      if (msg[0] >= 0) --pr.running, finished(msg[1] != 0, points[msg[0]].cost);
      int give = -1;
      if (next < todo.size())
        give = todo[next++]->index, ++pr.running;
      else
        --workers_left;
      MPI_Send(&give, 1, MPI_INT, st.MPI_SOURCE, kTagGive, MPI_COMM_WORLD);
    }
    int status = 0;
    if (!mine.empty()) {
      const pid_t pid = ::waitpid(-1, &status, WNOHANG);
      if (pid > 0 && mine.count(pid)) {
        const double cost = mine[pid]->cost;
        mine.erase(pid), --pr.running, finished(exited_ok(status), cost), busy = true;
      }
    }
    if (!busy) std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  return static_cast<int>(pr.failed);
}

void serve_as_worker(const SweepSpec& spec, const std::vector<SweepPoint>& points, const PoolOptions& opts) {
  int msg[2] = {-1, 1};
  for (;;) {
    MPI_Send(msg, 2, MPI_INT, 0, kTagAsk, MPI_COMM_WORLD);
    int index = -1;
    MPI_Recv(&index, 1, MPI_INT, 0, kTagGive, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
    if (index < 0) return;
    const pid_t pid = start_point(spec, points.at(static_cast<std::size_t>(index)), opts);
    int status = 0;
    const bool ok = pid > 0 && ::waitpid(pid, &status, 0) == pid && exited_ok(status);
    msg[0] = index, msg[1] = ok ? 1 : 0;
  }
}
}  // namespace

int run_points_over_mpi(const SweepSpec& spec, const std::vector<SweepPoint>& points, const PoolOptions& opts,
                        const std::function<bool()>& prepare, int& rank, const std::vector<SweepPoint>& candidates,
                        const std::function<std::vector<int>()>& second) {
  MPI_Init(nullptr, nullptr);
  int ranks = 1;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  MPI_Comm_size(MPI_COMM_WORLD, &ranks);
  int go = 1;
  if (rank == 0) go = prepare() ? 1 : 0;
  MPI_Bcast(&go, 1, MPI_INT, 0, MPI_COMM_WORLD);
  int result = go ? 0 : -2;
  auto serve = [&](const std::vector<SweepPoint>& round) {
    if (rank == 0)
      result += serve_as_rank0(spec, round, opts, ranks);
    else
      serve_as_worker(spec, round, opts);
  };
  if (go) serve(points);
  if (go && second) {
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
  MPI_Barrier(MPI_COMM_WORLD);
  MPI_Finalize();
  return result;
}
}  // namespace rheomap
