#include "app/output_folder.hpp"

#include <unistd.h>

#include <filesystem>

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
  // Some file systems refuse what access() allows (/proc, /sys): try the folder itself.
  if (!fs::exists(out, ec)) {
    if (!fs::create_directories(out, ec) || ec) return path + ": cannot be made (" + ec.message() + ")";
    for (fs::path q = out; q != p && !q.empty(); q = q.parent_path()) fs::remove(q, ec);  // made again when the run writes:
                                                                                       // bad input leaves no folder behind
  }
  return "";
}

}  // namespace rheomap
