// Sweeps: a 3 x 3 grid completes and maps one correctly coloured cell per point; a sweep killed
// mid-way and restarted equals an uninterrupted one; bad sweep files stop before anything runs.
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <set>
#include <nlohmann/json.hpp>
#include <sstream>
#include <vector>

#include <gtest/gtest.h>

#include "maps/sweep/replica_set.hpp"
#include "maps/sweep/sweep_pool.hpp"
#include "maps/sweep/sweep_spec.hpp"
#include "render/image.hpp"
#include "tests/shell.hpp"

namespace fs = std::filesystem;

namespace {

// Two MPI ranks. Under LeakSanitizer (scripts/sanitize address) the ranks alone run without leak
// detection: Open MPI keeps what MPI_Init allocated past MPI_Finalize, much of it in components it
// unloads before the report, which only the slow unwinder could attribute, and that deadlocks in
// libgcc's unwinder under Mesa's threads (a rank drawing the maps hung). The same sweep code runs
// with leak detection in the threaded sweeps; AddressSanitizer's other checks stay on in the ranks.
std::string mpirun_two() {
  std::string cmd = "mpirun --oversubscribe --allow-run-as-root -n 2 ";
  if (const char* asan = std::getenv("ASAN_OPTIONS"); asan && std::string(asan).find("detect_leaks=1") != std::string::npos)
    cmd += "-x 'ASAN_OPTIONS=" + std::string(asan) + ":detect_leaks=0' ";  // the later setting wins; one word for the shell
  return cmd;
}

// 60 spheres in a small box: each point runs in about a second.
fs::path make_sweep(const std::string& name, const std::string& grid, const std::string& extra_set = "") {
  const fs::path dir = fs::temp_directory_path() / ("rheomap_sweep_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  std::ofstream(dir / "small.toml") << "[container]\nsize_m = [0.02, 0.006, 0.02]\n[drive]\nfrequency_hz = 40.0\ncycles = 4\n"
                                       "record_cycles = 4\n[particles]\ncount = 60\nseed = 3\n";
  std::ofstream(dir / "sweep.toml") << "base = \"small.toml\"\n[grid]\n"
                                    << grid << "[set]\n\"output.frames_per_cycle\" = 8\n"
                                    << extra_set;
  return dir;
}

const std::string kGrid =
    "\"drive.amplitude_m\" = { linspace = [0.0003, 0.002, 3] }\n\"drive.frequency_hz\" = [20.0, 40.0, 60.0]\n";

// A CSV line's fields (no quoted commas in sweep.csv).
std::vector<std::string> csv_fields(const std::string& l) {
  std::vector<std::string> f(1);
  for (char c : l)
    if (c == ',')
      f.emplace_back();
    else
      f.back().push_back(c);
  return f;
}

std::string csv_without_times(const fs::path& p) {
  std::ifstream in(p);
  std::string line, out;
  std::size_t wall = std::string::npos;  // wall_s: the only column allowed to differ
  while (std::getline(in, line)) {
    const auto f = csv_fields(line);
    if (wall == std::string::npos)
      for (std::size_t k = 0; k < f.size(); ++k)
        if (f[k] == "wall_s") wall = k;
    for (std::size_t k = 0; k < f.size(); ++k)
      if (k != wall) out += f[k] + ",";
    out += "\n";
  }
  return out;
}

TEST(Sweep, GridCompletesAndMapsOneColouredCellPerPoint) {
  const fs::path dir = make_sweep("grid", kGrid);
  const std::string bin = RHEOMAP_BINARY;
  ASSERT_EQ(shell(bin + " sweep " + (dir / "sweep.toml").string() + " --out " + (dir / "out").string() + " --cache-dir " +
                  (dir / "cache").string() + " --jobs 2 --quiet"),
            0);
  std::ifstream csv(dir / "out" / "sweep.csv");
  std::string line;
  int rows = 0;
  std::getline(csv, line);
  std::set<std::string> columns;  // each column once: a reader by name gets the one it asks for
  for (const auto& c : csv_fields(line)) EXPECT_TRUE(columns.insert(c).second) << "sweep.csv has two columns named " << c;
  EXPECT_TRUE(columns.count("period_cycles") && columns.count("motion_period_cycles"));
  while (std::getline(csv, line)) ++rows;
  EXPECT_EQ(rows, 9);
  // The map's cells: the layout of write_maps (1280 x 800, plot x 150..890, y 110..710, 3 x 3 cells).
  const auto img = rheomap::render::read_png((dir / "out" / "phase_map.png").string());
  const double scale = std::min(740.0 / 3, 600.0 / 3), cx = 150 + 740 / 2.0, cy = 110 + 600 / 2.0;
  const std::map<std::string, std::array<int, 3>> colour = {
      {"solid", {120, 120, 120}},     {"bouncing_bed", {31, 119, 180}},        {"undulations", {23, 190, 207}},
      {"leidenfrost", {214, 39, 40}}, {"buoyancy_convection", {255, 127, 14}}, {"bidirectional_leidenfrost", {148, 103, 189}},
      {"gas", {188, 189, 34}}};
  std::ifstream sj(dir / "out" / "sweep.json");
  const auto sweep = nlohmann::json::parse(sj);
  for (const auto& p : sweep["points"]) {
    std::ifstream in(dir / "out" / p["folder"].get<std::string>() / "summary.json");
    const auto j = nlohmann::json::parse(in);
    const int n = p["index"].get<int>(), ia = n / 3, jf = n % 3;  // amplitude across, frequency up
    const int x = static_cast<int>(cx + (ia + 0.5 - 1.5) * scale + 0.35 * scale),
              y = static_cast<int>(cy + (jf + 0.5 - 1.5) * scale);
    // Most of a 21 x 21 patch there (a line of constant Gamma or a label may cross it).
    const auto c = colour.at(j["phase"].get<std::string>());
    int match = 0;
    for (int dy = -10; dy <= 10; ++dy)
      for (int dx = -10; dx <= 10; ++dx) {
        const unsigned char* px = img.at(x + dx, y + dy);
        match += std::abs(px[0] - c[0]) <= 2 && std::abs(px[1] - c[1]) <= 2 && std::abs(px[2] - c[2]) <= 2;
      }
    EXPECT_GT(match, 441 * 0.7) << p["folder"] << " " << j["phase"];
  }
  // The montage: each phase present frames its points in its colour (borders of 6 px around 320 x 180).
  const auto montage = rheomap::render::read_png((dir / "out" / "montage.png").string());
  EXPECT_GT(montage.non_background_fraction(), 0.05);
  std::map<std::string, int> points_of;
  for (const auto& p : sweep["points"]) {
    std::ifstream in(dir / "out" / p["folder"].get<std::string>() / "summary.json");
    ++points_of[nlohmann::json::parse(in)["phase"].get<std::string>()];
  }
  for (const auto& [phase, n] : points_of) {
    const auto c = colour.at(phase);
    std::size_t pixels = 0;
    for (std::size_t k = 0; k < montage.rgb.size(); k += 3)
      pixels += std::abs(montage.rgb[k] - c[0]) <= 2 && std::abs(montage.rgb[k + 1] - c[1]) <= 2 &&
                std::abs(montage.rgb[k + 2] - c[2]) <= 2;
    EXPECT_GT(pixels, 1000u * n) << phase;  // a frame of ~ 3000 px per point at this size
  }
  // The damping contour is drawn: its bands fill the square between the cell centres (2 x 2 of the
  // 3 x 3 cells, 400 x 400 of 1280 x 800 pixels, 16 %).
  const auto contour = rheomap::render::read_png((dir / "out" / "damping_contour.png").string());
  EXPECT_GT(contour.non_background_fraction(), 0.12);
  // rheomap map redraws the same table from the summaries.
  const std::string before = csv_without_times(dir / "out" / "sweep.csv");
  fs::remove(dir / "out" / "sweep.csv");
  ASSERT_EQ(shell(bin + " map " + (dir / "out").string() + " --quiet"), 0);
  EXPECT_EQ(csv_without_times(dir / "out" / "sweep.csv"), before);
  // Without the run files (removed to save space) the montage comes from the tiles kept beside them.
  const auto whole = rheomap::render::read_png((dir / "out" / "montage.png").string());
  for (const auto& p : sweep["points"]) {
    EXPECT_TRUE(fs::exists(dir / "out" / p["folder"].get<std::string>() / "montage_tile.png")) << p["folder"];
    fs::remove(dir / "out" / p["folder"].get<std::string>() / "run.h5");
  }
  ASSERT_EQ(shell(bin + " map " + (dir / "out").string() + " --quiet"), 0);
  EXPECT_EQ(rheomap::render::read_png((dir / "out" / "montage.png").string()).rgb, whole.rgb);
  // A point still running (no summary yet, its run.h5 half written) is left out, not an error.
  fs::remove(dir / "out" / "p004" / "summary.json");
  std::ofstream(dir / "out" / "p004" / "run.h5") << "half written";
  EXPECT_EQ(shell(bin + " map " + (dir / "out").string() + " --quiet"), 0);
  fs::remove_all(dir);
}

TEST(Sweep, KilledAndRestartedEqualsUninterrupted) {
  const fs::path dir = make_sweep("kill", kGrid, "\"drive.cycles\" = 40\n");
  const std::string bin = RHEOMAP_BINARY, sweep = (dir / "sweep.toml").string(), cache = (dir / "cache").string();
  ASSERT_EQ(shell(bin + " sweep " + sweep + " --out " + (dir / "whole").string() + " --cache-dir " + cache + " --quiet"), 0);
  // The same sweep, SIGKILLed (with the points it was running) after about half its time.
  const pid_t pid = ::fork();
  if (pid == 0) {
    ::setpgid(0, 0);
    ::execl(bin.c_str(), bin.c_str(), "sweep", sweep.c_str(), "--out", (dir / "cut").string().c_str(), "--cache-dir",
            cache.c_str(), "--quiet", static_cast<char*>(nullptr));
    ::_exit(127);
  }
  ::setpgid(pid, pid);
  ::usleep(4000 * 1000);
  ::kill(-pid, SIGKILL);
  ::waitpid(pid, nullptr, 0);
  int finished = 0;
  for (int k = 0; k < 9; ++k) finished += fs::exists(dir / "cut" / ("p00" + std::to_string(k)) / "summary.json");
  EXPECT_LT(finished, 9) << "the kill came too late to test a restart";
  ASSERT_EQ(shell(bin + " sweep " + sweep + " --out " + (dir / "cut").string() + " --cache-dir " + cache + " --quiet"), 0);
  EXPECT_EQ(csv_without_times(dir / "cut" / "sweep.csv"), csv_without_times(dir / "whole" / "sweep.csv"));
  fs::remove_all(dir);
}

TEST(Sweep, TwoMpiRanksEqualTheThreadedSweep) {
  const fs::path dir = make_sweep("mpi", kGrid);
  const std::string bin = RHEOMAP_BINARY, sweep = (dir / "sweep.toml").string(), cache = (dir / "cache").string();
  ASSERT_EQ(
      shell(bin + " sweep " + sweep + " --out " + (dir / "threads").string() + " --cache-dir " + cache + " --jobs 2 --quiet"), 0);
  ASSERT_EQ(shell(mpirun_two() + bin + " sweep " + sweep + " --out " +
                  (dir / "ranks").string() + " --cache-dir " + cache + " --quiet"),
            0);
  EXPECT_EQ(csv_without_times(dir / "ranks" / "sweep.csv"), csv_without_times(dir / "threads" / "sweep.csv"));
  for (const char* picture : {"phase_map.png", "damping_contour.png", "montage.png"})
    EXPECT_TRUE(fs::exists(dir / "ranks" / picture));
  fs::remove_all(dir);
}

TEST(Sweep, ReplicasRunOnEveryPointHereAndOverMpiRanksAndArePooled) {
  const fs::path dir = make_sweep("replicas", "\"drive.amplitude_m\" = [0.001, 0.002]\n", "\"run_control.replicas\" = 2\n");
  const std::string bin = RHEOMAP_BINARY, sweep = (dir / "sweep.toml").string(), cache = (dir / "cache").string();
  ASSERT_EQ(
      shell(bin + " sweep " + sweep + " --out " + (dir / "threads").string() + " --cache-dir " + cache + " --jobs 2 --quiet"), 0);
  ASSERT_EQ(shell(mpirun_two() + bin + " sweep " + sweep + " --out " +
                  (dir / "ranks").string() + " --cache-dir " + cache + " --quiet"),
            0);
  for (const char* out : {"threads", "ranks"})
    for (const char* point : {"p000", "p001"}) {
      EXPECT_TRUE(fs::exists(dir / out / point / "replica_01" / "summary.json")) << out << " " << point;
      std::ifstream in(dir / out / point / "replicas.json");
      const auto pool = nlohmann::json::parse(in);
      EXPECT_EQ(pool["beds"].size(), 2u);
      EXPECT_NE(pool["beds"][0]["psi"], pool["beds"][1]["psi"]) << "two seeds, two beds";
    }
  const std::string csv = csv_without_times(dir / "threads" / "sweep.csv");
  EXPECT_EQ(csv_without_times(dir / "ranks" / "sweep.csv"), csv);
  EXPECT_NE(csv.find("replicas"), std::string::npos);
  std::ifstream in(dir / "threads" / "sweep.csv");
  std::string header, row;
  std::getline(in, header), std::getline(in, row);
  const auto names = csv_fields(header), values = csv_fields(row);
  ASSERT_EQ(names.size(), values.size());
  for (std::size_t k = 0; k < names.size(); ++k)
    if (names[k] == "replicas") {
      EXPECT_EQ(values[k], "2");
    }
  fs::remove_all(dir);
}

TEST(Sweep, MultistableReplicasRunOnlyWhereTheFirstRunSwitchesLevel) {
  const fs::path dir = make_sweep("multistable", "\"drive.amplitude_m\" = [0.001, 0.002]\n",
                                  "\"run_control.replicas\" = 3\n\"run_control.replicate\" = \"multistable\"\n");
  const std::string bin = RHEOMAP_BINARY, sweep = (dir / "sweep.toml").string(), cache = (dir / "cache").string();
  const fs::path out = dir / "out";
  ASSERT_EQ(shell(bin + " sweep " + sweep + " --out " + out.string() + " --cache-dir " + cache + " --quiet"), 0);
  // Four cycles show no second level: the points' own runs are enough.
  for (const char* point : {"p000", "p001"}) {
    EXPECT_FALSE(fs::exists(out / point / "replica_01")) << point;
    std::ifstream in(out / point / "replicas.json");
    EXPECT_EQ(nlohmann::json::parse(in)["beds"].size(), 1u);
  }
  // A first run whose series switches level (its summary says so) wants its replicas.
  const rheomap::SweepSpec spec = rheomap::load_sweep(sweep);
  const auto candidates = rheomap::multistable_candidates(spec.points);
  ASSERT_EQ(candidates.size(), 4u);  // two replicas of each point
  EXPECT_TRUE(rheomap::multistable_wanted(candidates, out).empty());
  std::ifstream in(out / "p001" / "summary.json");
  auto j = nlohmann::json::parse(in);
  j["damping"]["cycle_series"]["two_levels"] = true;
  std::ofstream(out / "p001" / "summary.json") << j.dump();
  const auto wanted = rheomap::multistable_wanted(candidates, out);
  ASSERT_EQ(wanted.size(), 2u);
  for (int k : wanted) EXPECT_EQ(candidates[k].folder.substr(0, 4), "p001");
  // Resumed over two MPI ranks: rank 0 picks the second round and deals it out.
  ASSERT_EQ(shell(mpirun_two() + bin + " sweep " + sweep + " --out " + out.string() +
                  " --cache-dir " + cache + " --quiet"),
            0);
  EXPECT_TRUE(fs::exists(out / "p001" / "replica_02" / "summary.json"));
  EXPECT_FALSE(fs::exists(out / "p000" / "replica_01"));
  std::ifstream pool(out / "p001" / "replicas.json");
  EXPECT_EQ(nlohmann::json::parse(pool)["beds"].size(), 3u);
  fs::remove_all(dir);
}

TEST(Sweep, AFailedPointKeepsItsRunsWordsInItsLogAndTheSweepSaysWhy) {
  // The second point stops at its first overlap of 1e-6 d: a failed run, not a bad scene.
  const fs::path dir = make_sweep("failing", "\"numerics.max_overlap_over_d\" = [0.05, 1e-6]\n",
                                  "\"numerics.overlap_target_over_d\" = 1e-7\n");
  const std::string cmd = std::string(RHEOMAP_BINARY) + " sweep " + (dir / "sweep.toml").string() + " --out " +
                          (dir / "out").string() + " --cache-dir " + (dir / "cache").string() + " --quiet 2>&1";
  FILE* f = ::popen(cmd.c_str(), "r");
  std::string said;
  char buf[4096];
  while (std::size_t n = std::fread(buf, 1, sizeof buf, f)) said.append(buf, n);
  const int status = ::pclose(f);
  EXPECT_EQ(WEXITSTATUS(status), 3) << said;
  EXPECT_FALSE(fs::exists(dir / "out" / "p000" / "run.log")) << "a run with nothing to say leaves no log";
  std::ifstream in(dir / "out" / "p001" / "run.log");
  const std::string log((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_NE(log.find("numerics.max_overlap_over_d"), std::string::npos) << log;
  EXPECT_NE(said.find("p001 failed (exit 3): rheomap run: failed: an overlap reached"), std::string::npos) << said;
  EXPECT_NE(said.find("p001/run.log"), std::string::npos) << said;
  fs::remove_all(dir);
}

TEST(Sweep, GammaAndShakingStrengthAxesSetTheDrive) {
  const fs::path dir = make_sweep("gs", "gamma = [2.0, 8.0]\nshaking_strength = [1.0, 4.0]\n", "\"drive.cycles\" = 4\n");
  const std::string bin = RHEOMAP_BINARY;
  ASSERT_EQ(shell(bin + " sweep " + (dir / "sweep.toml").string() + " --out " + (dir / "out").string() + " --cache-dir " +
                  (dir / "cache").string() + " --quiet"),
            0);
  std::ifstream sj(dir / "out" / "sweep.json");
  const auto sweep = nlohmann::json::parse(sj);
  ASSERT_EQ(sweep["points"].size(), 4u);
  for (const auto& p : sweep["points"]) {
    std::ifstream in(dir / "out" / p["folder"].get<std::string>() / "summary.json");
    const auto j = nlohmann::json::parse(in);
    // Axes in key order: gamma, shaking_strength. The run's own Gamma and S are computed from its A and f.
    EXPECT_NEAR(j["gamma"].get<double>(), p["values"][0].get<double>(), 1e-9 * p["values"][0].get<double>()) << p["folder"];
    EXPECT_NEAR(j["shaking_strength"].get<double>(), p["values"][1].get<double>(), 1e-9 * p["values"][1].get<double>())
        << p["folder"];
    // S / Gamma = A / d with d = 2 mm.
    EXPECT_NEAR(j["amplitude_m"].get<double>(), 0.002 * p["values"][1].get<double>() / p["values"][0].get<double>(), 1e-12);
  }
  fs::remove_all(dir);
}

TEST(Sweep, AFolderResumesOnlyTheSweepItHolds) {
  const fs::path dir = make_sweep("other", "\"drive.amplitude_m\" = [0.001]\n");
  const std::string bin = RHEOMAP_BINARY,
                    out = " --out " + (dir / "out").string() + " --cache-dir " + (dir / "cache").string() + " --quiet";
  ASSERT_EQ(shell(bin + " sweep " + (dir / "sweep.toml").string() + out), 0);
  const auto first = fs::last_write_time(dir / "out" / "p000" / "summary.json");
  EXPECT_EQ(shell(bin + " sweep " + (dir / "sweep.toml").string() + out), 0);  // the same sweep: nothing left to run
  EXPECT_EQ(fs::last_write_time(dir / "out" / "p000" / "summary.json"), first);
  std::ofstream(dir / "other.toml")
      << "base = \"small.toml\"\n[grid]\n\"drive.amplitude_m\" = [0.002]\n[set]\n\"output.frames_per_cycle\" = 8\n";
  EXPECT_EQ(shell(bin + " sweep " + (dir / "other.toml").string() + out), 2);  // p000 would be the other A's
  EXPECT_EQ(fs::last_write_time(dir / "out" / "p000" / "summary.json"), first);
  fs::remove_all(dir);
}

// --points runs the chosen points first; the plain sweep after it runs the others and keeps them.
TEST(Sweep, ChosenPointsRunFirstAndTheRestLater) {
  // With replicas asked where a point is multistable: the points not chosen have none to pool.
  const fs::path dir = make_sweep("chosen", kGrid, "\"run_control.replicas\" = 2\n\"run_control.replicate\" = \"multistable\"\n");
  const std::string bin = RHEOMAP_BINARY, sweep = (dir / "sweep.toml").string(),
                    out = " --out " + (dir / "out").string() + " --cache-dir " + (dir / "cache").string() + " --quiet";
  EXPECT_EQ(shell("(" + bin + " sweep " + sweep + out + " --points p000,p999 2> " + (dir / "err").string() + ")"), 2);
  std::ifstream err(dir / "err");
  const std::string message{std::istreambuf_iterator<char>(err), std::istreambuf_iterator<char>()};
  EXPECT_NE(message.find("p999"), std::string::npos) << message;
  EXPECT_FALSE(fs::exists(dir / "out" / "p000" / "summary.json")) << "bad input runs nothing";

  ASSERT_EQ(shell(bin + " sweep " + sweep + out + " --points p004,p008"), 0);
  int run = 0;
  for (const auto& e : fs::directory_iterator(dir / "out"))
    if (e.is_directory()) {
      const bool chosen = e.path().filename() == "p004" || e.path().filename() == "p008";
      EXPECT_EQ(fs::exists(e.path() / "summary.json"), chosen) << e.path();
      run += chosen;
    }
  EXPECT_EQ(run, 2);
  const auto kept = fs::last_write_time(dir / "out" / "p004" / "summary.json");
  ASSERT_EQ(shell(bin + " sweep " + sweep + out), 0);
  for (int k = 0; k < 9; ++k) EXPECT_TRUE(fs::exists(dir / "out" / ("p00" + std::to_string(k)) / "summary.json")) << k;
  EXPECT_EQ(fs::last_write_time(dir / "out" / "p004" / "summary.json"), kept);
  fs::remove_all(dir);
}

// The pool starts the dearest points first, so a core is not left alone with a long point at the
// end. With the automatic stiffness the steps of a cycle grow with A and with 1/f, and a step of a
// bed that rests on the floor (Gamma < 1) costs several of one in flight: the solid point goes
// first though it has fewer steps than A = 2 mm at the same f.
TEST(Sweep, TheDearestPointsStartFirst) {
  const fs::path dir = make_sweep("order", kGrid);
  const rheomap::SweepSpec spec = rheomap::load_sweep((dir / "sweep.toml").string());
  const auto todo = rheomap::points_to_run(spec.points, dir / "out");
  ASSERT_EQ(todo.size(), 9u);
  for (std::size_t k = 1; k < todo.size(); ++k) EXPECT_GE(todo[k - 1]->cost, todo[k]->cost) << k;
  auto has = [](const rheomap::SweepPoint* p, const std::string& a, const std::string& f) {
    return p->values.size() == 2 && std::to_string(p->values[0]).substr(0, a.size()) == a &&
           std::to_string(p->values[1]).substr(0, f.size()) == f;
  };
  auto find = [&](const std::string& a, const std::string& f) {
    for (const auto* p : todo)
      if (has(p, a, f)) return p;
    return todo.front();
  };
  EXPECT_TRUE(has(todo.front(), "0.0003", "20")) << todo.front()->folder;    // Gamma 0.48
  EXPECT_LT(todo.front()->driven_steps, find("0.002", "20")->driven_steps);  // Gamma 3.2: more steps, in flight more
  EXPECT_TRUE(has(todo.back(), "0.0003", "60")) << todo.back()->folder;
  // Four cycles at 20 Hz: 0.2 s over a step of at most a few microseconds.
  EXPECT_GT(todo.front()->driven_steps, 2e4);
  EXPECT_DOUBLE_EQ(rheomap::dense_step_weight(0.6), 1 + 2.5 / 0.6);
  EXPECT_DOUBLE_EQ(rheomap::dense_step_weight(0.1), 6.5);  // a resting bed's step, at most
  EXPECT_NEAR(rheomap::dense_step_weight(100), 1, 0.03);   // a bed in flight
  fs::remove_all(dir);
}

// The ETA goes by cost: a sweep that ran its dearest quarter first has three quarters of its cost,
// not of its points, still to go.
TEST(Sweep, EtaFollowsTheCostLeftNotThePointsLeft) {
  rheomap::SweepProgress p;
  p.done = 1, p.running = 2, p.left = 7, p.elapsed_s = 10;
  EXPECT_DOUBLE_EQ(p.eta_s(), 90);  // no costs: by points
  p.cost_done = 400, p.cost_total = 1600;
  EXPECT_DOUBLE_EQ(p.eta_s(), 30);
  p.done = 0;
  EXPECT_DOUBLE_EQ(p.eta_s(), 0);  // nothing finished yet: unknown
}

// A refined map runs its coarse grid, then only where the corners disagree; what it does not run
// reads the cell around it. Against the full grid of the same plane: every point it ran is the
// full grid's own (same seeds), every inferred label is the full grid's, and a full sweep into its
// folder afterwards runs only the rest.
TEST(Sweep, ARefinedMapRunsItsPlanInfersTheRestAndMatchesTheFullGrid) {
  const std::string grid =
      "\"drive.amplitude_m\" = { linspace = [0.0002, 0.003, 5] }\n\"drive.frequency_hz\" = { linspace = [15.0, 75.0, 5] }\n";
  const fs::path dir = make_sweep("refined", grid, "[refine]\ncoarse = 3\n");
  std::ofstream(dir / "full.toml") << "base = \"small.toml\"\n[grid]\n" << grid << "[set]\n\"output.frames_per_cycle\" = 8\n";
  const std::string bin = RHEOMAP_BINARY, cache = " --cache-dir " + (dir / "cache").string() + " --jobs 2 --quiet";
  ASSERT_EQ(shell(bin + " sweep " + (dir / "sweep.toml").string() + " --out " + (dir / "refined").string() + cache), 0);
  ASSERT_EQ(shell(bin + " sweep " + (dir / "full.toml").string() + " --out " + (dir / "full").string() + cache), 0);
  auto rows = [](const fs::path& csv) {
    std::ifstream in(csv);
    std::string line;
    std::getline(in, line);
    const auto head = csv_fields(line);
    std::map<std::string, std::map<std::string, std::string>> out;
    while (std::getline(in, line)) {
      const auto f = csv_fields(line);
      for (std::size_t k = 0; k < head.size() && k < f.size(); ++k) out[f[0]][head[k]] = f[k];
    }
    return out;
  };
  const auto refined = rows(dir / "refined" / "sweep.csv"), full = rows(dir / "full" / "sweep.csv");
  ASSERT_EQ(refined.size(), 25u);
  int run = 0, inferred = 0;
  for (const auto& [point, r] : refined) {
    const auto& f = full.at(point);
    EXPECT_EQ(r.at("phase"), f.at("phase")) << point << " (" << r.at("status") << ")";
    if (r.at("status") == "inferred") {
      ++inferred;
      EXPECT_FALSE(fs::exists(dir / "refined" / point / "summary.json")) << point;
    } else {
      ++run;
      EXPECT_EQ(r.at("status"), "ok") << point;
      EXPECT_EQ(r.at("specific_damping_capacity"), f.at("specific_damping_capacity")) << point;  // the same run
    }
  }
  for (const char* corner : {"p000", "p002", "p004", "p010", "p012", "p014", "p020", "p022", "p024"})
    EXPECT_NE(refined.at(corner).at("status"), "inferred") << corner << ": the coarse grid always runs";
  EXPECT_GT(inferred, 0);
  EXPECT_EQ(run + inferred, 25);
  std::printf("refined map: %d of 25 points run, %d inferred\n", run, inferred);
  // Inferred cells are drawn pale (the phase's colour towards white).
  const auto img = rheomap::render::read_png((dir / "refined" / "phase_map.png").string());
  std::size_t pale_pixels = 0;
  for (std::size_t k = 0; k < img.rgb.size(); k += 3)
    for (const std::array<int, 3>& c : {std::array<int, 3>{165, 200, 225}, std::array<int, 3>{201, 201, 201}})
      pale_pixels +=
          std::abs(img.rgb[k] - c[0]) <= 2 && std::abs(img.rgb[k + 1] - c[1]) <= 2 && std::abs(img.rgb[k + 2] - c[2]) <= 2;
  EXPECT_GT(pale_pixels, 5000u * inferred / 2);
  // Over two MPI ranks: the same plan, the same table.
  ASSERT_EQ(shell(mpirun_two() + bin + " sweep " + (dir / "sweep.toml").string() +
                  " --out " + (dir / "ranks").string() + " --cache-dir " + (dir / "cache").string() + " --quiet"),
            0);
  EXPECT_EQ(csv_without_times(dir / "ranks" / "sweep.csv"), csv_without_times(dir / "refined" / "sweep.csv"));
  // Replayed from the full grid (--reuse): the same plan, the same table, nothing run.
  const std::string replay = (dir / "replay").string();
  ASSERT_EQ(
      shell(bin + " sweep " + (dir / "sweep.toml").string() + " --out " + replay + " --reuse " + (dir / "full").string() + cache),
      0);
  EXPECT_EQ(csv_without_times(dir / "replay" / "sweep.csv"), csv_without_times(dir / "refined" / "sweep.csv"));
  for (const auto& [point, r] : refined)
    if (r.at("status") == "inferred") {
      EXPECT_FALSE(fs::exists(dir / "replay" / point / "summary.json")) << point;
    }
  EXPECT_EQ(shell(bin + " sweep " + (dir / "sweep.toml").string() + " --out " + (dir / "replay2").string() + " --reuse " +
                  (dir / "cache").string() + cache + " 2> /dev/null"),
            2);  // not a folder of this sweep
  // The full grid into the refined folder: the same points, so it goes on and runs only the rest.
  const auto kept = fs::last_write_time(dir / "refined" / "p000" / "summary.json");
  ASSERT_EQ(shell(bin + " sweep " + (dir / "full.toml").string() + " --out " + (dir / "refined").string() + cache), 0);
  EXPECT_EQ(fs::last_write_time(dir / "refined" / "p000" / "summary.json"), kept);
  for (const auto& [point, r] : rows(dir / "refined" / "sweep.csv")) EXPECT_EQ(r.at("status"), "ok") << point;
  fs::remove_all(dir);
}

// A down-sweep in f: the top of each line starts from the settled bed, every other point from the
// final state of the point one step up in f, and says so in sweep.csv; its folder is not a cold
// sweep's.
TEST(Sweep, AWarmStartedSweepChainsEachLineFromItsNeighbour) {
  const std::string grid = "\"drive.amplitude_m\" = [0.001, 0.002]\n\"drive.frequency_hz\" = [20.0, 40.0, 60.0]\n";
  const fs::path dir = make_sweep("warm", grid, "[warm_start]\nalong = \"drive.frequency_hz\"\ndirection = \"down\"\n");
  std::ofstream(dir / "cold.toml") << "base = \"small.toml\"\n[grid]\n" << grid << "[set]\n\"output.frames_per_cycle\" = 8\n";
  const std::string bin = RHEOMAP_BINARY, cache = " --cache-dir " + (dir / "cache").string() + " --jobs 2 --quiet";
  ASSERT_EQ(shell(bin + " sweep " + (dir / "sweep.toml").string() + " --out " + (dir / "warm").string() + cache), 0);
  std::ifstream in(dir / "warm" / "sweep.csv");
  std::string line;
  std::getline(in, line);
  const auto head = csv_fields(line);
  const std::size_t start = std::find(head.begin(), head.end(), "start") - head.begin();
  ASSERT_LT(start, head.size());
  std::map<std::string, std::string> from;
  while (std::getline(in, line)) {
    const auto f = csv_fields(line);
    from[f[0]] = f.at(start);
  }
  // p000..p002: A = 1 mm at f = 20, 40, 60 Hz; p003..p005: A = 2 mm.
  const std::map<std::string, std::string> want = {{"p000", "p001"}, {"p001", "p002"}, {"p002", "settled bed"},
                                                   {"p003", "p004"}, {"p004", "p005"}, {"p005", "settled bed"}};
  EXPECT_EQ(from, want);
  for (const auto& [point, before] : want) {
    std::ifstream sj(dir / "warm" / point / "summary.json");
    const auto j = nlohmann::json::parse(sj);
    EXPECT_EQ(j["start"]["from"], before == "settled bed" ? "settled bed" : "run") << point;
    if (before != "settled bed") {
      EXPECT_EQ(fs::path(j["start"]["run_file"].get<std::string>()).parent_path().filename(), before) << point;
      EXPECT_DOUBLE_EQ(j["start"]["frequency_hz"].get<double>(), point == "p000" || point == "p003" ? 40.0 : 60.0) << point;
    }
  }
  // Over two MPI ranks: the same chains, the same table.
  ASSERT_EQ(shell(mpirun_two() + bin + " sweep " + (dir / "sweep.toml").string() +
                  " --out " + (dir / "ranks").string() + " --cache-dir " + (dir / "cache").string() + " --quiet"),
            0);
  EXPECT_EQ(csv_without_times(dir / "ranks" / "sweep.csv"), csv_without_times(dir / "warm" / "sweep.csv"));
  // The cold grid is another sweep: it neither goes on in the warm folder nor reuses its points.
  EXPECT_EQ(shell(bin + " sweep " + (dir / "cold.toml").string() + " --out " + (dir / "warm").string() + cache + " 2> /dev/null"),
            2);
  EXPECT_EQ(shell(bin + " sweep " + (dir / "cold.toml").string() + " --out " + (dir / "cold").string() + " --reuse " +
                  (dir / "warm").string() + cache + " 2> /dev/null"),
            2);
  fs::remove_all(dir);
}

// A sweep file with `table` after its [set] is refused before anything runs, its message naming `key`.
void expect_refused_naming(const std::string& table, const std::string& key, const std::string& grid = kGrid) {
  const fs::path dir = make_sweep("refused", grid, table);
  const std::string bin = RHEOMAP_BINARY, err = (dir / "err").string();
  EXPECT_EQ(shell("(" + bin + " sweep " + (dir / "sweep.toml").string() + " --out " + (dir / "out").string() + " --quiet 2> " +
                  err + ")"),
            2)
      << table;
  std::ifstream in(err);
  const std::string message{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
  EXPECT_NE(message.find(key), std::string::npos) << message;
  EXPECT_FALSE(fs::exists(dir / "out")) << table;
  fs::remove_all(dir);
}

TEST(Sweep, BadWarmStartTablesFailNamingTheKey) {
  expect_refused_naming("[warm_start]\nalong = \"drive.phase\"\n", "warm_start.along");
  expect_refused_naming("[warm_start]\nalong = \"drive.frequency_hz\"\ndirection = \"sideways\"\n", "warm_start.direction");
  expect_refused_naming("[warm_start]\nalong = \"drive.frequency_hz\"\nfrom = 1\n", "warm_start.from");
  expect_refused_naming("[warm_start]\nalong = \"particles.count\"\n", "not a drive axis",
                        "\"drive.amplitude_m\" = [0.001]\n\"particles.count\" = [50, 60]\n");  // not the same bed
  expect_refused_naming("[warm_start]\nalong = \"drive.frequency_hz\"\n[refine]\ncoarse = 2\n", "[refine]");
}

TEST(Sweep, BadRefineTablesFailNamingTheKey) {
  const std::string bin = RHEOMAP_BINARY;
  expect_refused_naming("[refine]\ncoarse = 1\n", "refine.coarse");
  expect_refused_naming("[refine]\ncoarse = [3, 3, 3]\n", "refine.coarse");
  expect_refused_naming("[refine]\npsi_tolerance = -0.1\n", "refine.psi_tolerance");
  expect_refused_naming("[refine]\ncoarser = 3\n", "refine.coarser");
  expect_refused_naming("refine = 3\n", "refine");
  // A plane needs two axes; --points does not choose a refined map's points.
  const fs::path one = make_sweep("badrefine1", "\"drive.amplitude_m\" = [0.001, 0.002]\n", "[refine]\ncoarse = 2\n");
  EXPECT_EQ(shell(bin + " sweep " + (one / "sweep.toml").string() + " --out " + (one / "out").string() + " --quiet 2> /dev/null"),
            2);
  fs::remove_all(one);
  const fs::path two = make_sweep("badrefine2", kGrid, "[refine]\ncoarse = 2\n");
  EXPECT_EQ(shell(bin + " sweep " + (two / "sweep.toml").string() + " --out " + (two / "out").string() +
                  " --points p000 --quiet 2> /dev/null"),
            2);
  EXPECT_FALSE(fs::exists(two / "out" / "p000" / "summary.json"));
  fs::remove_all(two);
}

TEST(Sweep, BadSweepFilesFailBeforeRunningAnything) {
  const std::string bin = RHEOMAP_BINARY;
  for (const std::string& grid :
       {std::string("\"drive.amplitud_m\" = [0.001, 0.002]\n"), std::string(""), std::string("\"drive.amplitude_m\" = []\n"),
        std::string("\"drive.amplitude_m\" = [-0.001]\n"),
        std::string("gamma = [2.0, 3.0]\n"),  // Gamma alone does not fix A and f
        std::string("\"container.size_m[3]\" = [0.004]\n"),
        // 300 spheres are fewer than fit (0.52 of the box) but more than insertion places (at random or on the lattice)
        std::string("\"particles.count\" = [60, 300]\n"),
        // More points than a sweep may hold (fuzzing found 10^12 values allocated before any check),
        // on one axis or by the product of two.
        std::string("\"drive.frequency_hz\" = { linspace = [15.0, 300.0, 1000000000000] }\n"),
        std::string("\"drive.amplitude_m\" = { linspace = [0.001, 0.002, 1000] }\n"
                    "\"drive.frequency_hz\" = { linspace = [15.0, 300.0, 1000] }\n")}) {
    const fs::path dir = make_sweep("bad", grid);
    EXPECT_EQ(shell(bin + " sweep " + (dir / "sweep.toml").string() + " --out " + (dir / "out").string() + " --quiet"), 2)
        << grid;
    EXPECT_FALSE(fs::exists(dir / "out")) << grid;
    fs::remove_all(dir);
  }
}

}  // namespace
