#include "app/point_process.hpp"

#include <fcntl.h>
#include <spawn.h>

#include <cstdio>
#include <cstring>
#include <filesystem>
#include <string>
#include <vector>

#include "app/progress.hpp"

extern char** environ;

namespace rheomap {

namespace {

// The program that runs this sweep: its path can be replaced or removed by a rebuild while the sweep
// runs, the file the kernel loaded cannot, so every point runs the same build (and reads its checkpoints).
constexpr const char* kThisProgram = "/proc/self/exe";

// The program's path as `ps` should show it, without the " (deleted)" the kernel adds once it is gone.
std::string this_program_name() {
  std::error_code ec;
  std::string name = std::filesystem::read_symlink(kThisProgram, ec).string();
  if (ec) return "rheomap";
  const std::string deleted = " (deleted)";
  if (name.ends_with(deleted)) name.resize(name.size() - deleted.size());
  return name;
}

}  // namespace

pid_t start_point_process(const PointJob& job) {
  const std::string self = this_program_name();
  std::vector<std::string> args = {self,
                                   "run",
                                   job.scene,
                                   "--out",
                                   job.dir.string(),
                                   "--quiet",
                                   "--cache-dir",
                                   job.cache_dir,
                                   "--set",
                                   "output.analyze=true",
                                   "--threads",
                                   "1"};  // the points share the cores: one thread each
  for (const auto& o : job.overrides) args.insert(args.end(), {"--set", o});
  // One bed: the caller (a sweep, a replica set) runs the point's replicas as points of their own.
  args.insert(args.end(), {"--set", "run_control.replicas=1"});
  if (job.resume) args = {self, "run", "--resume", job.dir.string(), "--quiet"};
  // Made here: the run's log is opened in it before the run starts.
  std::error_code ec;
  std::filesystem::create_directories(job.dir, ec);
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  // What the run says on stderr goes to the point's log, begun afresh unless the run resumes.
  posix_spawn_file_actions_t files;
  posix_spawn_file_actions_init(&files);
  const std::string log = point_log_path(job.dir).string();
  posix_spawn_file_actions_addopen(&files, 2, log.c_str(), O_WRONLY | O_CREAT | (job.resume ? O_APPEND : O_TRUNC), 0644);
  pid_t pid = 0;
  const int failed = posix_spawn(&pid, kThisProgram, &files, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&files);
  if (failed) std::fprintf(stderr, "rheomap: cannot start the run in %s (%s)\n", job.dir.string().c_str(), std::strerror(failed));
  return failed ? -1 : pid;
}

void print_sweep_progress(const SweepProgress& p, std::size_t earlier) {
  const double eta = p.eta_s();
  // A refined map knows only the points its plan asks for so far: what is left is a lower bound.
  const char* at_least = p.open_ended ? ">= " : "";
  std::fprintf(stderr, "sweep: %zu done (%zu earlier), %zu running, %s%zu left, %s elapsed, ETA %s%s%s\n", p.done,
               p.earlier + earlier, p.running, at_least, p.left, format_duration(p.elapsed_s).c_str(), at_least,
               p.done ? format_duration(eta).c_str() : "?",
               p.failed ? (", " + std::to_string(p.failed) + " failed").c_str() : "");
}

SweepRunOptions sweep_run_options(const std::string& cache_dir, int jobs, bool quiet) {
  SweepRunOptions o;
  o.cache_dir = cache_dir;
  o.jobs = jobs;
  o.launch = start_point_process;
  if (!quiet) o.progress = print_sweep_progress;
  return o;
}

}  // namespace rheomap
