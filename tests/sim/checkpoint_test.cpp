// A checkpoint is trusted only when it is whole: cut short, a flipped byte, or a sealed file whose
// state does not fit the scene are each "damaged"; one written for another scene or step is refused
// as such; and a run resuming from a damaged one sets it aside and runs afresh, to the same result
// as a run never stopped.
#include <unistd.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <limits>
#include <string>

#include <gtest/gtest.h>

#include "sim/checkpoint.hpp"
#include "sim/run.hpp"
#include "tests/sim/test_support.hpp"

namespace fs = std::filesystem;
using namespace rheomap;

namespace {

const char* const kScene =
    "[container]\nsize_m = [0.02, 0.006, 0.02]\n[drive]\namplitude_m = 0.001\nfrequency_hz = 40.0\ncycles = 3\n"
    "record_cycles = 1\n[particles]\ncount = 60\nseed = 3\n[output]\nframes_per_cycle = 4\n[run_control]\nmode = \"fixed\"\n";

std::string bytes_of(const fs::path& f) {
  std::ifstream in(f, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}
void write(const fs::path& f, const std::string& b) { std::ofstream(f, std::ios::binary) << b; }

// The file's body (without its checksum), changed by `edit`, sealed again with a correct checksum.
std::string resealed(std::string file, void (*edit)(std::string& body)) {
  file.resize(file.size() - sizeof(std::uint64_t));
  edit(file);
  const std::uint64_t sum = checkpoint_checksum(file);
  file.append(reinterpret_cast<const char*>(&sum), sizeof sum);
  return file;
}
// Where the state begins: after the magic (8 bytes) and the identity (its length, then its text).
std::size_t state_at(const std::string& body) {
  std::size_t len = 0;
  std::memcpy(&len, body.data() + 8, sizeof len);
  return 8 + sizeof len + len;
}

struct CheckpointFile : ::testing::Test {
  fs::path dir = fs::temp_directory_path() / ("rheomap_checkpoint_" + std::to_string(::getpid()));
  Scene scene = test::scene_from(kScene);
  RunOptions opt;
  RunResult whole;
  std::string kept;  // the final checkpoint of a whole run
  void SetUp() override {
    fs::remove_all(dir);
    opt.fill.cache_dir = (dir / "cache").string();
    opt.checkpoint_every_s = 0;
    opt.out_dir = (dir / "run").string();
    opt.keep_final_checkpoint = true;
    whole = run_scene(scene, opt);
    ASSERT_EQ(whole.status, "ok") << whole.error;
    kept = bytes_of(checkpoint_path(opt.out_dir));
    ASSERT_GT(kept.size(), 1000u);
  }
  void TearDown() override { fs::remove_all(dir); }
  // What reading `file` throws: "" when it reads.
  std::string read_problem(const std::string& file, bool* damaged = nullptr, double dt_s = 0) {
    const fs::path f = dir / "probe.bin";
    write(f, file);
    DriveLoop loop;
    RunResult r;
    try {
      (void)read_checkpoint(f.string(), scene, dt_s > 0 ? dt_s : whole.time_step.dt_s, loop, r);
      return "";
    } catch (const CheckpointDamaged& e) {
      if (damaged) *damaged = true;
      return e.what();
    } catch (const CheckpointError& e) {
      if (damaged) *damaged = false;
      return e.what();
    }
  }
};

TEST_F(CheckpointFile, AWholeCheckpointReadsAndEveryDamageIsToldApart) {
  EXPECT_EQ(read_problem(kept), "");
  bool damaged = false;
  EXPECT_NE(read_problem(kept.substr(0, kept.size() / 2), &damaged).find("checksum"), std::string::npos);
  EXPECT_TRUE(damaged);
  for (std::size_t at : {std::size_t{20}, kept.size() / 3, kept.size() - 20}) {  // one bit anywhere
    std::string flipped = kept;
    flipped[at] = static_cast<char>(flipped[at] ^ 0x10);
    damaged = false;
    EXPECT_NE(read_problem(flipped, &damaged).find("checksum fails"), std::string::npos) << at;
    EXPECT_TRUE(damaged) << at;
  }
  EXPECT_NE(read_problem("rheockp1", &damaged).find("cut short"), std::string::npos);
  EXPECT_NE(read_problem("not a checkpoint at all", &damaged).find("not a rheomap checkpoint"), std::string::npos);
  EXPECT_TRUE(damaged);
  // Sealed by something else: a checksum that holds over a state that does not fit the scene.
  EXPECT_NE(read_problem(resealed(kept, [](std::string& b) {
              std::size_t n = 0;
              std::memcpy(&n, b.data() + state_at(b), sizeof n);
              ++n;
              std::memcpy(b.data() + state_at(b), &n, sizeof n);
            }), &damaged).find("holds another number of spheres"), std::string::npos);
  EXPECT_TRUE(damaged);
  EXPECT_NE(read_problem(resealed(kept, [](std::string& b) {  // the first sphere's x: after n and the array's length
              const double nan = std::numeric_limits<double>::quiet_NaN();
              std::memcpy(b.data() + state_at(b) + 2 * sizeof(std::size_t), &nan, sizeof nan);
            }), &damaged).find("not finite"), std::string::npos);
  EXPECT_TRUE(damaged);
  EXPECT_NE(read_problem(resealed(kept, [](std::string& b) { b.append("x"); }), &damaged).find("trailing bytes"),
            std::string::npos);
  EXPECT_TRUE(damaged);
  // Whole, but another time step's: refused, not set aside (the user decides).
  EXPECT_NE(read_problem(kept, &damaged, 0.5 * whole.time_step.dt_s).find("another build"), std::string::npos);
  EXPECT_FALSE(damaged);
}

TEST_F(CheckpointFile, ARunResumingFromADamagedCheckpointSetsItAsideAndRunsAfresh) {
  std::string flipped = kept;
  flipped[kept.size() / 2] = static_cast<char>(flipped[kept.size() / 2] ^ 0x01);
  write(checkpoint_path(opt.out_dir), flipped);
  RunOptions resume = opt;
  resume.resume = true;
  resume.keep_final_checkpoint = false;
  resume.recording_extension_cycles = 2;  // asked of the damaged state; a fresh run records its own
  const RunResult again = run_scene(scene, resume);
  ASSERT_EQ(again.status, "ok") << again.error;
  EXPECT_NE(again.checkpoint_set_aside.find("checksum fails"), std::string::npos) << again.checkpoint_set_aside;
  EXPECT_NE(again.checkpoint_set_aside.find("started afresh"), std::string::npos);
  EXPECT_EQ(bytes_of(checkpoint_path(opt.out_dir).string() + ".damaged"), flipped);  // kept for a look
  EXPECT_FALSE(fs::exists(checkpoint_path(opt.out_dir)));
  // The fresh run is the whole run again, step for step.
  EXPECT_EQ(again.steps, whole.steps);
  EXPECT_EQ(again.cycles.size(), whole.cycles.size());
  EXPECT_EQ(again.dissipated_per_cycle_J, whole.dissipated_per_cycle_J);
  EXPECT_TRUE(whole.checkpoint_set_aside.empty());
}

}  // namespace
