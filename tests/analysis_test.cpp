// One run's analysis: damping measures on runs with known answers, the phase rules on synthetic
// order parameters, and the command's bad input.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <filesystem>
#include <cmath>
#include <fstream>
#include <numbers>
#include <nlohmann/json.hpp>

#include "phase_classifier.hpp"
#include "run.hpp"
#include "run_analysis.hpp"

namespace fs = std::filesystem;

namespace rheomap {
namespace {

int shell(const std::string& cmd) {
  const int s = std::system((cmd + " > /dev/null 2>&1").c_str());
  return WIFEXITED(s) ? WEXITSTATUS(s) : -1;
}

nlohmann::json summary(const fs::path& dir) {
  std::ifstream in(dir / "summary.json");
  return nlohmann::json::parse(in);
}

const char* kSmall =
    "[container]\nsize_m = [0.02, 0.006, 0.02]\n[drive]\namplitude_m = 0.0\nfrequency_hz = 40.0\ncycles = 8\n"
    "record_cycles = 4\n[particles]\nfill = \"explicit\"\n"
    "[[particles.explicit]]\nposition_m = [0.005, 0.003, 0.001]\n"
    "[[particles.explicit]]\nposition_m = [0.01, 0.003, 0.004]\nvelocity_m_s = [0.1, 0, 0]\n"
    "[[particles.explicit]]\nposition_m = [0.015, 0.003, 0.006]\n";

TEST(Analysis, NoDriveDissipatesNothingAndPsiIsUndefined) {
  const fs::path dir = fs::temp_directory_path() / ("rheomap_an_a0_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  std::ofstream(dir / "scene.toml") << kSmall;
  ASSERT_EQ(shell(std::string(RHEOMAP_BINARY) + " run " + (dir / "scene.toml").string() + " --out " + (dir / "r").string() + " --quiet"), 0);
  ASSERT_EQ(shell(std::string(RHEOMAP_BINARY) + " analyze " + (dir / "r").string()), 0);
  const auto j = summary(dir / "r");
  EXPECT_EQ(j["dissipated_per_cycle_J"].get<double>(), 0.0);
  EXPECT_TRUE(j["specific_damping_capacity"].is_null());
  EXPECT_TRUE(j["loss_factor"].is_null());
  EXPECT_TRUE(j["damping"].contains("specific_damping_capacity_undefined"));
  EXPECT_TRUE(fs::exists(dir / "r" / "fields.h5"));
  fs::remove_all(dir);
}

TEST(Analysis, BadInputExitsTwo) {
  const fs::path dir = fs::temp_directory_path() / ("rheomap_an_bad_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  std::ofstream(dir / "scene.toml") << kSmall;
  const std::string bin = RHEOMAP_BINARY;
  ASSERT_EQ(shell(bin + " run " + (dir / "scene.toml").string() + " --out " + (dir / "none").string() +
                  " --quiet --set drive.record_cycles=0"), 0);
  EXPECT_EQ(shell(bin + " analyze " + (dir / "none").string()), 2);  // no recorded cycles
  ASSERT_EQ(shell(bin + " run " + (dir / "scene.toml").string() + " --out " + (dir / "ok").string() + " --quiet"), 0);
  EXPECT_EQ(shell(bin + " analyze " + (dir / "ok").string() + " --fields packing_fraction,vorticity"), 2);
  EXPECT_EQ(shell(bin + " analyze " + (dir / "missing").string()), 2);
  fs::remove_all(dir);
}

// The paper scene below Gamma = 1 moves with the floor: solid, no damping, the whole mass, no lag.
TEST(Analysis, PaperSceneBelowGammaOneIsSolid) {
  const fs::path dir = fs::temp_directory_path() / ("rheomap_an_solid_" + std::to_string(::getpid()));
  const Scene s = load_scene_file(std::string(RHEOMAP_SOURCE_DIR) + "/gallery/scenes/paper.toml",
                                  {"drive.amplitude_m=0.0005", "drive.frequency_hz=15", "drive.cycles=8",
                                   "drive.record_cycles=4", "output.frames_per_cycle=8"});
  RunOptions opt;
  opt.out_dir = dir.string();
  opt.fill.cache_dir = (fs::temp_directory_path() / "rheomap_test_cache").string();
  const RunResult r = run_scene(s, opt);
  ASSERT_EQ(r.status, "ok");
  const RunReader run((dir / "run.h5").string());
  const RunAnalysis a = analyse_run(run, AnalysisOptions{});
  EXPECT_EQ(a.phase, "solid");
  ASSERT_TRUE(a.damping.psi.has_value());
  EXPECT_LT(std::fabs(*a.damping.psi), 0.02);
  EXPECT_NEAR(a.damping.apparent_mass_kg.mean / r.total_mass_kg, 1.0, 0.02);
  EXPECT_LT(std::fabs(a.damping.phase_lag_rad.mean), 0.05);
  fs::remove_all(dir);
}

// One synthetic set of order parameters per phase, made for it.
std::vector<std::pair<std::string, OrderParameters>> synthetic() {
  OrderParameters base;
  base.box_height_over_d = 25;
  base.phi_max = 0.55;
  base.flight_fraction = 0.5;
  base.z_at_max_over_d = 2;
  base.phi_floor = 0.5;
  base.phi_lid = 0.0;
  auto with = [&](auto change) {
    OrderParameters o = base;
    change(o);
    return o;
  };
  return {
      {"solid", with([](OrderParameters& o) { o.flight_fraction = 0.0; })},
      {"bouncing_bed", base},
      {"undulations", with([](OrderParameters& o) { o.undulation_over_d = 2.0; })},
      {"leidenfrost", with([](OrderParameters& o) { o.z_at_max_over_d = 10, o.phi_floor = 0.1; })},
      {"buoyancy_convection", with([](OrderParameters& o) { o.z_at_max_over_d = 10, o.phi_floor = 0.1, o.convection = 0.5; })},
      {"bidirectional_leidenfrost",
       with([](OrderParameters& o) { o.z_at_max_over_d = 12, o.phi_floor = 0.1, o.phi_lid = 0.05, o.lid_contact_fraction = 1.0; })},
      {"gas", with([](OrderParameters& o) { o.phi_max = 0.08, o.z_at_max_over_d = 0.5, o.phi_floor = 0.08; })},
  };
}

TEST(Analysis, EachPhaseRuleFiresOnItsOwnSyntheticFieldAndNoOther) {
  const auto cases = synthetic();
  ASSERT_EQ(cases.size(), phase_rules().size());
  for (const auto& [name, op] : cases) {
    for (const auto& rule : phase_rules())
      EXPECT_EQ(rule.holds(op), rule.name == name) << "rule " << rule.name << " on the case made for " << name;
    EXPECT_EQ(classify_phase(op), name);
  }
}

}  // namespace
}  // namespace rheomap

namespace rheomap {
namespace {

TEST(Analysis, RunAnalysesWhenTheSceneAsks) {
  const fs::path dir = fs::temp_directory_path() / ("rheomap_an_ask_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  std::ofstream(dir / "asks.toml") << kSmall << "[output]\nanalyze = true\nfields = [\"packing_fraction\", \"temperature\"]\n";
  std::ofstream(dir / "bad.toml") << kSmall << "[output]\nanalyze = true\nfields = [\"vorticity\"]\n";
  const std::string bin = RHEOMAP_BINARY;
  ASSERT_EQ(shell(bin + " run " + (dir / "asks.toml").string() + " --out " + (dir / "a").string() + " --quiet"), 0);
  EXPECT_TRUE(fs::exists(dir / "a" / "fields.h5"));
  EXPECT_TRUE(summary(dir / "a").contains("phase"));
  EXPECT_EQ(shell(bin + " run " + (dir / "bad.toml").string() + " --out " + (dir / "b").string() + " --quiet"), 2);
  EXPECT_FALSE(fs::exists(dir / "b"));
  fs::remove_all(dir);
}

}  // namespace
}  // namespace rheomap

namespace rheomap {
namespace {

// Frames sit exactly on unshifted bins' edges (at 8 or 16 per cycle into 8 bins); rounding either
// way must not put two frames of a cycle in one bin and none in the next.
TEST(Analysis, FramesOnBinEdgesFillEveryBinEvenly) {
  for (int fpc : {8, 16})
    for (double wobble : {-1e-9, 0.0, 1e-9}) {
      std::vector<int> count(8, 0);
      for (int j = 0; j < fpc; ++j) {
        const double phase = std::fmod(std::numbers::pi / 2 + 2 * std::numbers::pi * j / fpc + wobble + 2 * std::numbers::pi,
                                       2 * std::numbers::pi);
        ++count[phase_bin(phase, 8, fpc)];
      }
      for (int b = 0; b < 8; ++b) EXPECT_EQ(count[b], fpc / 8) << "fpc " << fpc << ", wobble " << wobble << ", bin " << b;
    }
}

// Frames at 8 per cycle into 8 drive-phase bins: every bin of a real run gets its frames.
TEST(Analysis, EveryDrivePhaseBinGetsItsFrames) {
  const fs::path dir = fs::temp_directory_path() / ("rheomap_an_bins_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  std::ofstream(dir / "scene.toml") << kSmall;
  ASSERT_EQ(shell(std::string(RHEOMAP_BINARY) + " run " + (dir / "scene.toml").string() + " --out " + (dir / "r").string() +
                  " --quiet --set drive.amplitude_m=0.001 --set output.frames_per_cycle=8"), 0);
  const RunReader run((dir / "r" / "run.h5").string());
  const RunAnalysis a = analyse_run(run, AnalysisOptions{});
  ASSERT_EQ(a.phase_binned.size(), 8u);
  for (std::size_t b = 0; b < 8; ++b) {
    double mass = 0;
    for (double rho : a.phase_binned[b].density_kg_m3) mass += std::isfinite(rho) ? rho : 0.0;
    EXPECT_GT(mass, 0.0) << "bin " << b << " is empty";
  }
  fs::remove_all(dir);
}

}  // namespace
}  // namespace rheomap
