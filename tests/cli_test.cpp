// The rheomap command as a user meets it: bad input, what a run writes, the scene reference.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "h5.hpp"
#include "scene.hpp"

namespace fs = std::filesystem;

namespace {

struct Result {
  int code;
  std::string err;
};

fs::path temp_dir(const std::string& name) {
  fs::path p = fs::temp_directory_path() / ("rheomap_cli_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(p);
  fs::create_directories(p);
  return p;
}

Result run(const std::string& args) {
  const std::string cmd = std::string(RHEOMAP_BINARY) + " " + args + " 2>&1";
  FILE* f = ::popen(cmd.c_str(), "r");
  std::string out;
  char buf[4096];
  while (std::size_t n = std::fread(buf, 1, sizeof buf, f)) out.append(buf, n);
  const int status = ::pclose(f);
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, out};
}

const char* kSmall =
    "[container]\nsize_m = [0.02, 0.006, 0.02]\n[drive]\namplitude_m = 0.001\nfrequency_hz = 40.0\ncycles = 2\n"
    "record_cycles = 1\n[particles]\nfill = \"explicit\"\n"
    "[[particles.explicit]]\nposition_m = [0.005, 0.003, 0.002]\n"
    "[[particles.explicit]]\nposition_m = [0.01, 0.003, 0.004]\nvelocity_m_s = [0.1, 0, 0]\n"
    "[[particles.explicit]]\nposition_m = [0.015, 0.003, 0.006]\n";

struct BadCase {
  std::string name, scene_extra, set, key;
};

TEST(Cli, BadInputNamesTheKeyExitsTwoAndWritesNothing) {
  const fs::path dir = temp_dir("bad");
  const std::vector<BadCase> cases = {
      {"unknown key", "[numerics]\nstifness_scale = 1e-3\n", "", "numerics.stifness_scale"},
      {"wrong type", "", "drive.frequency_hz='fast'", "drive.frequency_hz"},
      {"zero size", "", "container.size_m=[0.02,0.0,0.02]", "container.size_m"},
      {"negative diameter", "", "particles.diameter_m=-0.002", "particles.diameter_m"},
      {"restitution above 1", "", "contact.restitution=1.5", "contact.restitution"},
      {"restitution zero", "", "contact.wall.restitution=0.0", "contact.wall.restitution"},
      {"negative friction", "", "contact.friction=-0.1", "contact.friction"},
      {"too many particles", "[particles]\ncount = 100000\n", "", "particles.count"},
      {"recorded more than run", "", "drive.record_cycles=5", "drive.record_cycles"},
      {"integer expected", "", "drive.cycles=2.5", "drive.cycles"},
      {"unknown material", "", "particles.material='unobtainium'", "particles.material"},
  };
  for (const auto& c : cases) {
    const fs::path scene = dir / "scene.toml";
    // A scene of its own ([particles] ...) or the small scene with a section added.
    std::ofstream(scene) << (c.scene_extra.find("[particles]") == 0 ? c.scene_extra : std::string(kSmall) + c.scene_extra);
    const fs::path out = dir / "out";
    std::string args = "run " + scene.string() + " --out " + out.string();
    if (!c.set.empty()) args += " --set " + c.set;
    const Result r = run(args);
    EXPECT_EQ(r.code, 2) << c.name << ": " << r.err;
    EXPECT_NE(r.err.find(c.key), std::string::npos) << c.name << ": message does not name " << c.key << ": " << r.err;
    EXPECT_NE(r.err.find(scene.string()), std::string::npos) << c.name << ": message does not name the file";
    EXPECT_FALSE(fs::exists(out)) << c.name << ": an output folder was written";
  }
  const Result missing = run("run " + (dir / "nope.toml").string() + " --out " + (dir / "out").string());
  EXPECT_EQ(missing.code, 2);
  fs::remove_all(dir);
}

nlohmann::json read_json(const fs::path& p) {
  std::ifstream in(p);
  return nlohmann::json::parse(in);
}

bool has(const nlohmann::json& list, const std::string& name) {
  for (const auto& x : list)
    if (x == name) return true;
  return false;
}

TEST(Cli, OnlyWhatTheSceneNeedsIsComputedAndWritten) {
  const fs::path dir = temp_dir("active");
  std::ofstream(dir / "scene.toml") << kSmall;
  struct Case {
    std::string set;
    bool rotation, tangential, rolling;
  };
  for (const Case& c : {Case{"--set contact.friction=0 --set contact.rolling_friction=0", false, false, false},
                        Case{"--set contact.rolling_friction=0", true, true, false},
                        Case{"--set contact.friction=0", true, false, true}, Case{"", true, true, true}}) {
    const fs::path out = dir / "out";
    const Result r = run("run " + (dir / "scene.toml").string() + " --out " + out.string() + " --quiet " + c.set);
    ASSERT_EQ(r.code, 0) << r.err;
    const auto j = read_json(out / "summary.json");
    EXPECT_EQ(has(j["active"], "rotation"), c.rotation) << c.set;
    EXPECT_EQ(has(j["active"], "mindlin_tangential"), c.tangential) << c.set;
    EXPECT_EQ(has(j["active"], "rolling_friction"), c.rolling) << c.set;
    rheomap::h5::Handle f = rheomap::h5::open_file_read((out / "run.h5").string());
    EXPECT_EQ(rheomap::h5::exists(f, "/particles/angular_velocity"), c.rotation) << c.set;
    EXPECT_TRUE(rheomap::h5::exists(f, "/particles/position"));
    EXPECT_EQ(rheomap::h5::dims(f, "/particles/position")[0], 8u);  // 1 cycle x 8 frames
    EXPECT_TRUE(fs::exists(out / "run.xdmf"));
    for (const char* key : {"amplitude_m", "frequency_hz", "gamma", "shaking_strength", "dt_s", "steps", "wall_s",
                            "particle_steps_per_s", "energy_balance_residual", "max_overlap_over_d",
                            "hertz_overlap_over_d", "hertz_overlap_real_over_d", "dissipated_per_cycle_J", "energy_J",
                            "active", "version", "status"})
      EXPECT_TRUE(j.contains(key)) << key;
    fs::remove_all(out);
  }
  fs::remove_all(dir);
}

TEST(Cli, SceneReferenceInDocsIsCurrent) {
  std::ifstream in(std::string(RHEOMAP_SOURCE_DIR) + "/docs/scene.md");
  std::stringstream doc;
  doc << in.rdbuf();
  EXPECT_EQ(doc.str(), rheomap::scene_reference_markdown()) << "regenerate: build/rheomap scene-keys > docs/scene.md";
}

TEST(Cli, PaperSceneLoadsWithThePapersSetup) {
  const rheomap::Scene s = rheomap::load_scene_file(std::string(RHEOMAP_SOURCE_DIR) + "/gallery/scenes/paper.toml");
  EXPECT_EQ(s.count, 2000);
  EXPECT_DOUBLE_EQ(s.diameter_m, 0.002);
  EXPECT_DOUBLE_EQ(s.size_m.x, 0.100);
  EXPECT_DOUBLE_EQ(s.size_m.y, 0.006);
  EXPECT_DOUBLE_EQ(s.size_m.z, 0.050);
  EXPECT_DOUBLE_EQ(s.material("steel").density_kg_m3, 7800);
  EXPECT_DOUBLE_EQ(s.pair.restitution, 0.92);
  EXPECT_DOUBLE_EQ(s.wall.restitution, 0.92);
  EXPECT_DOUBLE_EQ(s.pair.friction, 0.3);
  EXPECT_DOUBLE_EQ(s.wall.friction, 0.3);
  EXPECT_DOUBLE_EQ(s.pair.rolling_friction, 0.01);
  EXPECT_EQ(s.wall_material, "perspex");
}

}  // namespace
