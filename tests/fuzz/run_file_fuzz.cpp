// run.h5 as a file someone else may hand us: opened, and every series the analysis and the
// pictures read taken once, the frames included. A malformed file must be an h5::Error (exit 2,
// the file named); anything else escaping, or a crash, is a finding (inside libhdf5 itself: said
// so in docs/robustness.md, the input kept aside).
#include <unistd.h>

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>

#include "sim/h5.hpp"
#include "sim/run_reader.hpp"
#include "sim/scene.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  namespace fs = std::filesystem;
  static const fs::path file = fs::temp_directory_path() / ("rheomap_fuzz_run_" + std::to_string(::getpid()) + ".h5");
  std::ofstream(file, std::ios::binary).write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  try {
    const rheomap::RunReader run(file.string());
    for (std::size_t k = 0; k < run.frames() && k < 4; ++k) (void)run.frame(k);
    if (run.frames() > 0) (void)run.frame(run.frames() - 1), (void)run.cycle_of_frame(run.frames() - 1);
    for (const char* name : {"time_s", "container_z_m", "container_vz_m_s", "kinetic_J", "gravitational_J", "elastic_J",
                             "wall_work_J", "wall_impulse_Ns", "wall_work_by_wall_J"})
      (void)run.energy(name);
    for (const char* name : {"index", "t_start_s", "wall_work_J", "normal_damping_J", "max_overlap_over_d"}) (void)run.cycles(name);
    (void)run.total_mass_kg(), (void)run.recorded_cycles();
  } catch (const rheomap::h5::Error&) {
  } catch (const rheomap::SceneError&) {  // the scene it holds, checked like any scene
  }
  return 0;
}
