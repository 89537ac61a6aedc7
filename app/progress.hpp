#pragma once
// The progress line on stderr: redrawn in place on a terminal, a line every 10 s otherwise.
#include <string>

#include "sim/run.hpp"

namespace rheomap {

class ProgressLine {
 public:
  explicit ProgressLine(bool quiet);
  void update(const RunProgress& p);
  void finish();

 private:
  bool quiet_, tty_, shown_ = false;
  double last_print_wall_s_ = -1e9;
};

std::string format_duration(double seconds);

}  // namespace rheomap
