// A sweep folder's sweep.json as someone else may have written it (its points' summaries small
// real ones): read as `rheomap map` and the report read it. A malformed one must be a
// std::runtime_error naming the folder; a crash or anything else is a finding.
#include <unistd.h>

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>

#include "maps/sweep/sweep_table.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  namespace fs = std::filesystem;
  static const fs::path dir = [] {
    const fs::path d = fs::temp_directory_path() / ("rheomap_fuzz_table_" + std::to_string(::getpid()));
    for (const char* p : {"p000", "p001"}) {
      fs::create_directories(d / p);
      std::ofstream(d / p / "summary.json") << R"({"status": "ok", "phase": "bouncing_bed", "specific_damping_capacity": 1.2,
        "gamma": 7.2, "amplitude_m": 0.002, "frequency_hz": 30.0, "psi": {"value": 1.2, "half_width_95": 0.1, "reported": "1.2 +- 0.1"}})";
    }
    return d;
  }();
  std::ofstream(dir / "sweep.json", std::ios::binary).write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  try {
    const rheomap::SweepTable t = rheomap::read_sweep_table(dir);
    (void)t.ranked_by_psi();
    if (!t.axes.empty() && t.axes.size() <= 3) (void)rheomap::sweep_plane(t);  // a line, a plane or a study
  } catch (const std::runtime_error&) {
  }
  return 0;
}
