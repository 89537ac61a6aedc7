// A finished run keeps its final state and records more cycles on request (where its analysis
// suspects rolls): the lengthened run is the run that had recorded that long from the start.
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <unistd.h>

#include <gtest/gtest.h>

#include "sim/checkpoint.hpp"
#include "sim/run.hpp"
#include "sim/run_reader.hpp"
#include "tests/sim/test_support.hpp"

namespace fs = std::filesystem;
using namespace rheomap;

namespace {
// 60 spheres in a 20 x 6 x 20 mm box at 40 Hz, run for a fixed number of cycles.
std::string sixty_spheres(int cycles, int record_cycles) {
  return "[container]\nsize_m = [0.02, 0.006, 0.02]\n[drive]\namplitude_m = 0.001\nfrequency_hz = 40.0\ncycles = " +
         std::to_string(cycles) + "\nrecord_cycles = " + std::to_string(record_cycles) +
         "\n[particles]\ncount = 60\nseed = 3\n[output]\nframes_per_cycle = 8\n[run_control]\nmode = \"fixed\"\n";
}
}  // namespace

TEST(RecordingExtension, ALengthenedRecordingEqualsOneThatLongFromTheStart) {
  const fs::path dir = fs::temp_directory_path() / ("rheomap_extension_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  RunOptions opt;
  opt.fill.cache_dir = (dir / "cache").string();
  opt.checkpoint_every_s = 0;

  opt.out_dir = (dir / "lengthened").string();
  opt.keep_final_checkpoint = true;
  const Scene short_scene = test::scene_from(sixty_spheres(6, 2));
  const RunResult first = run_scene(short_scene, opt);
  ASSERT_EQ(first.status, "ok") << first.error;
  ASSERT_TRUE(fs::exists(checkpoint_path(opt.out_dir))) << "the final state is kept";
  EXPECT_EQ(RunReader(run_file_path(opt.out_dir).string()).recorded_cycles(), 2);

  // Killed after the run ended, before its summary: resumed with nothing to drive, it keeps the
  // final state as it was (not a step further on).
  auto bytes = [](const fs::path& f) {
    std::ifstream in(f, std::ios::binary);
    return std::string{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
  };
  const std::string kept = bytes(checkpoint_path(opt.out_dir));
  opt.resume = true;
  const RunResult again = run_scene(short_scene, opt);
  ASSERT_EQ(again.status, "ok") << again.error;
  EXPECT_EQ(again.cycles.size(), 6u);
  EXPECT_EQ(bytes(checkpoint_path(opt.out_dir)), kept);

  opt.keep_final_checkpoint = false;
  opt.recording_extension_cycles = 3;
  const RunResult lengthened = run_scene(short_scene, opt);
  ASSERT_EQ(lengthened.status, "ok") << lengthened.error;
  EXPECT_FALSE(fs::exists(checkpoint_path(opt.out_dir)));

  RunOptions whole_opt;
  whole_opt.fill.cache_dir = opt.fill.cache_dir;
  whole_opt.checkpoint_every_s = 0;
  whole_opt.out_dir = (dir / "whole").string();
  const RunResult whole = run_scene(test::scene_from(sixty_spheres(9, 5)), whole_opt);
  ASSERT_EQ(whole.status, "ok") << whole.error;

  ASSERT_EQ(lengthened.cycles.size(), 9u);
  ASSERT_EQ(whole.cycles.size(), 9u);
  for (std::size_t c = 0; c < 9; ++c) EXPECT_EQ(lengthened.cycles[c].wall_work_J, whole.cycles[c].wall_work_J) << "cycle " << c;
  EXPECT_EQ(lengthened.frames, 40);
  EXPECT_EQ(lengthened.dissipated_per_cycle_J, whole.dissipated_per_cycle_J);  // over the 5 recorded cycles
  const RunReader a(run_file_path(opt.out_dir).string()), b(run_file_path(whole_opt.out_dir).string());
  ASSERT_EQ(a.frames(), b.frames());
  EXPECT_EQ(a.recorded_cycles(), 5);
  EXPECT_EQ(a.times(), b.times());
  for (std::size_t k : {std::size_t{0}, std::size_t{15}, std::size_t{16}, a.frames() - 1}) {
    EXPECT_EQ(a.frame(k).position, b.frame(k).position) << "frame " << k;
    EXPECT_EQ(a.frame(k).velocity, b.frame(k).velocity) << "frame " << k;
  }
  EXPECT_EQ(a.cycles("wall_work_J"), b.cycles("wall_work_J"));
  fs::remove_all(dir);
}
