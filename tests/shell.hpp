#pragma once
// Running the rheomap command from a test: its exit code, output discarded.
#include <sys/wait.h>

#include <cstdlib>
#include <string>

inline int shell(const std::string& cmd) {
  const int s = std::system((cmd + " > /dev/null 2>&1").c_str());
  return WIFEXITED(s) ? WEXITSTATUS(s) : -1;
}
