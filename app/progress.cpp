#include "app/progress.hpp"

#include <unistd.h>

#include <cstdio>

namespace rheomap {

ProgressLine::ProgressLine(bool quiet) : quiet_(quiet), tty_(::isatty(2)) {}

std::string format_duration(double s) {
  char b[32];
  if (s < 60)
    std::snprintf(b, sizeof b, "%.0fs", s);
  else if (s < 3600)
    std::snprintf(b, sizeof b, "%dm%02ds", int(s) / 60, int(s) % 60);
  else
    std::snprintf(b, sizeof b, "%dh%02dm", int(s) / 3600, int(s) / 60 % 60);
  return b;
}

void ProgressLine::update(const RunProgress& p) {
  // Short runs stay silent; long ones say where they are.
  if (quiet_ || p.wall_s < 3.0) return;
  if (!tty_ && p.wall_s - last_print_wall_s_ < 10.0) return;
  last_print_wall_s_ = p.wall_s;
  char line[300];
  if (p.stage == "settling") {
    // Rest needs both: t past two fall times from the lid, and the kinetic energy below its bound.
    std::snprintf(line, sizeof line,
                  "settling: t = %.3f s simulated (at rest from %.3f s, at most %.1f s), kinetic energy %.1e of m g d "
                  "a sphere (rest: %.0e), %s elapsed",
                  p.t_s, p.rest_from_t_s, p.t_end_s, p.energy_ratio, p.energy_ratio_at_rest, format_duration(p.wall_s).c_str());
  } else {
    const double frac = p.t_end_s > 0 ? p.t_s / p.t_end_s : 0;
    const double eta = frac > 0 ? (1 - frac) / frac * p.stage_wall_s : 0;
    std::snprintf(line, sizeof line, "driving: t = %.3f / %.3f s (%4.1f%%), ETA %s, %.2e particle-steps/s", p.t_s, p.t_end_s,
                  100 * frac, format_duration(eta).c_str(), p.particle_steps_per_s);
  }
  std::fprintf(stderr, tty_ ? "\r%-100s" : "%s\n", line);
  shown_ = true;
}

void ProgressLine::finish() {
  if (shown_ && tty_) std::fprintf(stderr, "\n");
}

}  // namespace rheomap
