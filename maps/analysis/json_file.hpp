#pragma once
// Reading and writing a JSON file whole: what the JSON records (summary.json, sweep.json) share.
#include <filesystem>
#include <nlohmann/json.hpp>
#include <optional>

namespace rheomap {

// Via a temporary file and a rename, so readers see all of it or nothing.
void write_json_atomically(const std::filesystem::path& path, const nlohmann::json& j);
// nullopt when the file is missing or not (yet) valid JSON.
std::optional<nlohmann::json> read_json_file(const std::filesystem::path& path);

}  // namespace rheomap
