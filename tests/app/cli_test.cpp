// The rheomap command as a user meets it: bad input, what a run writes, the scene reference.
#include <signal.h>
#include <sys/resource.h>
#include <cerrno>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>

#include <gtest/gtest.h>

#include "render/image.hpp"
#include "sim/h5.hpp"
#include "sim/process_cpu.hpp"
#include "sim/run_reader.hpp"
#include "sim/run_file.hpp"
#include "sim/scene.hpp"
#include "sim/stiffness_raise.hpp"
#include "tests/sim/test_support.hpp"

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
      {"tolerance zero", "", "run_control.tolerance=0.0", "run_control.tolerance"},
      {"tolerance above 1", "", "run_control.tolerance=1.5", "run_control.tolerance"},
      {"negative psi floor", "", "run_control.psi_floor=-0.01", "run_control.psi_floor"},
      {"no replicas", "", "run_control.replicas=0", "run_control.replicas"},
      {"too many replicas", "", "run_control.replicas=5000", "run_control.replicas"},
      {"unknown run mode", "", "run_control.mode='auto'", "run_control.mode"},
      {"unknown replicate rule", "", "run_control.replicate='sometimes'", "run_control.replicate"},
      {"too few stationary cycles", "", "run_control.min_stationary_cycles=2", "run_control.min_stationary_cycles"},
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
    for (const char* key :
         {"amplitude_m", "frequency_hz", "gamma", "shaking_strength", "dt_s", "steps", "wall_s", "particle_steps_per_s",
          "energy_balance_residual", "max_overlap_over_d", "hertz_overlap_over_d", "hertz_overlap_real_over_d",
          "dissipated_per_cycle_J", "energy_J", "active", "version", "status", "process_cpu_s"})
      EXPECT_TRUE(j.contains(key)) << key;
    EXPECT_GT(j["process_cpu_s"].get<double>(), 0.0);  // its cost in core-seconds, settling and analysis included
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
  EXPECT_EQ(s.particles.count, 2000);
  EXPECT_DOUBLE_EQ(s.particles.diameter_m, 0.002);
  EXPECT_DOUBLE_EQ(s.container.size_m.x, 0.100);
  EXPECT_DOUBLE_EQ(s.container.size_m.y, 0.006);
  EXPECT_DOUBLE_EQ(s.container.size_m.z, 0.050);
  EXPECT_DOUBLE_EQ(s.material("steel").density_kg_m3, 7800);
  EXPECT_DOUBLE_EQ(s.contact.pair.restitution, 0.92);
  EXPECT_DOUBLE_EQ(s.contact.wall.restitution, 0.92);
  EXPECT_DOUBLE_EQ(s.contact.pair.friction, 0.3);
  EXPECT_DOUBLE_EQ(s.contact.wall.friction, 0.3);
  EXPECT_DOUBLE_EQ(s.contact.pair.rolling_friction, 0.01);
  EXPECT_EQ(s.container.wall_material, "perspex");
}

TEST(Cli, SetOneElementOfAnArrayKey) {
  const std::string paper = std::string(RHEOMAP_SOURCE_DIR) + "/gallery/scenes/paper.toml";
  const rheomap::Scene s = rheomap::load_scene_file(paper, {"container.size_m[1]=0.004"});
  EXPECT_DOUBLE_EQ(s.container.size_m.y, 0.004);
  EXPECT_DOUBLE_EQ(s.container.size_m.x, 0.100);
  EXPECT_DOUBLE_EQ(s.container.size_m.z, 0.050);
  // A scene without the key: the element replaces one of the documented default's.
  const fs::path dir = temp_dir("element");
  std::ofstream(dir / "scene.toml") << "[particles]\ncount = 10\n";
  const rheomap::Scene d = rheomap::load_scene_file((dir / "scene.toml").string(), {"container.size_m[2]=0.03"});
  EXPECT_DOUBLE_EQ(d.container.size_m.z, 0.03);
  EXPECT_DOUBLE_EQ(d.container.size_m.x, 0.100);
  for (const std::string bad : {"container.size_m[3]=0.01", "container.size_m[-1]=0.01", "container.size_m[x]=0.01",
                                "drive.amplitude_m[0]=0.01", "container.size_m[1]=-0.004"}) {
    try {
      rheomap::load_scene_file(paper, {bad});
      ADD_FAILURE() << bad << " was accepted";
    } catch (const rheomap::SceneError& e) {
      EXPECT_NE(std::string(e.what()).find(bad.substr(0, bad.find('['))), std::string::npos) << bad << ": " << e.what();
    }
  }
  fs::remove_all(dir);
}

}  // namespace

namespace {

std::string capture(const std::string& cmd) {
  FILE* f = ::popen((cmd + " 2>&1").c_str(), "r");
  std::string out;
  char buf[4096];
  while (std::size_t n = std::fread(buf, 1, sizeof buf, f)) out.append(buf, n);
  ::pclose(f);
  return out;
}

// A small driven run with frames: 3 spheres, 2 cycles, the last one recorded at 8 frames.
fs::path small_run(const std::string& name, const std::string& extra = "") {
  const fs::path dir = temp_dir(name);
  std::ofstream(dir / "scene.toml") << kSmall;
  const Result r = run("run " + (dir / "scene.toml").string() + " --out " + (dir / "run").string() + " --quiet " + extra);
  EXPECT_EQ(r.code, 0) << r.err;
  return dir / "run";
}

TEST(Cli, AFolderGivenAsAFileOrAnOutThatCannotBeMadeIsBadInputNamed) {
  const fs::path dir = temp_dir("slips");
  std::ofstream(dir / "scene.toml") << kSmall;
  std::ofstream(dir / "a_file") << "x";
  std::ofstream(dir / "latin1.toml") << "[particles]\nmaterial = '\xc7'\n";  // toml11 3.7 reads past its buffer on this
  struct Slip {
    std::string args, says;
  };
  const std::vector<Slip> slips = {
      {"run " + dir.string() + " --out " + (dir / "o1").string(), "a folder, not a scene file"},
      {"sweep " + dir.string() + " --out " + (dir / "o2").string(), "a folder, not a sweep file"},
      {"run " + (dir / "scene.toml").string() + " --out /proc/rheomap_out", "--out /proc/rheomap_out: cannot be made"},
      {"run " + (dir / "scene.toml").string() + " --out " + (dir / "a_file").string(), "exists and is not a folder"},
      {"run " + (dir / "scene.toml").string() + " --out " + (dir / "a_file" / "deeper").string(), "is not a folder"},
      {"run " + (dir / "latin1.toml").string() + " --out " + (dir / "o3").string(), "not UTF-8 text (byte 24, line 2)"},
      {"run " + (dir / "scene.toml").string() + " --out " + (dir / "o4").string() + " --set particles.material=\xc7",
       "not UTF-8 text"},
  };
  for (const auto& s : slips) {
    const Result r = run(s.args);
    EXPECT_EQ(r.code, 2) << s.args << "\n" << r.err;
    EXPECT_NE(r.err.find(s.says), std::string::npos) << s.args << "\n" << r.err;
  }
  EXPECT_FALSE(fs::exists(dir / "o1"));  // nothing written
  EXPECT_FALSE(fs::exists(dir / "o2"));
  fs::remove_all(dir);
}

TEST(Cli, AWeightlessBedRunsFromItsRandomFill) {
  // No gravity: nothing to settle under and no fall to set the step; the run drives the random fill.
  const fs::path dir = temp_dir("weightless");
  std::ofstream(dir / "scene.toml") << "[container]\nsize_m = [0.02, 0.006, 0.02]\n[drive]\namplitude_m = 0.003\n"
                                       "frequency_hz = 20.0\ncycles = 2\nrecord_cycles = 1\n[particles]\ncount = 30\n"
                                       "diameter_m = 0.002\n[gravity]\ng_m_s2 = [0.0, 0.0, 0.0]\n";
  const Result r = run("run " + (dir / "scene.toml").string() + " --out " + (dir / "run").string() + " --quiet");
  ASSERT_EQ(r.code, 0) << r.err;
  std::ifstream in(dir / "run" / "summary.json");
  const auto j = nlohmann::json::parse(in);
  EXPECT_EQ(j["status"], "ok");
  EXPECT_GT(j["steps"].get<double>(), 0);
  EXPECT_TRUE(std::isfinite(j["energy_balance_residual"].get<double>()));
  bool said = false;
  for (const auto& w : j["warnings"]) said = said || w.get<std::string>().starts_with("no gravity");
  EXPECT_TRUE(said) << j["warnings"].dump();
  // Analysed, it gets no phase label: the rules are written for a bed under gravity.
  ASSERT_EQ(run("analyze " + (dir / "run").string() + " --quiet").code, 0);
  const auto a = read_json(dir / "run" / "summary.json");
  EXPECT_TRUE(a["phase"].is_null()) << a["phase"];
  EXPECT_NE(a["phase_note"].get<std::string>().find("no gravity"), std::string::npos);
  fs::remove_all(dir);
}

TEST(Cli, ScenesAtTheEdgesRunOrAreRefusedNeverNaN) {
  // A small box of 30 spheres (d = 2 mm) at A = 2 mm, f = 30 Hz, taken to each edge: each runs to a
  // finite ledger (the phases' rules apart) or is refused with the key named.
  const std::string base =
      "[container]\nsize_m = [0.02, 0.006, 0.02]\n[drive]\namplitude_m = 0.002\nfrequency_hz = 30.0\ncycles = 2\n"
      "record_cycles = 1\n[particles]\ncount = 30\ndiameter_m = 0.002\n";
  struct Edge {
    std::string name, extra, set, refused_key, warning;
  };
  const std::vector<Edge> edges = {
      {"gravity along x", "[gravity]\ng_m_s2 = [9.81, 0.0, 0.0]\n", "", "", "gravity is not along the drive"},
      {"no drive", "", "drive.amplitude_m=0.0", "", ""},
      {"one sphere", "", "particles.count=1", "", ""},
      {"a box barely larger than its sphere", "", "container.size_m=[0.0021,0.0021,0.0021] --set particles.count=1", "", ""},
      {"two spheres", "", "particles.count=2", "", ""},
      {"a fill too dense to place", "", "particles.count=300", "particles.count", ""},
      {"Gamma 3200", "", "drive.amplitude_m=0.005 --set drive.frequency_hz=400", "", ""},
      {"Gamma 1e-6", "", "drive.amplitude_m=0.00001 --set drive.frequency_hz=5", "", ""},
  };
  for (const auto& e : edges) {
    const fs::path dir = temp_dir("edge");
    std::ofstream(dir / "scene.toml") << base << e.extra;
    const Result r = run("run " + (dir / "scene.toml").string() + " --out " + (dir / "run").string() + " --quiet --no-cache" +
                         (e.set.empty() ? "" : " --set " + e.set));
    if (!e.refused_key.empty()) {
      EXPECT_EQ(r.code, 2) << e.name << "\n" << r.err;
      EXPECT_NE(r.err.find(e.refused_key), std::string::npos) << e.name << "\n" << r.err;
      EXPECT_FALSE(fs::exists(dir / "run")) << e.name;
      continue;
    }
    ASSERT_EQ(r.code, 0) << e.name << "\n" << r.err;
    std::ifstream in(dir / "run" / "summary.json");
    const auto j = nlohmann::json::parse(in);
    EXPECT_EQ(j["status"], "ok") << e.name;
    EXPECT_GT(j["steps"].get<double>(), 0) << e.name;
    EXPECT_TRUE(j["energy_balance_residual"].is_number() && std::isfinite(j["energy_balance_residual"].get<double>())) << e.name;
    EXPECT_LT(std::abs(j["energy_balance_residual"].get<double>()), 1e-2) << e.name;
    if (!e.warning.empty()) {
      bool said = false;
      for (const auto& w : j["warnings"]) said = said || w.get<std::string>().starts_with(e.warning);
      EXPECT_TRUE(said) << e.name << ": " << j["warnings"].dump();
    }
    fs::remove_all(dir);
  }
}

TEST(Cli, OverlapWarningOnlyOutsideWhatTheStudyValidated) {
  // Automatic stiffness (the validated default), the real moduli, and a scale set by hand far below
  // the automatic one: only the last warns.
  for (const char* scale : {"0", "1", "1e-3"}) {
    const fs::path run = small_run(std::string("overlap") + scale, std::string("--set numerics.stiffness_scale=") + scale);
    std::ifstream in(run / "summary.json");
    const auto j = nlohmann::json::parse(in);
    bool warned = false;
    for (const auto& w : j["warnings"])
      warned |= w.get<std::string>().find("stiffness") != std::string::npos ||
                w.get<std::string>().find("largest overlap") != std::string::npos;
    const std::string regime = j["stiffness"]["regime"];
    const std::string s = scale;
    if (s == "0") {
      EXPECT_EQ(regime, "automatic");
      EXPECT_DOUBLE_EQ(j["overlap_warning_over_d"].get<double>(), 1.5 * j["stiffness"]["overlap_target_over_d"].get<double>());
      EXPECT_EQ(warned, j["max_overlap_over_d"].get<double>() > j["overlap_warning_over_d"].get<double>());
    } else if (s == "1") {
      EXPECT_EQ(regime, "real moduli");
      EXPECT_FALSE(warned);
    } else {
      EXPECT_EQ(regime, "set by hand, below the automatic scale");
      EXPECT_LT(j["stiffness"]["scale"].get<double>(), j["stiffness"]["automatic_scale"].get<double>());
      EXPECT_TRUE(warned);
    }
  }
}

// The 60-sphere test scene of the run-control tests: a 20 x 6 x 20 mm box shaken at 40 Hz.
std::string sixty_spheres(const char* amplitude_m, int cycles, int record_cycles) {
  return std::string("[container]\nsize_m = [0.02, 0.006, 0.02]\n[drive]\namplitude_m = ") + amplitude_m +
         "\nfrequency_hz = 40.0\ncycles = " + std::to_string(cycles) + "\nrecord_cycles = " + std::to_string(record_cycles) +
         "\n[particles]\ncount = 60\nseed = 3\n[output]\nframes_per_cycle = 8\n";
}

TEST(Cli, RunControlStopsOnceKnownWithTheLongRunsPsiInsideAndARestingBedAsABound) {
  const fs::path dir = temp_dir("control");
  std::ofstream(dir / "gas.toml") << sixty_spheres("0.001", 200, 2);
  std::ofstream(dir / "rest.toml") << sixty_spheres("0.0003", 40, 2);  // run at 20 Hz: Gamma 0.48
  const std::string cache = " --quiet --set output.analyze=true --cache-dir " + (dir / "cache").string();
  ASSERT_EQ(run("run " + (dir / "gas.toml").string() + " --out " + (dir / "adaptive").string() + cache +
                " --set run_control.tolerance=0.05")
                .code,
            0);
  ASSERT_EQ(
      run("run " + (dir / "gas.toml").string() + " --out " + (dir / "fixed").string() + cache + " --set run_control.mode=fixed")
          .code,
      0);
  const auto adaptive = read_json(dir / "adaptive" / "summary.json"), fixed = read_json(dir / "fixed" / "summary.json");
  EXPECT_EQ(adaptive["run_control"]["stop_reason"], "converged");
  EXPECT_EQ(fixed["run_control"]["stop_reason"], "fixed");
  // The final state kept for the analysis to decide on a longer recording is gone once it has.
  for (const char* run : {"adaptive", "fixed"}) {
    EXPECT_FALSE(fs::exists(dir / run / "checkpoint.bin")) << run;
    EXPECT_EQ(read_json(dir / run / "summary.json")["run_control"]["recorded_cycles"], 2) << run;
  }
  EXPECT_EQ(fixed["run_control"]["cycles_run"], 200);
  const int judged = adaptive["run_control"]["judged_at_cycle"], ran = adaptive["run_control"]["cycles_run"];
  EXPECT_EQ(ran, judged + 2) << "then the recorded cycles";
  EXPECT_LT(ran, 150) << "a gas-like bed of 60 spheres is known to 5 % well before 200 cycles";
  const double psi = adaptive["psi"]["value"], hw = adaptive["psi"]["half_width_95"];
  const double psi_long = fixed["psi"]["value"], hw_long = fixed["psi"]["half_width_95"];
  // psi is the one the run stopped on: judged on the cycles before the recorded ones, to the tolerance.
  EXPECT_EQ(adaptive["psi"]["judged_cycles"], judged);
  EXPECT_EQ(adaptive["damping"]["cycle_series"]["cycles"], judged);
  EXPECT_LE(hw, std::max(0.05 * psi, 0.005));
  // The recorded cycles check it, and say so when they fall outside.
  const double recorded = adaptive["psi"]["recorded_cycles_value"];
  EXPECT_EQ(adaptive["psi"]["drift_after_stop"].get<bool>(),
            std::fabs(recorded - psi) > hw + 3 * adaptive["damping"]["dissipated_per_cycle_J"]["spread"].get<double>() /
                                                 std::sqrt(2.0) / adaptive["damping"]["reference_energy_J"].get<double>());
  // Analysed again, the summary is the same: the analysis's warnings replaced, not repeated.
  ASSERT_EQ(run("analyze " + (dir / "adaptive").string()).code, 0);
  const auto again = read_json(dir / "adaptive" / "summary.json");
  EXPECT_EQ(again["psi"], adaptive["psi"]);
  EXPECT_EQ(again["warnings"], adaptive["warnings"]);
  EXPECT_LE(std::fabs(psi - psi_long), std::hypot(hw, hw_long)) << psi << " +- " << hw << " vs " << psi_long << " +- " << hw_long;
  // The frames lie in the stationary window of psi.
  EXPECT_GE(adaptive["damping"]["cycles_used"][0].get<int>(),
            adaptive["damping"]["cycle_series"]["stationary_from_cycle"].get<int>());

  // A bed shaken below 1 g rests on the floor: stopped once 8 cycles show it, psi a bound.
  ASSERT_EQ(
      run("run " + (dir / "rest.toml").string() + " --out " + (dir / "rest").string() + cache + " --set drive.frequency_hz=20.0")
          .code,
      0);
  const auto rest = read_json(dir / "rest" / "summary.json");
  EXPECT_EQ(rest["run_control"]["stop_reason"], "solid");
  EXPECT_EQ(rest["run_control"]["cycles_run"], 12);
  EXPECT_EQ(rest["psi"]["reported"], "< 0.005");
  EXPECT_TRUE(rest["psi"]["resting_bed"].get<bool>());
  EXPECT_LT(rest["psi"]["value"].get<double>(), 0.005);
  fs::remove_all(dir);
}

TEST(Cli, AReplicaSetPoolsIndependentBedsAndResumesLikeASweep) {
  const fs::path dir = temp_dir("replicas");
  std::ofstream(dir / "scene.toml") << sixty_spheres("0.001", 12, 4);
  const std::string scene = (dir / "scene.toml").string(), out = (dir / "set").string();
  const std::string args = " --quiet --cache-dir " + (dir / "cache").string() + " --set run_control.replicas=3";
  ASSERT_EQ(run("run " + scene + " --out " + out + args).code, 0);
  const auto pool = read_json(fs::path(out) / "replicas.json");
  ASSERT_EQ(pool["beds"].size(), 3u);
  EXPECT_EQ(pool["replicas_asked"], 3);
  std::set<double> psi;
  for (const auto& b : pool["beds"]) psi.insert(b["psi"].get<double>());
  EXPECT_EQ(psi.size(), 3u) << "each replica settles its own bed (seeds 3, 4, 5)";
  double fractions = 0;
  for (const auto& s : pool["states_by_phase"]) fractions += s["fraction"].get<double>();
  EXPECT_NEAR(fractions, 1.0, 1e-12);
  EXPECT_GT(pool["psi"]["spread"].get<double>(), 0);
  {
    const rheomap::RunReader own(out + "/run.h5"), second(out + "/replica_02/run.h5");
    EXPECT_NE(own.frame(0).position, second.frame(0).position);
  }  // closed: the resumed set rewrites replica_02

  // A replica that never finished runs again on --resume; the finished ones are kept.
  const fs::path done = fs::path(out) / "replica_01" / "summary.json";
  const auto stamp = fs::last_write_time(done);
  fs::remove(fs::path(out) / "replica_02" / "summary.json");
  fs::remove(fs::path(out) / "replicas.json");
  const Result resumed = run("run --resume " + out + " --quiet");
  ASSERT_EQ(resumed.code, 0) << resumed.err;
  EXPECT_EQ(fs::last_write_time(done), stamp);
  const auto again = read_json(fs::path(out) / "replicas.json");
  ASSERT_EQ(again["beds"].size(), 3u);
  EXPECT_EQ(again["psi"], pool["psi"]) << "the resumed set pools the same beds";
  fs::remove_all(dir);
}

// A rebuild replaces the binary under a sweep that is running: the points still to start run the same
// build as the first (the one that wrote their checkpoints), not "cannot start the run".
TEST(Cli, ASweepRunsAllItsPointsWhenItsProgramIsRemovedMidway) {
  const fs::path dir = temp_dir("gone");
  std::ofstream(dir / "scene.toml") << kSmall;
  std::ofstream(dir / "sweep.toml") << "base = \"" << (dir / "scene.toml").string()
                                    << "\"\n[grid]\n\"drive.frequency_hz\" = [40.0, 50.0]\n";
  const fs::path copy = dir / "rheomap", out = dir / "sweep";
  fs::copy_file(RHEOMAP_BINARY, copy);
  const pid_t pid = ::fork();
  if (pid == 0) {
    const std::string sweep = (dir / "sweep.toml").string(), o = out.string(), c = (dir / "cache").string();
    ::execl(copy.c_str(), copy.c_str(), "sweep", sweep.c_str(), "--out", o.c_str(), "--jobs", "1", "--quiet",
            "--cache-dir", c.c_str(), static_cast<char*>(nullptr));
    ::_exit(127);
  }
  struct Reaped {  // the sweep is never left running, whatever the test's outcome
    pid_t pid;
    ~Reaped() {
      if (pid > 0) ::kill(pid, SIGKILL), ::waitpid(pid, nullptr, 0);
    }
  } sweep{pid};
  // A point's log is opened as it starts; the second starts only after the first ends.
  for (int k = 0; k < 3000 && !fs::exists(out / "p000" / "run.log"); ++k) ::usleep(10 * 1000);
  ASSERT_TRUE(fs::exists(out / "p000" / "run.log"));
  ASSERT_FALSE(fs::exists(out / "p001" / "run.log")) << "the test must remove the program before the last point starts";
  fs::remove(copy);
  int status = 0;
  ASSERT_EQ(::waitpid(pid, &status, 0), pid);
  sweep.pid = 0;
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 0);
  EXPECT_TRUE(fs::exists(out / "p000" / "summary.json"));
  EXPECT_TRUE(fs::exists(out / "p001" / "summary.json"));
  fs::remove_all(dir);
}

// The CPU time of this process's children that have ended and been waited for.
double children_cpu_s() {
  rusage u{};
  ::getrusage(RUSAGE_CHILDREN, &u);
  return rheomap::cpu_seconds(u);
}

// `rheomap run ARGS...` in a child process, killed with SIGKILL once `ready()` holds and `delay_ms` more
// have passed; true when the kill, not the run's end, stopped it. `used_cpu_s`: the child's CPU time.
template <class Ready>
bool run_killed(const std::vector<std::string>& args, Ready ready, int delay_ms, double* used_cpu_s = nullptr) {
  const pid_t pid = ::fork();
  if (pid == 0) {
    std::vector<std::string> a = {RHEOMAP_BINARY, "run"};
    a.insert(a.end(), args.begin(), args.end());
    std::vector<char*> argv;
    for (auto& s : a) argv.push_back(s.data());
    argv.push_back(nullptr);
    ::execv(argv[0], argv.data());
    ::_exit(127);
  }
  int status = 0;
  rusage used{};
  // Waits for as long as the child takes to get ready (a fixed limit once killed it before it had
  // written its file, on a machine loaded by sanitized builds): ctest's timeout bounds a hang.
  pid_t ended = 0;
  while (!ready() && ((ended = ::wait4(pid, &status, WNOHANG, &used)) == 0 || (ended < 0 && errno == EINTR))) ::usleep(10 * 1000);
  if (ended <= 0) {  // running (or not to be waited for): killed, then reaped
    ::usleep(delay_ms * 1000);
    ::kill(pid, SIGKILL);
    while (::wait4(pid, &status, 0, &used) < 0 && errno == EINTR) {
    }
  }
  if (used_cpu_s) *used_cpu_s = rheomap::cpu_seconds(used);
  return WIFSIGNALED(status);
}

TEST(Cli, AnAdaptiveRunKilledAnywhereResumesToTheSameStop) {
  const fs::path dir = temp_dir("adaptive_resume");
  // Stops converged after ~43 cycles of ~63 (20 recorded after the stop): kills before and after it.
  std::ofstream(dir / "scene.toml") << sixty_spheres("0.001", 200, 20);
  const std::string scene = (dir / "scene.toml").string(), cache = (dir / "cache").string();
  const std::vector<std::string> common = {"--quiet", "--cache-dir", cache, "--set", "run_control.tolerance=0.05"};
  std::vector<std::string> whole_args = {scene, "--out", (dir / "whole").string()};
  whole_args.insert(whole_args.end(), common.begin(), common.end());
  std::string whole_cmd = "run";
  for (const auto& a : whole_args) whole_cmd += " " + a;
  ASSERT_EQ(run(whole_cmd).code, 0);
  const auto whole = read_json(dir / "whole" / "summary.json");
  ASSERT_EQ(whole["run_control"]["stop_reason"], "converged");
  int resumed = 0;
  for (int delay_ms : {300, 1500, 3000, 4500}) {
    const fs::path out = dir / ("killed" + std::to_string(delay_ms));
    std::vector<std::string> args = {scene, "--out", out.string(), "--checkpoint-every", "0.1"};
    args.insert(args.end(), common.begin(), common.end());
    double killed_cpu_s = 0;
    if (!run_killed(
            args, [&] { return fs::exists(out / "checkpoint.bin"); }, delay_ms, &killed_cpu_s))
      continue;  // it finished first
    if (fs::exists(out / "summary.json") && !fs::exists(out / "checkpoint.bin")) {
      // Killed after its last file was written, while the process ended: nothing is left to resume.
      const Result r = run("run --resume " + out.string() + " --quiet");
      EXPECT_EQ(r.code, 2) << r.err;
      EXPECT_NE(r.err.find("has finished"), std::string::npos) << r.err;
      EXPECT_EQ(read_json(out / "summary.json")["run_control"], whole["run_control"]) << delay_ms;
      continue;
    }
    const double cpu_before_s = children_cpu_s();
    const Result r = run("run --resume " + out.string() + " --quiet");
    const double resumed_cpu_s = children_cpu_s() - cpu_before_s;
    ASSERT_EQ(r.code, 0) << "killed after " << delay_ms << " ms: " << r.err;
    ++resumed;
    const auto b = read_json(out / "summary.json");
    for (const char* key : {"steps", "frames", "dissipated_per_cycle_J"}) EXPECT_EQ(b[key], whole[key]) << key << " " << delay_ms;
    // Its cost: the resumed process's CPU and the killed one's up to its last checkpoint (taken every
    // 0.1 s of wall time), never more than both spent.
    const double cost_s = b["process_cpu_s"].get<double>(), spent_s = resumed_cpu_s + killed_cpu_s;
    EXPECT_LE(cost_s, spent_s + 0.01) << delay_ms;
    EXPECT_GE(cost_s, spent_s - std::max(0.3, 0.05 * spent_s)) << delay_ms << ": resumed " << resumed_cpu_s << " s, killed "
                                                          << killed_cpu_s << " s";
    EXPECT_EQ(b["run_control"], whole["run_control"]) << delay_ms;
    const rheomap::RunReader ra((dir / "whole" / "run.h5").string()), rb((out / "run.h5").string());
    ASSERT_EQ(ra.frames(), rb.frames());
    EXPECT_EQ(ra.frame(0).position, rb.frame(0).position);
    EXPECT_EQ(ra.cycles("wall_work_J"), rb.cycles("wall_work_J"));
  }
  EXPECT_GE(resumed, 2) << "the runs ended before the kills";
  fs::remove_all(dir);
}

TEST(Cli, RunKilledMidwayLeavesItsFramesReadable) {
  const fs::path dir = temp_dir("killed");
  std::ofstream(dir / "scene.toml") << sixty_spheres("0.001", 400, 400);
  const std::string scene = (dir / "scene.toml").string(), out = (dir / "run").string();
  // Killed at twelve moments once frames are being written (of about 10 s of work): wherever the
  // kill falls, every frame the reader reports reads back whole, and it loses at most the one
  // being flushed (frames once kept 16 to a compressed chunk, rewritten at each flush: a kill
  // mid-flush lost all 16 about one time in 25 on a loaded machine).
  for (int delay_ms : {0, 10, 30, 70, 110, 150, 190, 230, 320, 410, 530, 650}) {
    fs::remove_all(dir / "run");
    const fs::path h5 = dir / "run" / "run.h5";
    ASSERT_TRUE(run_killed(
        {scene, "--out", out, "--quiet", "--cache-dir", (dir / "cache").string()},
        [&] { return fs::exists(h5) && fs::file_size(h5) > 200000; }, delay_ms))
        << "the run ended before it was killed";
    EXPECT_FALSE(fs::exists(dir / "run" / "summary.json"));  // written last: a killed run has none
    const rheomap::RunReader run((dir / "run" / "run.h5").string());
    ASSERT_GT(run.frames(), 8u) << delay_ms;
    EXPECT_LT(run.frames(), 3200u);
    const rheomap::h5::Handle file = rheomap::h5::open_file_read(h5.string());
    EXPECT_GE(run.frames() + 1, rheomap::h5::dims(file, "/time").at(0)) << "frames lost at delay " << delay_ms;
    for (std::size_t k = run.frames() >= 3 ? run.frames() - 3 : 0; k < run.frames(); ++k) {
      const rheomap::RunFrame f = run.frame(k);
      for (std::size_t i = 0; i < f.position.size(); ++i) ASSERT_TRUE(std::isfinite(f.position[i]) && f.position[i] != 0) << k;
    }
  }
  fs::remove_all(dir);
}

// Killed after a checkpoint, then resumed: the same run, bit for bit, as one never stopped.
TEST(Cli, ResumedRunEqualsAnUninterruptedOne) {
  const fs::path dir = temp_dir("resume");
  // 8 cycles: two threads on 60 spheres are ~20 x slower than one (each step wakes the second
  // thread three times for microseconds of work), so the run still outlasts the kill below.
  std::ofstream(dir / "scene.toml") << sixty_spheres("0.001", 8, 4);
  const std::string scene = (dir / "scene.toml").string(), cache = (dir / "cache").string();
  const std::string whole = (dir / "whole").string(), killed = (dir / "killed").string();
  // An override with all of a double's digits: the resumed run must rebuild the scene to the last bit.
  const std::string set = "numerics.stiffness_scale=0.023456789012345678";
  // Two threads, so the resumed run must also take its thread count from the checkpoint.
  ASSERT_EQ(run("run " + scene + " --out " + whole + " --quiet --threads 2 --set " + set + " --cache-dir " + cache).code, 0);
  EXPECT_FALSE(fs::exists(fs::path(whole) / "checkpoint.bin"));  // removed when the run ends

  const fs::path cp = fs::path(killed) / "checkpoint.bin";
  // Killed a few checkpoints after the first, mid-way between two.
  ASSERT_TRUE(run_killed(
      {scene, "--out", killed, "--quiet", "--threads", "2", "--set", set, "--cache-dir", cache, "--checkpoint-every", "0.2"},
      [&] { return fs::exists(cp); }, 500))
      << "the run ended before it was killed";
  ASSERT_TRUE(fs::exists(cp));
  const Result r = run("run --resume " + killed + " --quiet");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_FALSE(fs::exists(cp));

  auto summary = [](const std::string& d) {
    std::ifstream in(fs::path(d) / "summary.json");
    return nlohmann::json::parse(in);
  };
  const auto a = summary(whole), b = summary(killed);
  for (const char* key :
       {"steps", "frames", "dissipated_per_cycle_J", "energy_balance_residual", "max_overlap_over_d", "neighbour_list_builds"})
    EXPECT_EQ(a[key], b[key]) << key;
  EXPECT_EQ(a["scene"], b["scene"]);
  EXPECT_EQ(a["threads"], 2);
  EXPECT_EQ(b["threads"], 2);
  const rheomap::RunReader ra(whole + "/run.h5"), rb(killed + "/run.h5");
  ASSERT_EQ(ra.frames(), rb.frames());
  for (std::size_t k : {std::size_t{0}, ra.frames() - 1}) {
    EXPECT_EQ(ra.frame(k).position, rb.frame(k).position) << "frame " << k;
    EXPECT_EQ(ra.frame(k).velocity, rb.frame(k).velocity) << "frame " << k;
  }
  for (const char* series : {"time_s", "kinetic_J", "wall_work_J", "normal_damping_J"})
    EXPECT_EQ(ra.energy(series), rb.energy(series)) << series;

  // Nothing to resume: a finished run, a folder without a run.
  EXPECT_EQ(run("run --resume " + killed).code, 2);
  const Result none = run("run --resume " + (dir / "nothing").string());
  EXPECT_EQ(none.code, 2);
  EXPECT_NE(none.err.find("nothing to resume"), std::string::npos) << none.err;
  EXPECT_EQ(run("run " + scene + " --resume " + killed).code, 2);
  // Below 10 000 spheres a run asks for one thread unless told otherwise.
  const std::string single = (dir / "single").string();
  ASSERT_EQ(run("run " + scene + " --out " + single + " --quiet --cache-dir " + cache + " --checkpoint-every 0").code, 0);
  EXPECT_EQ(summary(single)["threads"], 1);
  fs::remove_all(dir);
}

TEST(Cli, UnresolvedContactsStopTheRunWithTheCauseAndTheRemedy) {
  const fs::path dir = temp_dir("unresolved");
  std::ofstream(dir / "scene.toml") << sixty_spheres("0.002", 4, 4);
  struct Case {
    std::string set, cause, remedy;
  };
  // A fixed step of 0.4 x the Hertz contact time (2.4e-5 s here): the ledger breaks at the first hard impacts.
  // A tenth of the automatic stiffness's scale and less: the walls let spheres sink beyond 5 % of d.
  for (const Case& c : {Case{"numerics.dt_s=1e-5", "energy ledger", "numerics.dt_s"},
                        Case{"numerics.stiffness_scale=1e-4", "overlap", "numerics.stiffness_scale"}}) {
    fs::remove_all(dir / "run");
    const Result r = run("run " + (dir / "scene.toml").string() + " --out " + (dir / "run").string() + " --quiet --set " + c.set +
                         " --cache-dir " + (dir / "cache").string());
    EXPECT_EQ(r.code, 3) << c.set << ": " << r.err;
    EXPECT_NE(r.err.find(c.cause), std::string::npos) << r.err;
    EXPECT_NE(r.err.find(c.remedy), std::string::npos) << r.err;
    std::ifstream in(dir / "run" / "summary.json");
    const auto j = nlohmann::json::parse(in);
    EXPECT_EQ(j["status"], "failed");
    EXPECT_NE(j["error"].get<std::string>().find(c.cause), std::string::npos);
    if (c.cause == "overlap")
      EXPECT_GT(j["max_overlap_over_d"].get<double>(), 0.05);
    else
      EXPECT_GT(j["max_running_residual"]["value"].get<double>(), 0.05);
    const rheomap::RunReader recorded((dir / "run" / "run.h5").string());  // what it recorded stays readable
    EXPECT_GE(recorded.energy("time_s").size(), 1u);
  }
  // The automatic step and stiffness resolve the same scene, within the overlap bound.
  EXPECT_EQ(run("run " + (dir / "scene.toml").string() + " --out " + (dir / "ok").string() + " --quiet --cache-dir " +
                (dir / "cache").string())
                .code,
            0);
  std::ifstream in(dir / "ok" / "summary.json");
  const auto j = nlohmann::json::parse(in);
  EXPECT_LT(j["max_overlap_over_d"].get<double>(), 0.05);
  EXPECT_TRUE(j["stiffness"]["automatic"].get<bool>());
  fs::remove_all(dir);
}

// A run that an overlap stops at the automatic stiffness drives again stiffer, from the start, says
// so on screen and in summary.json, and keeps the raise where a resumed run reads its scene; with no
// raise allowed, or the scale set by hand, it fails as before, naming the key to change.
TEST(Cli, AnOverlapStopAtTheAutomaticStiffnessRunsAgainStifferAndSaysSo) {
  const fs::path dir = temp_dir("raise");
  std::ofstream(dir / "column.toml") << rheomap::test::falling_column("");
  const std::string scene = (dir / "column.toml").string(), no_cache = " --no-cache --checkpoint-every 0";
  const Result r = run("run " + scene + " --out " + (dir / "raised").string() + no_cache);
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.err.find("stopped at the automatic stiffness"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("driven again from the start at numerics.stiffness_raise"), std::string::npos) << r.err;
  const auto j = read_json(dir / "raised" / "summary.json");
  EXPECT_EQ(j["status"], "ok");
  const auto& st = j["stiffness"];
  EXPECT_TRUE(st["automatic"].get<bool>());
  const double raise = st["raise"].get<double>();
  EXPECT_GE(raise, rheomap::kLeastStiffnessRaise);
  EXPECT_NEAR(st["scale"].get<double>(), raise * st["automatic_scale"].get<double>(), 1e-12);
  ASSERT_GE(st["raised_after"].size(), 1u);
  for (const auto& stop : st["raised_after"]) EXPECT_NE(stop.get<std::string>().find("overlap"), std::string::npos);
  EXPECT_NE(st["regime"].get<std::string>().find("numerics.stiffness_raise"), std::string::npos);
  const rheomap::RunFileScene kept = rheomap::read_run_file_scene((dir / "raised" / "run.h5").string());
  ASSERT_FALSE(kept.overrides.empty());
  EXPECT_EQ(std::stod(kept.overrides.back().substr(kept.overrides.back().find('=') + 1)), raise);

  // A point's replicas start where its run ended: at its raise, with no stop of their own to mend.
  ASSERT_EQ(run("run " + scene + " --out " + (dir / "beds").string() + no_cache +
                " --quiet --set run_control.replicas=2 --set drive.record_cycles=2")
                .code,
            0);
  const auto point = read_json(dir / "beds" / "summary.json"), replica = read_json(dir / "beds" / "replica_01" / "summary.json");
  EXPECT_EQ(point["stiffness"]["raise"].get<double>(), raise);
  EXPECT_EQ(point["stiffness"]["raised_after"].size(), st["raised_after"].size()) << "kept through the analysis";
  EXPECT_EQ(replica["stiffness"]["raise"].get<double>(), raise);
  EXPECT_FALSE(replica["stiffness"].contains("raised_after"));

  const Result capped = run("run " + scene + " --out " + (dir / "capped").string() + no_cache +
                            " --set numerics.max_stiffness_raise=1");
  EXPECT_EQ(capped.code, 3);
  EXPECT_NE(capped.err.find("numerics.max_stiffness_raise"), std::string::npos) << capped.err;
  EXPECT_EQ(capped.err.find("driven again"), std::string::npos) << capped.err;
  ASSERT_GT(st["automatic_scale"].get<double>(), 0.004);  // by hand, a little softer than automatic: it stops as before
  const Result by_hand =
      run("run " + scene + " --out " + (dir / "by_hand").string() + no_cache + " --set numerics.stiffness_scale=0.004");
  EXPECT_EQ(by_hand.code, 3);
  EXPECT_NE(by_hand.err.find("raise numerics.stiffness_scale"), std::string::npos) << by_hand.err;
  const Result both = run("run " + scene + " --out " + (dir / "both").string() + no_cache +
                          " --set numerics.stiffness_scale=0.01 --set numerics.stiffness_raise=2");
  EXPECT_EQ(both.code, 2);
  EXPECT_NE(both.err.find("numerics.stiffness_raise"), std::string::npos) << both.err;
  fs::remove_all(dir);
}

TEST(CliRender, SnapshotAndMovieByDefault) {
  const fs::path out = small_run("render");
  const Result r = run("render " + out.string() + " --quiet --size 640x360");
  ASSERT_EQ(r.code, 0) << r.err;
  ASSERT_TRUE(fs::exists(out / "snapshot.png"));
  const rheomap::render::Image img = rheomap::render::read_png((out / "snapshot.png").string());
  EXPECT_EQ(img.width, 640);
  EXPECT_EQ(img.height, 360);
  EXPECT_GT(img.non_background_fraction(), 0.01);
  const std::string probe = capture(
      "ffprobe -v error -select_streams v:0 -count_frames -show_entries "
      "stream=codec_name,width,height,pix_fmt,nb_read_frames -of csv=p=0 " +
      (out / "movie.mp4").string());
  EXPECT_EQ(probe, "h264,640,360,yuv420p,8\n");
  // faststart: the index (moov) comes before the data (mdat).
  std::ifstream mp4(out / "movie.mp4", std::ios::binary);
  std::string head(4096, '\0');
  mp4.read(head.data(), head.size());
  EXPECT_LT(head.find("moov"), head.find("mdat"));
  // PNG frames on request, each not blank.
  ASSERT_EQ(run("render " + out.string() + " --movie --png-frames --quiet --size 320x180").code, 0);
  int frames = 0;
  for (const auto& e : fs::directory_iterator(out / "frames")) {
    ++frames;
    EXPECT_GT(rheomap::render::read_png(e.path().string()).non_background_fraction(), 0.01) << e.path();
  }
  EXPECT_EQ(frames, 8);
  // A chosen number of frames per cycle, over a chosen range of cycles (the run recorded the second).
  ASSERT_EQ(run("render " + out.string() + " --movie --frames-per-cycle 2 --cycles 2:2 --quiet --size 320x180").code, 0);
  EXPECT_EQ(
      capture("ffprobe -v error -count_frames -show_entries stream=nb_read_frames -of csv=p=0 " + (out / "movie.mp4").string()),
      "2\n");
  fs::remove_all(out.parent_path());
}

TEST(CliRender, BadInputIsAClearErrorNeverACrash) {
  const fs::path out = small_run("render_bad", "--set contact.friction=0 --set contact.rolling_friction=0");
  auto expect_2 = [](const std::string& args, const std::string& says) {
    const Result r = run("render " + args + " --quiet");
    EXPECT_EQ(r.code, 2) << args << ": " << r.err;
    EXPECT_NE(r.err.find(says), std::string::npos) << args << ": " << r.err;
  };
  expect_2(out.string() + " --frame 8", "out of range");
  expect_2(out.string() + " --time 99", "outside the recorded times");
  expect_2(out.string() + " --color-by spin", "angular velocities");
  expect_2(out.string() + " --color-by colour", "unknown quantity");
  expect_2(out.string() + " --gl glx", "egl or osmesa");
  expect_2(out.string() + " --range 1:0", "--range");
  expect_2(out.string() + " --movie --cycles 1:2", "recorded cycles 2..2");  // counted from 1, as the pictures count
  expect_2(out.string() + " --movie --frames-per-cycle 3", "must divide");
  expect_2((out.parent_path() / "nothing").string(), "missing or not an HDF5 file");
  // Truncated: the first 4 kB of a real run.
  const fs::path cut = out.parent_path() / "cut";
  fs::create_directories(cut);
  {
    std::ifstream in(out / "run.h5", std::ios::binary);
    std::string head(4096, '\0');
    in.read(head.data(), head.size());
    std::ofstream(cut / "run.h5", std::ios::binary) << head;
  }
  const Result truncated = run("render " + cut.string() + " --quiet");
  EXPECT_EQ(truncated.code, 2) << truncated.err;
  EXPECT_FALSE(fs::exists(cut / "snapshot.png"));
  // Foreign: an HDF5 file that is not a run.
  const fs::path foreign = out.parent_path() / "foreign";
  fs::create_directories(foreign);
  {
    rheomap::h5::Handle f = rheomap::h5::create_file((foreign / "run.h5").string());
    rheomap::h5::write_array(f, "data", {1.0, 2.0}, {2});
  }
  expect_2(foreign.string(), "not a rheomap run file");
  fs::remove_all(out.parent_path());
}

}  // namespace

namespace {

TEST(CliRender, RunRendersWhatTheSceneAsksForAndNothingElse) {
  const fs::path dir = temp_dir("run_render");
  std::ofstream(dir / "asks.toml") << kSmall << "[output]\nsnapshot = true\ncolor_by = \"height\"\n";
  std::ofstream(dir / "silent.toml") << kSmall;
  ASSERT_EQ(run("run " + (dir / "asks.toml").string() + " --out " + (dir / "a").string() + " --quiet --render").code, 0);
  EXPECT_TRUE(fs::exists(dir / "a" / "snapshot.png"));
  EXPECT_FALSE(fs::exists(dir / "a" / "movie.mp4"));
  ASSERT_EQ(run("run " + (dir / "silent.toml").string() + " --out " + (dir / "b").string() + " --quiet --render").code, 0);
  EXPECT_FALSE(fs::exists(dir / "b" / "snapshot.png"));
  EXPECT_FALSE(fs::exists(dir / "b" / "movie.mp4"));
  fs::remove_all(dir);
}

}  // namespace

namespace {

TEST(CliRender, FieldsAndEnergyPicturesAfterAnalysis) {
  const fs::path out = small_run("render_fields");
  const Result before = run("render " + out.string() + " --fields --quiet");
  EXPECT_EQ(before.code, 2) << before.err;
  EXPECT_NE(before.err.find("rheomap analyze"), std::string::npos) << before.err;
  ASSERT_EQ(run("analyze " + out.string() + " --quiet").code, 0);
  ASSERT_EQ(run("render " + out.string() + " --fields --energy --quiet --size 640x360").code, 0);
  for (const char* p :
       {"fields/packing_fraction.png", "fields/temperature.png", "fields/speed.png", "fields/packing_fraction_by_phase.png",
        "energy/dissipation_by_channel.png", "energy/power_over_cycle.png", "energy/energy_over_cycle.png"}) {
    ASSERT_TRUE(fs::exists(out / p)) << p;
    EXPECT_GT(rheomap::render::read_png((out / p).string()).non_background_fraction(), 0.01) << p;
  }
  EXPECT_FALSE(fs::exists(out / "snapshot.png"));  // only what was asked for
  // The run over time: three panels, each with its curves' colours (heights: the bed's blue; forces:
  // the floor's green; the wall work per cycle: blue, and the stationary mean's red).
  ASSERT_EQ(run("render " + out.string() + " --series --quiet --size 640x360").code, 0);
  const auto series = rheomap::render::read_png((out / "series.png").string());
  ASSERT_EQ(series.width, 640);
  ASSERT_EQ(series.height, 3 * 360);
  auto count = [&](int y0, int y1, std::array<int, 3> c) {
    int n = 0;
    for (int y = y0; y < y1; ++y)
      for (int x = 0; x < series.width; ++x) {
        const unsigned char* p = series.at(x, y);
        n += p[0] == c[0] && p[1] == c[1] && p[2] == c[2];
      }
    return n;
  };
  EXPECT_GT(count(720, 1080, {31, 119, 180}), 100) << "no bed height";     // top panel (rows bottom-up)
  EXPECT_GT(count(360, 720, {44, 160, 44}), 100) << "no floor force";
  EXPECT_GT(count(0, 360, {31, 119, 180}), 100) << "no wall work per cycle";
  // phi(z, t): the spheres sit in the box, so some slab of some frame is dense.
  const auto space_time = rheomap::render::read_png((out / "space_time.png").string());
  EXPECT_GT(space_time.non_background_fraction(), 0.3);
  fs::remove_all(out.parent_path());
}

// 30 spheres in a small box on a 5 g host (40 Hz, zeta 0.05), shaken so gently by 1.5 mN that the
// bed rides on the floor.
constexpr const char* kGentleHost =
    "[container]\nsize_m = [0.02, 0.006, 0.02]\n[drive]\nfrequency_hz = 36\ncycles = 40\nrecord_cycles = 4\n"
    "[particles]\ncount = 30\nseed = 3\n[host]\nmass_kg = 0.005\nnatural_frequency_hz = 40\ndamping_ratio = 0.05\n"
    "force_amplitude_N = 0.0015\n";

// The host's frequency response: a bed resting on the floor of a host shaken gently moves the
// resonance to the rigid added mass's, the peak's damping ratio is that of the host and bed as one
// mass, and the picture draws the runs beside both exact curves.
TEST(CliRender, FrfOfAHostFindsTheAddedMassResonanceAndDrawsIt) {
  const fs::path dir = temp_dir("frf");
  std::ofstream(dir / "host.toml") << kGentleHost;
  const std::string scene = (dir / "host.toml").string(), out = (dir / "frf").string();
  const Result r = run("frf " + scene + " --out " + out + " --from 33 --to 40 --points 8 --quiet --cache-dir " +
                       (dir / "cache").string());
  ASSERT_EQ(r.code, 0) << r.err;
  const auto j = read_json(fs::path(out) / "frf.json");
  const double M = 0.005, m = j["particle_mass_kg"], rigid_hz = j["resonance_hz"]["rigid_added_mass"];
  EXPECT_NEAR(rigid_hz, 40 * std::sqrt(M / (M + m)), 1e-9);
  EXPECT_NEAR(j["resonance_hz"]["measured"].get<double>(), rigid_hz, 0.01 * rigid_hz);
  EXPECT_GT(40 - j["resonance_hz"]["measured"].get<double>(), 0.05 * 40);  // not the empty host's
  // One mass M + m on the same spring and dashpot: zeta' = zeta sqrt(M / (M + m)).
  EXPECT_NEAR(j["effective_damping_ratio"]["from_peak"].get<double>(), 0.05 * std::sqrt(M / (M + m)), 0.1 * 0.05);
  std::ifstream csv(fs::path(out) / "frf.csv");
  int rows = -1;
  for (std::string line; std::getline(csv, line);) ++rows;
  EXPECT_EQ(rows, 8);
  // The picture: the runs' red marks, the rigid mass's blue and the empty host's grey curves.
  const auto png = rheomap::render::read_png((fs::path(out) / "frf.png").string());
  auto count = [&](std::array<int, 3> c) {
    int n = 0;
    for (int y = 0; y < png.height; ++y)
      for (int x = 0; x < png.width; ++x) {
        const unsigned char* p = png.at(x, y);
        n += p[0] == c[0] && p[1] == c[1] && p[2] == c[2];
      }
    return n;
  };
  EXPECT_GT(count({214, 39, 40}), 200) << "no runs";
  EXPECT_GT(count({44, 120, 200}), 200) << "no rigid-mass curve";
  EXPECT_GT(count({120, 120, 120}), 200) << "no empty-host curve";
  // The response is read from the summaries: without a single run file the same peak and damping ratios.
  int removed = 0;
  for (const auto& e : fs::directory_iterator(out))
    if (e.is_directory()) removed += fs::remove(e.path() / "run.h5");
  ASSERT_EQ(removed, 8);
  const Result again = run("frf " + scene + " --out " + out + " --from 33 --to 40 --points 8 --quiet --cache-dir " +
                           (dir / "cache").string());
  ASSERT_EQ(again.code, 0) << again.err;
  EXPECT_EQ(again.err.find("left out"), std::string::npos) << again.err;
  const auto j2 = read_json(fs::path(out) / "frf.json");
  EXPECT_EQ(j2["peak"], j["peak"]);
  EXPECT_EQ(j2["effective_damping_ratio"], j["effective_damping_ratio"]);
  // A scene without a host, or a frequency range that is none: exit 2, named.
  std::ofstream(dir / "plain.toml") << sixty_spheres("0.001", 4, 2);
  const Result none = run("frf " + (dir / "plain.toml").string() + " --out " + (dir / "x").string() + " --from 30 --to 40");
  EXPECT_EQ(none.code, 2);
  EXPECT_NE(none.err.find("host.mass_kg"), std::string::npos) << none.err;
  EXPECT_EQ(run("frf " + scene + " --out " + (dir / "y").string() + " --from 40 --to 30").code, 2);
  const Result unrecorded =
      run("frf " + scene + " --out " + (dir / "z").string() + " --from 30 --to 40 --set drive.record_cycles=0");
  EXPECT_EQ(unrecorded.code, 2);
  EXPECT_NE(unrecorded.err.find("drive.record_cycles"), std::string::npos) << unrecorded.err;
  fs::remove_all(dir);
}

// No particles: the box on its host is the textbook oscillator, through frf's whole path (the run,
// its analysis writing the response into the summary, frf reading it) within 1 % in amplitude.
TEST(CliRender, FrfOfAnEmptyBoxIsTheTextbookOscillator) {
  const fs::path dir = temp_dir("frf_empty");
  std::ofstream(dir / "host.toml") << kGentleHost;
  const std::string out = (dir / "frf").string();
  const Result r = run("frf " + (dir / "host.toml").string() + " --out " + out + " --from 30 --to 36 --points 3 --quiet " +
                       "--set particles.count=0 --cache-dir " + (dir / "cache").string());
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(r.err.find("left out"), std::string::npos) << r.err;
  std::ifstream csv(fs::path(out) / "frf.csv");
  std::string line;
  std::getline(csv, line);  // frequency_hz, amplitude_m, ..., empty_host_amplitude_m (8), ...
  int rows = 0;
  while (std::getline(csv, line)) {
    std::vector<double> c;
    std::stringstream ss(line);
    for (std::string cell; std::getline(ss, cell, ',');) c.push_back(cell == "yes" || cell == "no" ? 0.0 : std::stod(cell));
    ASSERT_GE(c.size(), 9u);
    EXPECT_NEAR(c[1], c[8], 0.01 * c[8]) << "at " << c[0] << " Hz";
    ++rows;
  }
  EXPECT_EQ(rows, 3);
  fs::remove_all(dir);
}

// Designs compared on one host (--design): each is run over the frequencies and read against its
// own mass held rigid. Two fills that ride on the floor are rigid added masses: each peaks at its
// own sqrt(k / (M + m)), and neither takes anything off the peak (the reduction ~0), so the
// ranking says no fill damps; the table, the per-design files and the picture name both.
TEST(CliRender, FrfDesignsAreRankedByWhatTheirParticlesTakeOffThePeak) {
  const fs::path dir = temp_dir("frf_designs");
  std::ofstream(dir / "host.toml") << kGentleHost;
  const std::string scene = (dir / "host.toml").string(), out = (dir / "frf").string();
  const Result r = run("frf " + scene + " --out " + out + " --from 33 --to 41 --points 9 --design particles.count=10,30 --cache-dir " +
                       (dir / "cache").string());
  ASSERT_EQ(r.code, 0) << r.err;
  std::ifstream csv(fs::path(out) / "designs.csv");
  std::string header, line;
  std::getline(csv, header);
  std::vector<std::vector<std::string>> rows;
  while (std::getline(csv, line)) {
    std::vector<std::string> cells;
    std::stringstream ss(line);
    for (std::string c; std::getline(ss, c, ',');) cells.push_back(c);
    rows.push_back(cells);
  }
  ASSERT_EQ(rows.size(), 2u);
  // Columns: rank, design, files, peak_hz, ..., reduction_vs_rigid (7), ..., rigid_added_mass_hz (13).
  std::set<std::string> named;
  for (const auto& c : rows) {
    ASSERT_EQ(c.size(), 14u) << c[1];
    named.insert(c[1]);
    EXPECT_TRUE(fs::exists(fs::path(out) / (c[2] + ".json"))) << c[2];
    const double peak_hz = std::stod(c[3]), rigid_hz = std::stod(c[13]), reduction = std::stod(c[7]);
    EXPECT_NEAR(peak_hz, rigid_hz, 0.01 * rigid_hz) << c[1];
    EXPECT_LT(std::abs(reduction), 0.02) << c[1] << ": a rigid added mass takes nothing off the peak";
  }
  EXPECT_EQ(named, (std::set<std::string>{"\"particles.count = 10\"", "\"particles.count = 30\""}));
  EXPECT_GT(std::abs(std::stod(rows[0][13]) - std::stod(rows[1][13])), 1.5) << "the fills' resonances differ";
  for (const char* f : {"frf_d00.csv", "frf_d00.json", "frf_d01.csv", "frf_d01.json", "frf.png"})
    EXPECT_TRUE(fs::exists(fs::path(out) / f)) << f;
  EXPECT_FALSE(fs::exists(fs::path(out) / "frf.csv"));  // one design's name would be ambiguous among several
  // A design that is no scene key, a frequency as a design, or a value the key refuses: exit 2, named.
  for (const auto& [design, says] : std::vector<std::pair<std::string, std::string>>{
           {"particles.colour=1,2", "particles.colour"},
           {"drive.frequency_hz=30,40", "--from, --to"},
           {"particles.count=10,-3", "particles.count"},
           {"particles.count", "KEY=V1,V2"},
           {"host.damping_ratio=0.02,0.05", "one host"},
           {"drive.record_cycles=4,0", "drive.record_cycles"}}) {
    const Result bad = run("frf " + scene + " --out " + (dir / "bad").string() + " --from 33 --to 41 --design " + design);
    EXPECT_EQ(bad.code, 2) << design << ": " << bad.err;
    EXPECT_NE(bad.err.find(says), std::string::npos) << design << ": " << bad.err;
  }
  fs::remove_all(dir);
}

}  // namespace
