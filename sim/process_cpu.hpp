#pragma once
// The CPU time this process has used: what a run costs on a shared machine, where wall time ranks
// runs only roughly.
#include <sys/resource.h>

namespace rheomap {

// User + system seconds of a resource record.
inline double cpu_seconds(const rusage& u) {
  auto s = [](const timeval& t) { return static_cast<double>(t.tv_sec) + 1e-6 * static_cast<double>(t.tv_usec); };
  return s(u.ru_utime) + s(u.ru_stime);
}

// User + system seconds of this process, every thread.
inline double process_cpu_s() {
  rusage u{};
  ::getrusage(RUSAGE_SELF, &u);
  return cpu_seconds(u);
}

}  // namespace rheomap
