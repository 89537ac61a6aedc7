#pragma once
// summary.json (DESIGN.md section 5), written last and atomically.
#include <nlohmann/json.hpp>
#include <string>

#include "run.hpp"

namespace rheomap {

nlohmann::json summary_json(const Scene& s, const RunResult& r);
// Write to path via a temporary file and rename, so readers see all of it or nothing.
void write_json_atomically(const std::string& path, const nlohmann::json& j);

}  // namespace rheomap
