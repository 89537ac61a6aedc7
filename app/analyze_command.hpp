#pragma once
#include <string>
#include <vector>

#include "maps/analysis/phase_classifier.hpp"

namespace rheomap {
// Analyse a finished run in DIR: fields.h5 and the analysis merged into summary.json (atomically),
// its order parameters into `order` where given. Returns the exit code (0, or 2 with a message).
int analyze_run_dir(const std::string& dir, const std::vector<std::string>& fields, bool quiet,
                    OrderParameters* order = nullptr);
}  // namespace rheomap
