// The scene loader on any text: the TOML, then after a line "---" one --set override per line. Bad
// input must be a SceneError (exit 2 with the key named); anything else escaping is a finding.
#include <cstdint>
#include <cstdlib>
#include <sstream>
#include <string>
#include <vector>

#include "sim/scene.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string input(reinterpret_cast<const char*>(data), size);
  const std::size_t cut = input.find("\n---\n");
  const std::string text = input.substr(0, cut);
  std::vector<std::string> overrides;
  if (cut != std::string::npos) {
    std::istringstream lines(input.substr(cut + 5));
    for (std::string line; std::getline(lines, line);)
      if (!line.empty()) overrides.push_back(line);
  }
  try {
    const rheomap::Scene s = rheomap::load_scene_text(text, "fuzz.toml", overrides);
    (void)s;
  } catch (const rheomap::SceneError&) {
  }
  return 0;
}
