// checkpoint.bin as a file someone else may hand us, read for a small fixed scene. The input is the
// state alone: the target puts this scene's header (magic and identity) before it and a correct
// checksum after it, so that the search mutates what the reader takes apart, not the identity
// that would refuse it at once (a wrong identity or a flipped byte under the checksum is a unit
// test's). Damage must be a CheckpointError; a state that passes must step without fault; anything
// else escaping, or a crash, is a finding.
#include <unistd.h>

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>

#include "sim/checkpoint.hpp"
#include "sim/time_step.hpp"

// The scene tests/fuzz/corpus/checkpoint/ was written for (`rheomap run` on this text, killed).
static const char* const kScene =
    "[container]\nsize_m = [0.02, 0.006, 0.02]\n[drive]\namplitude_m = 0.001\nfrequency_hz = 40.0\ncycles = 400\n"
    "record_cycles = 1\n[particles]\ncount = 60\nseed = 3\n[output]\nframes_per_cycle = 4\n[run_control]\nmode = \"fixed\"\n";

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  namespace fs = std::filesystem;
  static const rheomap::Scene scene = rheomap::load_scene_text(kScene, "scene.toml", {});
  static const double dt_s = rheomap::choose_time_step(scene, rheomap::drive_impact_speed_m_s(scene)).dt_s;
  static const fs::path file = fs::temp_directory_path() / ("rheomap_fuzz_checkpoint_" + std::to_string(::getpid()) + ".bin");
  static const std::string header = rheomap::checkpoint_header(scene, dt_s);
  std::string bytes = header + std::string(reinterpret_cast<const char*>(data), size);
  const std::uint64_t sum = rheomap::checkpoint_checksum(bytes);
  bytes.append(reinterpret_cast<const char*>(&sum), sizeof sum);
  std::ofstream(file, std::ios::binary).write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  try {
    rheomap::DriveLoop loop;
    rheomap::RunResult r;
    rheomap::System sys = rheomap::read_checkpoint(file.string(), scene, dt_s, loop, r);
    for (int k = 0; k < 3; ++k) sys.step();
  } catch (const rheomap::CheckpointError&) {
  }
  return 0;
}
