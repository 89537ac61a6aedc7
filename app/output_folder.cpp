#include "app/output_folder.hpp"

#include <unistd.h>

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
  // Some file systems refuse what access() allows (/proc, /sys): make a folder where `out` would be
  // made. Named for this process, so that runs probing the same tree at once (a sweep's ranks, a point
  // and its replicas) never remove a folder another one made; the run makes `out` when it writes, and
  // bad input leaves no folder behind.
  if (!fs::exists(out, ec)) {
    const fs::path probe = p / (".rheomap-probe-" + std::to_string(::getpid()));
    if (!fs::create_directory(probe, ec) || ec) return path + ": cannot be made (" + ec.message() + ")";
    fs::remove(probe, ec);
  }
  return "";
}

}  // namespace rheomap
