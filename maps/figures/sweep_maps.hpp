#pragma once
// `rheomap map DIR`: sweep.csv, the ranking, and the pictures, from the points' summaries.
#include <filesystem>

namespace rheomap {

// Exit code: 0, 2 (not a sweep folder, a picture that cannot be drawn).
int write_maps(const std::filesystem::path& dir, bool quiet);

}  // namespace rheomap
