#include "app/output_folder.hpp"

#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>

#include <filesystem>
#include <string>

namespace rheomap {
namespace fs = std::filesystem;

std::string output_folder_problem(const std::string& path) {
  std::error_code ec;
  const fs::path out = fs::absolute(path, ec);
  if (ec) return path + ": not a usable output folder (" + ec.message() + ")";
  if (fs::exists(out, ec) && !fs::is_directory(out, ec)) return path + ": exists and is not a folder";
  fs::path p = out;
  while (!p.empty() && !fs::exists(p, ec)) {
    if (p == p.parent_path()) break;
    p = p.parent_path();
  }
  if (!fs::is_directory(p, ec)) return path + ": cannot be made (" + p.string() + " is not a folder)";
  if (::access(p.c_str(), W_OK | X_OK) != 0) return path + ": cannot be made or written (" + p.string() + " is not writable)";
  // Some file systems refuse what access() allows (/proc, /sys): make a folder of our own where `out`
  // would be (never `out` itself: runs probing one tree at once must not remove each other's folders).
  if (!fs::exists(out, ec)) {
    std::string probe = (p / ".rheomap-probe-XXXXXX").string();
    if (::mkdtemp(probe.data()) == nullptr) return path + ": cannot be made (" + std::strerror(errno) + ")";
    fs::remove(probe, ec);
  }
  return "";
}

}  // namespace rheomap
