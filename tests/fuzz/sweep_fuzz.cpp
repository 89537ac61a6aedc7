// The sweep-file loader on any text, its base a small valid scene beside it. Bad input must be a
// SceneError; anything else escaping is a finding.
#include <unistd.h>

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>

#include "maps/sweep/sweep_spec.hpp"
#include "sim/scene.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  namespace fs = std::filesystem;
  static const fs::path dir = [] {
    const fs::path d = fs::temp_directory_path() / ("rheomap_fuzz_sweep_" + std::to_string(::getpid()));
    fs::create_directories(d);
    std::ofstream(d / "base.toml") << "[container]\nsize_m = [0.02, 0.006, 0.02]\n[particles]\ncount = 10\n";
    return d;
  }();
  const fs::path file = dir / "sweep.toml";
  std::ofstream(file, std::ios::binary).write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  try {
    const rheomap::SweepSpec s = rheomap::load_sweep(file.string());
    (void)s;
  } catch (const rheomap::SceneError&) {
  }
  return 0;
}
