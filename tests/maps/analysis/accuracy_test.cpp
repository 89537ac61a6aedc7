// The accuracy study: the reference and the cheapest setting within a tolerance, on made-up
// settings; and `rheomap accuracy` end to end on a small scene, its table, picture and bad input.
#include "maps/analysis/accuracy.hpp"

#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>

#include "render/image.hpp"
#include "tests/shell.hpp"

namespace fs = std::filesystem;

namespace rheomap {
namespace {

// `cost`: its wall seconds, and 10^4 steps a second.
AccuracySetting setting(double stiffness, double step, double psi, double cost, std::vector<double> phi,
                        Phase phase = Phase::bouncing_bed) {
  AccuracySetting s;
  s.stiffness_scale = stiffness, s.step_scale = step, s.psi = psi, s.wall_s = cost, s.steps = 1e4 * cost, s.phi_profile = phi;
  s.phase = phase;
  s.mean_height_m = profile_centroid_m(phi, 0.001);
  s.ok = true;
  return s;
}

TEST(Accuracy, ReferenceIsStiffestAtTheSmallestStepAndCheapestWithinToleranceWins) {
  const std::vector<double> ref_phi = {0.5, 0.5, 0.2, 0.0};
  std::vector<AccuracySetting> s = {
      setting(1e-3, 2, 1.20, 1, {0.5, 0.4, 0.3, 0.0}),             // psi off by 20 %: out
      setting(1e-3, 1, 1.02, 2, ref_phi),                          // 2 % everywhere: the cheapest within 3 %
      setting(1e-2, 1, 1.01, 5, ref_phi),                          // within, but dearer
      setting(1e-2, 0.5, 1.00, 10, ref_phi),                       // the reference
      setting(3e-3, 0.5, 1.00, 1.5, ref_phi, Phase::leidenfrost),  // right psi, wrong phase: out
  };
  const int ref = accuracy_reference(s);
  ASSERT_EQ(ref, 3);
  compare_to_reference(s, ref);
  EXPECT_NEAR(s[0].psi_error, 0.20, 1e-12);
  EXPECT_GT(s[0].profile_error, 0.05);
  EXPECT_NEAR(s[1].psi_error, 0.02, 1e-12);
  EXPECT_EQ(s[1].profile_error, 0.0);
  EXPECT_TRUE(s[4].phase_changed);
  judge_settings(s, ref, 0.03, 0.005);  // no twin, no replicas: the spread is not measured
  EXPECT_EQ(cheapest_within(s), 1);
  EXPECT_EQ(s[0].verdict, Verdict::Outside);
  EXPECT_EQ(s[4].verdict, Verdict::Outside);
  judge_settings(s, ref, 0.01, 0.005);
  EXPECT_EQ(cheapest_within(s), 3);  // only the reference itself
  // The centroid of phi: (0.5 * 0.5 + 0.5 * 1.5 + 0.2 * 2.5) / 1.2 mm.
  EXPECT_NEAR(s[3].mean_height_m, 0.001 * (0.25 + 0.75 + 0.5) / 1.2, 1e-15);
}

TEST(Accuracy, TheTwinIsNeitherReferenceNorCandidateAndGivesTheSpread) {
  const std::vector<double> phi = {0.5, 0.5, 0.2, 0.0};
  std::vector<AccuracySetting> s = {setting(1e-2, 1, 1.00, 5, phi), setting(1e-2, 0.5, 0.90, 10, phi),
                                    setting(1e-2, 0.49, 0.99, 0.1, phi)};
  EXPECT_EQ(run_to_run_spread(s), -1);  // no twin
  s[2].twin = true;                     // finest and quickest, but the twin
  const int ref = accuracy_reference(s);
  ASSERT_EQ(ref, 1);
  compare_to_reference(s, ref);
  EXPECT_NEAR(run_to_run_spread(s), 0.09 / 0.90, 1e-12);
  // The twin, 10 % off and the quickest, is no candidate: 0 (11 % off) within 20 %, the reference
  // within 10.5 %; the spread, 0.09 / sqrt 2 = 0.064, is within both tolerances (0.18, 0.0945).
  const AccuracyRule loose = judge_settings(s, ref, 0.2, 0.005);
  EXPECT_NEAR(loose.bed_spread, 0.09 / std::sqrt(2.0), 1e-12);
  EXPECT_TRUE(loose.resolved());
  EXPECT_EQ(cheapest_within(s), 0);
  judge_settings(s, ref, 0.105, 0.005);
  EXPECT_EQ(cheapest_within(s), 1);
  // At 5 % (0.045) the spread is larger: nothing passes or fails.
  const AccuracyRule tight = judge_settings(s, ref, 0.05, 0.005);
  EXPECT_FALSE(tight.resolved());
  EXPECT_EQ(cheapest_within(s), -1);
  for (const auto& x : s) EXPECT_EQ(x.verdict, Verdict::Unresolved);
}

TEST(Accuracy, ReplicasGiveTheSpreadAndTheFloorJudgesAResolvedSolidPoint) {
  const std::vector<double> phi = {0.6, 0.6, 0.6, 0.0};
  std::vector<AccuracySetting> s = {setting(1e-2, 1, 0.95, 5, phi), setting(1e-2, 0.5, 0.90, 10, phi)};
  compare_to_reference(s, 1);
  // Three beds of the reference, psi's standard deviation 0.05 over them, above 3 % of 0.90: unresolved.
  const AccuracyRule r = judge_settings(s, 1, 0.03, 0.005, 3, 0.05);
  EXPECT_NEAR(r.bed_spread, 0.05, 1e-12);
  EXPECT_EQ(r.spread_beds, 3);
  EXPECT_EQ(s[0].verdict, Verdict::Unresolved);
  // A bed resting on the floor: psi 0.0017 against 0.0010 is 70 % off but within the absolute 0.005,
  // and the beds' 12 % spread (0.0002) is far inside it.
  std::vector<AccuracySetting> solid = {setting(1e-2, 1, 0.0010, 5, phi, Phase::solid),
                                        setting(2e-2, 0.5, 0.0017, 10, phi, Phase::solid)};
  compare_to_reference(solid, 1);
  const AccuracyRule f = judge_settings(solid, 1, 0.03, 0.005, 3, 0.0002);
  EXPECT_TRUE(f.resolved());
  EXPECT_DOUBLE_EQ(f.psi_tolerance, 0.005);
  EXPECT_EQ(solid[0].verdict, Verdict::Within);
  EXPECT_EQ(cheapest_within(solid), 0);
}

TEST(Accuracy, TheCheapestIsByItsStepsNotItsWallTime) {
  const std::vector<double> phi = {0.5, 0.5, 0.2, 0.0};
  // Both within; the first took less wall time on a loaded machine, the second fewer steps.
  std::vector<AccuracySetting> s = {setting(1e-2, 1, 1.00, 50, phi), setting(2e-2, 1, 1.01, 80, phi),
                                    setting(2e-2, 0.5, 1.00, 100, phi)};
  s[0].steps = 4e6, s[1].steps = 3e6, s[2].steps = 6e6;
  compare_to_reference(s, 2);
  judge_settings(s, 2, 0.03, 0.005);
  EXPECT_EQ(cheapest_within(s), 1);
}

// accuracy.csv read back for its profile columns, as untrusted text: by the header's names, a row
// whose cells are not whole finite numbers (or of a failed setting) keeping nothing.
TEST(Accuracy, TheTablesProfileColumnsAreReadByNameAndOddRowsKeepNothing) {
  const fs::path file = fs::temp_directory_path() / ("rheomap_kept_" + std::to_string(::getpid()) + ".csv");
  std::ofstream(file) << "folder,stiffness_scale,step_scale,mean_height_mm,height_error,profile_error,role,verdict\n"
                         "p000,0.1,2,20.5,0.01,0.02,ladder,within\n"
                         "p001,0.2,1,20.6,0,0,reference,within\n"
                         "p002,0.1,1,20.4,0.01abc,0.02,ladder,within\n"  // text after the number
                         "p003,0.1,0.5,nan,0.01,0.02,ladder,within\n"
                         "p004,0.1,4,20.4,0.01,0.02,ladder,failed\n"
                         "p005,0.1,8\n";  // short
  const KeptProfiles k = read_kept_profiles(file);
  EXPECT_EQ(k.reference, "p001");
  ASSERT_EQ(k.by_folder.size(), 2u);
  EXPECT_NEAR(k.by_folder.at("p000").mean_height_m, 0.0205, 1e-12);
  EXPECT_EQ(k.by_folder.at("p000").profile_error, 0.02);
  std::ofstream(file) << "folder,stiffness_scale,step_scale,mean_height_mm\np000,0.1,2,20.5\n";  // no error columns
  EXPECT_TRUE(read_kept_profiles(file).by_folder.empty());
  EXPECT_TRUE(read_kept_profiles(file.string() + ".missing").by_folder.empty());
  fs::remove(file);
}

// Kept errors stand only against the reference they were taken against; against another they are
// unknown, and no tolerance accepts an unknown.
TEST(Accuracy, KeptErrorsAgainstAnotherReferenceAreUnknown) {
  const std::vector<double> phi = {0.5, 0.5, 0.2, 0.0};
  std::vector<AccuracySetting> s = {setting(1e-3, 1, 1.00, 2, {}), setting(1e-2, 0.5, 1.00, 10, {})};
  for (auto& x : s) x.profile_kept = true, x.height_error = x.profile_error = 0.001;
  s[0].folder = "p000", s[1].folder = "p001";
  s[0].kept_reference = s[1].kept_reference = "p001";
  std::vector<AccuracySetting> stale = s;
  compare_to_reference(s, 1);
  EXPECT_EQ(s[0].profile_error, 0.001);
  judge_settings(s, 1, 0.03, 0.005);
  EXPECT_EQ(s[0].verdict, Verdict::Within);
  stale[0].kept_reference = "p009";  // written when another setting was the reference
  compare_to_reference(stale, 1);
  EXPECT_TRUE(std::isnan(stale[0].profile_error));
  judge_settings(stale, 1, 0.03, 0.005);
  EXPECT_NE(stale[0].verdict, Verdict::Within);
}

TEST(Accuracy, CommandWritesTheTableAndThePicture) {
  const fs::path dir = fs::temp_directory_path() / ("rheomap_accuracy_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  std::ofstream(dir / "small.toml") << "[container]\nsize_m = [0.02, 0.006, 0.02]\n[drive]\namplitude_m = 0.002\n"
                                       "frequency_hz = 40.0\ncycles = 4\nrecord_cycles = 4\n[particles]\ncount = 60\nseed = 3\n"
                                       "[output]\nframes_per_cycle = 8\n";
  const std::string bin = RHEOMAP_BINARY, base = bin + " accuracy " + (dir / "small.toml").string() + " --cache-dir " +
                                                 (dir / "cache").string() + " --quiet";
  ASSERT_EQ(shell(base + " --out " + (dir / "study").string() + " --stiffness 1e-2,3e-2 --step 2,1"), 0);
  std::ifstream csv(dir / "study" / "accuracy.csv");
  std::string line;
  std::getline(csv, line);
  EXPECT_EQ(line.rfind("stiffness_scale,step_scale,dt_s,wall_s,psi,", 0), 0u) << line;
  int rows = 0, references = 0, twins = 0;
  double ref_dt = 0, twin_dt = 0;
  while (std::getline(csv, line)) {
    ++rows;
    std::stringstream in(line);
    std::vector<std::string> col;
    for (std::string c; std::getline(in, c, ',');) col.push_back(c);
    ASSERT_EQ(col.size(), 19u) << line;
    EXPECT_TRUE(col[16] == "within" || col[16] == "outside" || col[16] == "unresolved") << line;
    EXPECT_GT(std::stod(col[17]), 0) << "every run's CPU time: " << line;
    EXPECT_GT(std::stod(col[18]), 0) << "its steps: " << line;
    // The reference (3e-2, x1) has no error against itself.
    if (col[15] == "reference") {
      EXPECT_EQ(line.rfind("0.03,1,", 0), 0u) << line;
      EXPECT_EQ(col[6], "0");
      EXPECT_EQ(col[8], "0");
      ref_dt = std::stod(col[2]);
      ++references;
    }
    // Its twin, at 1.02 x its step, follows another trajectory of the 60 spheres: psi moves.
    if (col[15] == "twin") {
      EXPECT_EQ(line.rfind("0.03,1.02,", 0), 0u) << line;
      EXPECT_GT(std::stod(col[6]), 0) << line;
      twin_dt = std::stod(col[2]);
      ++twins;
    }
  }
  EXPECT_EQ(rows, 5);
  EXPECT_EQ(references, 1);
  EXPECT_EQ(twins, 1);
  EXPECT_NEAR(twin_dt / ref_dt, 1.02, 1e-5);
  const auto img = render::read_png((dir / "study" / "work_precision.png").string());
  EXPECT_GT(img.non_background_fraction(), 0.01);
  int blue = 0, red = 0, green = 0;  // the two knobs' curves, and the twin
  for (std::size_t k = 0; k < img.rgb.size(); k += 3) {
    blue += img.rgb[k] == 31 && img.rgb[k + 1] == 119 && img.rgb[k + 2] == 180;
    red += img.rgb[k] == 214 && img.rgb[k + 1] == 39 && img.rgb[k + 2] == 40;
    green += img.rgb[k] == 44 && img.rgb[k + 1] == 160 && img.rgb[k + 2] == 44;
  }
  EXPECT_GT(blue, 50);
  EXPECT_GT(red, 50);
  EXPECT_GT(green, 50);
  // Without the run files (a fresh clone keeps the summaries and the table) the same command runs
  // nothing, judges the settings again from the table's profile columns and draws the picture again.
  auto text_of = [](const fs::path& f) {
    std::stringstream b;
    b << std::ifstream(f).rdbuf();
    return b.str();
  };
  const std::string table = text_of(dir / "study" / "accuracy.csv");
  for (const auto& e : fs::recursive_directory_iterator(dir / "study"))
    if (e.path().extension() == ".h5" || e.path().extension() == ".xdmf" || e.path().filename() == "checkpoint.bin") fs::remove(e.path());
  fs::remove(dir / "study" / "work_precision.png");
  ASSERT_EQ(shell(base + " --out " + (dir / "study").string() + " --stiffness 1e-2,3e-2 --step 2,1"), 0);
  EXPECT_EQ(text_of(dir / "study" / "accuracy.csv"), table);
  EXPECT_TRUE(fs::exists(dir / "study" / "work_precision.png"));
  for (const auto& e : fs::recursive_directory_iterator(dir / "study")) EXPECT_NE(e.path().extension(), ".h5") << "ran again: " << e.path();
  // Bad input stops before anything runs.
  EXPECT_EQ(shell(base + " --out " + (dir / "bad1").string() + " --stiffness 0,1e-3"), 2);
  EXPECT_EQ(shell(base + " --out " + (dir / "bad2").string() + " --set numerics.stifness_scale=1"), 2);
  EXPECT_FALSE(fs::exists(dir / "bad1"));
  EXPECT_FALSE(fs::exists(dir / "bad2"));
  fs::remove_all(dir);
}

}  // namespace
}  // namespace rheomap
