// One run's analysis: damping measures on runs with known answers, the phase rules on synthetic
// order parameters, and the command's bad input.
#include <sys/wait.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <nlohmann/json.hpp>
#include <numbers>
#include <random>
#include <stdexcept>

#include <gtest/gtest.h>

#include "maps/analysis/fields_file.hpp"
#include "maps/analysis/phase_classifier.hpp"
#include "maps/analysis/roll_modes.hpp"
#include "maps/analysis/run_analysis.hpp"
#include "maps/analysis/run_summary.hpp"
#include "maps/analysis/surface_waves.hpp"
#include "sim/run.hpp"
#include "sim/run_file.hpp"
#include "tests/shell.hpp"

namespace fs = std::filesystem;

namespace rheomap {
namespace {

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
  ASSERT_EQ(shell(std::string(RHEOMAP_BINARY) + " run " + (dir / "scene.toml").string() + " --out " + (dir / "r").string() +
                  " --quiet"),
            0);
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
                  " --quiet --set drive.record_cycles=0"),
            0);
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
                                  {"drive.amplitude_m=0.0005", "drive.frequency_hz=15", "drive.cycles=8", "drive.record_cycles=4",
                                   "output.frames_per_cycle=8"});
  RunOptions opt;
  opt.out_dir = dir.string();
  opt.fill.cache_dir = (fs::temp_directory_path() / "rheomap_test_cache").string();
  const RunResult r = run_scene(s, opt);
  ASSERT_EQ(r.status, "ok");
  const RunReader run((dir / "run.h5").string());
  const RunAnalysis a = analyse_run(run, AnalysisOptions{});
  EXPECT_EQ(a.phase, Phase::solid);
  ASSERT_TRUE(a.damping.psi.has_value());
  EXPECT_LT(std::fabs(*a.damping.psi), 0.02);
  EXPECT_NEAR(a.damping.apparent_mass_kg.mean / r.total_mass_kg, 1.0, 0.02);
  EXPECT_LT(std::fabs(a.damping.phase_lag_rad.mean), 0.05);
  // The whole drive as a per-cycle series: every cycle in it, an interval, and a solid psi inside it.
  const CycleSeries& cs = a.damping.series;
  EXPECT_EQ(cs.cycles, 8);
  ASSERT_TRUE(cs.psi && cs.psi_half_width);
  EXPECT_LT(std::fabs(*cs.psi), 0.02);
  EXPECT_FALSE(cs.levels.two_levels);
  fs::remove_all(dir);
}

// One synthetic set of order parameters per phase, made for it: a bed thrown as a body that lands
// dense, and from it the others.
std::vector<std::pair<std::string, OrderParameters>> synthetic() {
  OrderParameters base;
  base.box_height_over_d = 25;
  base.phi_max = 0.55;
  base.flight_fraction = 0.5;
  base.z_at_max_over_d = 2;
  base.phi_floor = 0.5;
  base.phi_lid = 0.0;
  base.collective_motion = 5;
  auto with = [&](auto change) {
    OrderParameters o = base;
    change(o);
    return o;
  };
  auto floating = [](OrderParameters& o) { o.collective_motion = 0.03, o.z_at_max_over_d = 10, o.phi_floor = 0.1; };
  return {
      {"solid", with([](OrderParameters& o) { o.flight_fraction = 0.0; })},
      {"bouncing_bed", base},
      {"undulations", with([](OrderParameters& o) { o.undulation_over_d = 2.0; })},
      {"leidenfrost", with(floating)},
      {"buoyancy_convection", with([&](OrderParameters& o) {
         floating(o);
         o.convection = 0.5, o.convection_noise = 0.05, o.convection_persistence = 0.9;
       })},
      {"bidirectional_leidenfrost", with([&](OrderParameters& o) {
         floating(o);
         o.z_at_max_over_d = 12, o.phi_lid = 0.05, o.lid_contact_fraction = 1.0, o.lid_impulse = 0.03;
         o.lid_power_share = 0.2, o.lid_temperature_ratio = 50;
       })},
      {"gas", with([](OrderParameters& o) { o.phi_max = 0.08, o.z_at_max_over_d = 0.5, o.phi_floor = 0.08; })},
  };
}

// The synthetic case of one phase, by name.
OrderParameters the(const std::string& name) {
  for (const auto& [n, o] : synthetic())
    if (n == name) return o;
  throw std::logic_error(name);
}

TEST(Analysis, EachPhaseRuleFiresOnItsOwnSyntheticFieldAndNoOther) {
  const auto cases = synthetic();
  ASSERT_EQ(cases.size(), phase_rules().size());
  for (const auto& [name, op] : cases) {
    for (const auto& rule : phase_rules())
      EXPECT_EQ(rule.holds(op), phase_name(rule.phase) == name)
          << "rule " << phase_name(rule.phase) << " on the case made for " << name;
    EXPECT_EQ(phase_name(classify_phase(op)), name);
  }
}

// The cases the old rules got wrong (issue 19), with the order parameters measured on the paper
// map's points (docs/phases.md), each against the rule it must meet.
TEST(Analysis, SlabsAtTheLidTailsAtTheLidAndNoiseAreNotSuspendedPhases) {
  // A slab pressed at the lid over an empty floor, thrown up every third cycle (A 4 mm, f 60 Hz):
  // both walls' layers dilute at some phase, but it moves as one body and strikes the lid.
  OrderParameters slab = the("bouncing_bed");
  slab.period_cycles = 3, slab.z_at_max_over_d = 5.25, slab.phi_floor = 0.2, slab.phi_lid = 0.45;
  slab.collective_motion = 22, slab.lid_impulse = 0.6, slab.lid_power_share = 0.57, slab.lid_contact_fraction = 0.75;
  EXPECT_EQ(classify_phase(slab), Phase::bouncing_bed);
  EXPECT_TRUE(strikes_lid(slab));
  // The same slab, its centre of mass barely moving (a cluster), still strikes the lid hard: a body.
  slab.collective_motion = 0.05;
  EXPECT_EQ(classify_phase(slab), Phase::bouncing_bed);
  // A Leidenfrost cluster whose gas tail reaches the lid in every cycle, taking 1 % of the power.
  OrderParameters tail = the("leidenfrost");
  tail.lid_contact_fraction = 1.0, tail.lid_impulse = 0.01, tail.phi_lid = 0.01, tail.lid_power_share = 0.01,
  tail.lid_temperature_ratio = 80;
  EXPECT_EQ(classify_phase(tail), Phase::leidenfrost);
  EXPECT_FALSE(strikes_lid(tail));
  tail.lid_power_share = 0.2;  // the lid heating its own gas layer: bidirectional
  EXPECT_EQ(classify_phase(tail), Phase::bidirectional_leidenfrost);
  tail.lid_temperature_ratio = 0.5;  // ... but not if that layer is colder than the cluster
  EXPECT_EQ(classify_phase(tail), Phase::leidenfrost);
  // Noise that is no rolls: as large as the mean flow, or a different pattern in each half.
  OrderParameters noisy = the("buoyancy_convection");
  noisy.convection_noise = 0.2;
  EXPECT_EQ(classify_phase(noisy), Phase::leidenfrost);
  noisy.convection_noise = 0.16;
  EXPECT_EQ(classify_phase(noisy), Phase::buoyancy_convection);
  noisy.convection_persistence = -0.6;
  EXPECT_EQ(classify_phase(noisy), Phase::leidenfrost);
  // Rolls driven by wall friction in a period-doubled bed that lands dense (A 1.5 mm, f 30 Hz): no
  // floated or fluidised base state, so a bouncing bed.
  OrderParameters doubled = the("buoyancy_convection");
  doubled.period_cycles = 2, doubled.z_at_max_over_d = 5.75, doubled.phi_floor = 0.4, doubled.collective_motion = 0.235;
  EXPECT_EQ(classify_phase(doubled), Phase::bouncing_bed);
  doubled.collective_motion = 0.05;  // fluidised: the same rolls are convection
  EXPECT_EQ(classify_phase(doubled), Phase::buoyancy_convection);
  // Halves that land in turn, a flat surface about its mean shape (A 1.5 mm, f 30 Hz): undulations.
  OrderParameters standing = doubled;
  standing.collective_motion = 0.235, standing.undulation_over_d = 0.71, standing.column_wave = 0.57;
  EXPECT_EQ(classify_phase(standing), Phase::undulations);
  // An arched slab, its middle off the floor at every phase (A 4 mm, f 30 Hz): undulations.
  OrderParameters arched = the("leidenfrost");
  arched.phi_floor = 0.24, arched.collective_motion = 0.29, arched.undulation_over_d = 1.37;
  EXPECT_EQ(classify_phase(arched), Phase::undulations);
}

TEST(Analysis, ALengthenedRecordingSaysWhatTheShorterOneSuspected) {
  const Scene sc = load_scene_text("[drive]\namplitude_m = 0.001\nfrequency_hz = 40.0\n", "test.toml");
  RunSummary summary = RunSummary::of_run(sc, RunResult{});
  OrderParameters before;
  before.convection = 0.31, before.convection_noise = 0.12, before.convection_persistence = 0.2;
  summary.add_lengthening(before, 8);
  const fs::path file = fs::temp_directory_path() / ("rheomap_lengthened_" + std::to_string(::getpid()) + ".json");
  summary.write(file);
  std::ifstream in(file);
  const auto j = nlohmann::json::parse(in)["run_control"]["lengthened_for"];
  EXPECT_EQ(j["reason"], "rolls to confirm");
  EXPECT_EQ(j["recorded_cycles"], 8);
  EXPECT_DOUBLE_EQ(j["convection"].get<double>(), 0.31);
  EXPECT_DOUBLE_EQ(j["convection_noise"].get<double>(), 0.12);
  EXPECT_DOUBLE_EQ(j["convection_persistence"].get<double>(), 0.2);
  fs::remove(file);
}

TEST(Analysis, RollsTooNoisyOrUnsettledToCallAreSuspectedOnlyOverABaseThatCanConvect) {
  const auto cases = synthetic();
  OrderParameters o = the("buoyancy_convection");
  EXPECT_FALSE(rolls_suspected(o)) << "rolls already called are not suspected";
  EXPECT_TRUE(rolls_to_confirm(o)) << "but called from the first recording alone, they are recorded longer";
  o.convection_noise = 0.2;  // the mean flow within three of its standard errors
  EXPECT_EQ(classify_phase(o), Phase::leidenfrost);
  EXPECT_TRUE(rolls_suspected(o));
  o.convection_noise = 0.05, o.convection_persistence = 0.2;  // halves not yet the same pattern
  EXPECT_TRUE(rolls_suspected(o));
  o.convection = 0.1;  // a mean flow below roll size: nothing to confirm
  EXPECT_FALSE(rolls_suspected(o));
  EXPECT_FALSE(rolls_to_confirm(o));
  // A flow over a bed that lands dense, or a body: no base state for buoyancy convection.
  OrderParameters landing = the("bouncing_bed");
  landing.convection = 0.4, landing.convection_noise = 0.2;
  EXPECT_FALSE(rolls_suspected(landing));
  for (const auto& [name, c] : cases)
    if (name != "leidenfrost" && name != "bidirectional_leidenfrost" && name != "buoyancy_convection") {
      EXPECT_FALSE(rolls_suspected(c)) << name;
      EXPECT_FALSE(rolls_to_confirm(c)) << name;
    }
}

}  // namespace
}  // namespace rheomap

namespace rheomap {
namespace {

// Frames sit exactly on unshifted bins' edges (at 8 or 16 per cycle into 8 bins); rounding either
// way must not put two frames of a cycle in one bin and none in the next.
// A synthetic run.h5: a slab of 90 spheres (3 simple-cubic layers, phi 0.52) in a 20 x 6 x 30 mm
// box shaken at A = 2 mm, f = 30 Hz, for 16 recorded cycles of 32 frames; the slab's base at
// `base_m(c, j)` above the floor in frame j of cycle c, its spheres moving at `velocity(k, c, j)`;
// `at_lid` spheres of the top layer sit under the lid instead; the walls take `work(c)` in cycle
// c, the lid `lid_share` of it, and the lid's impulse per cycle is `lid_impulse` M A omega. No
// floor force at all, so the bed counts as in flight.
struct SyntheticBed {
  std::function<double(int, int)> base_m = [](int, int) { return 0.016; };
  std::function<Vec3(int, int, int)> velocity = [](int, int, int) { return Vec3{}; };
  std::function<double(int)> work = [](int) { return 1e-4; };
  int at_lid = 0;
  double lid_share = 0, lid_impulse = 0;
};
constexpr double kSynthA = 0.002, kSynthF = 30, kSynthR = 0.001, kSynthH = 0.03;
constexpr int kSynthFpc = 32;

fs::path synthetic_run(const std::string& name, const SyntheticBed& bed) {
  const fs::path dir = fs::temp_directory_path() / ("rheomap_an_" + name + "_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const double omega = 2 * std::numbers::pi * kSynthF, r = kSynthR;
  const int cycles = 16, samples = 64;
  RunFileHeader h;
  h.scene_text =
      "[container]\nsize_m = [0.02, 0.006, 0.03]\n[drive]\namplitude_m = 0.002\nfrequency_hz = 30.0\ncycles = 16\n"
      "record_cycles = 16\n[particles]\ncount = 90\ndiameter_m = 0.002\n[output]\nframes_per_cycle = 32\n";
  h.amplitude_m = kSynthA, h.frequency_hz = kSynthF, h.frames_per_cycle = kSynthFpc, h.dt_s = 1e-6;
  h.radius_m.assign(90, r);
  const double mass = 90 * 7800 * 4.0 / 3.0 * std::numbers::pi * r * r * r;  // the scene's default material
  {
    RunFileWriter w((dir / "run.h5").string(), h);
    EnergySample e{};
    for (int c = 0; c < cycles; ++c) {
      for (int j = 0; j < kSynthFpc; ++j) {
        const double t = (c + (j + 1.0) / kSynthFpc) / kSynthF, zb = kSynthA * std::sin(omega * t);
        std::vector<float> pos, vel;
        for (int k = 0; k < 90; ++k) {
          const int ix = k % 10, iy = (k / 10) % 3, iz = k / 30;
          const bool lid = k >= 90 - bed.at_lid;
          pos.push_back(static_cast<float>(r + 2 * r * ix));
          pos.push_back(static_cast<float>(r + 2 * r * iy));
          pos.push_back(static_cast<float>(zb + (lid ? kSynthH - r : bed.base_m(c, j) + r + 2 * r * iz)));
          const Vec3 v = bed.velocity(k, c, j);
          vel.insert(vel.end(), {static_cast<float>(v.x), static_cast<float>(v.y), static_cast<float>(v.z)});
        }
        w.append_frame(t, zb, kSynthA * omega * std::cos(omega * t), pos, vel, {});
      }
      for (int k = 0; k < samples; ++k) {
        e.t_s = (c + k / double(samples)) / kSynthF;
        w.append_energy(e);
        // Cumulative books, spread evenly over the cycle.
        const double dw = bed.work(c) / samples;
        e.ledger.wall_work_J += dw;
        e.ledger.wall_work_by_wall_J[kLidWall] += bed.lid_share * dw;
        e.ledger.wall_work_by_wall_J[kFloorWall] += (1 - bed.lid_share) * dw;
        e.ledger.wall_impulse_Ns[kLidWall].z -= bed.lid_impulse * mass * kSynthA * omega / samples;
      }
      CycleRecord rec;
      rec.index = c, rec.t_start_s = c / kSynthF, rec.wall_work_J = bed.work(c);
      w.append_cycle(rec);
    }
    e.t_s = cycles / kSynthF;  // the last cycle's close, as a run writes it
    w.append_energy(e);
  }
  return dir;
}

// The slab lands (its base on the floor) in the cycles `lands` picks, for 3 of the 4 frames of
// one drive-phase bin; otherwise it hangs at 8 d.
fs::path synthetic_bed(const std::string& name, const std::function<bool(int)>& lands, const std::function<double(int)>& work) {
  SyntheticBed bed;
  bed.work = work;
  bed.base_m = [lands](int c, int j) {
    const double t = (c + (j + 1.0) / kSynthFpc) / kSynthF;
    int landed = 0;  // frames of this cycle already down in bin 2
    for (int q = 0; q < j; ++q) {
      const double tq = (c + (q + 1.0) / kSynthFpc) / kSynthF;
      landed += phase_bin(std::fmod(2 * std::numbers::pi * kSynthF * tq, 2 * std::numbers::pi), 8, kSynthFpc) == 2;
    }
    const bool down = lands(c) &&
                      phase_bin(std::fmod(2 * std::numbers::pi * kSynthF * t, 2 * std::numbers::pi), 8, kSynthFpc) == 2 &&
                      landed < 3;
    return down ? 0.0 : 0.016;
  };
  return synthetic_run(name, bed);
}

// Period doubling: a bed that lands only every second cycle is over a dilute floor in every bin
// of one cycle's phase (at its landings the floor is half full on average), which the Leidenfrost
// rule reads as a floating cluster. The wall work, alternating hard and soft, says the motion
// repeats every two cycles; the floor is then judged by bins over two cycles, and the bed is a
// bouncing bed. The same slab landing every cycle, or never, keeps its label.
TEST(Analysis, APeriodDoubledBouncingBedIsNotLeidenfrost) {
  auto jitter = [](int c) { return 1 + 0.01 * std::sin(12.9898 * c); };  // ~1 % scatter, no alternation
  struct Case {
    std::string name;
    std::function<bool(int)> lands;
    std::function<double(int)> work;
    bool period_two;
    int period;
    std::string phase;
  };
  const Case cases[] = {{"every_second", [](int c) { return c % 2 == 0; },
                         [&](int c) { return (c % 2 ? 1e-5 : 1e-3) * jitter(c); }, true, 2, "bouncing_bed"},
                        {"every_third", [](int c) { return c % 3 == 0; },
                         [&](int c) { return (c % 3 ? 1e-5 : 1e-3) * jitter(c); }, false, 3, "bouncing_bed"},
                        {"every", [](int) { return true; }, [&](int c) { return 1e-3 * jitter(c); }, false, 1, "bouncing_bed"},
                        {"never", [](int) { return false; }, [&](int c) { return 1e-4 * jitter(c); }, false, 1, "leidenfrost"}};
  for (const Case& k : cases) {
    const fs::path dir = synthetic_bed(k.name, k.lands, k.work);
    const RunAnalysis a = analyse_run(RunReader((dir / "run.h5").string()), AnalysisOptions{});
    EXPECT_EQ(a.damping.period_two, k.period_two) << k.name << ": " << a.damping.period_two_test;
    EXPECT_EQ(a.order.period_cycles, k.period) << k.name;
    EXPECT_EQ(phase_name(a.phase), k.phase) << k.name << ": phi_floor " << a.order.phi_floor << ", phi_max " << a.order.phi_max
                                            << ", peak at " << a.order.z_at_max_over_d << " d";
    EXPECT_GT(a.order.flight_fraction, 0.5);
    EXPECT_GT(a.order.phi_max, 0.4);
    if (k.period > 1) {  // the trap: judged by one cycle's phase bins, the floor looks dilute
      const cg::PlaneCells cells = cg::cells_for_box(0.02, 0.006, 0.03, 0.5 * 0.002);
      auto densest_floor = [&](const std::vector<cg::Fields>& bins) {  // over the bins, the floor layer's phi
        double densest = 0;
        for (const auto& b : bins) {
          const auto prof = cg::profile_over_x(cells, b.packing_fraction);
          double sum = 0;
          int n = 0;
          for (int z = 0; z < cells.nz; ++z)
            if (cells.z_m(z) < 0.002 && std::isfinite(prof[z])) sum += prof[z], ++n;
          if (n) densest = std::max(densest, sum / n);
        }
        return densest;
      };
      const double floor_one_cycle = densest_floor(a.phase_binned);
      EXPECT_LE(floor_one_cycle, 0.5 * a.order.phi_max);
      EXPECT_GT(a.order.phi_floor, 0.5 * a.order.phi_max);
      // The bins over the whole period see it land, and fields.h5 keeps them for the pictures.
      ASSERT_EQ(a.period_binned.size(), static_cast<std::size_t>(8 * k.period)) << k.name;
      EXPECT_GT(densest_floor(a.period_binned), 0.5 * a.order.phi_max) << k.name;
      FieldsFile::write(dir / "fields.h5", a, AnalysisOptions{});
      const FieldsFile f = FieldsFile::read(dir / "fields.h5");
      EXPECT_EQ(f.period_cycles, k.period) << k.name;
      EXPECT_EQ(f.period_packing_fraction.size(), static_cast<std::size_t>(8 * k.period) * f.nx * f.nz) << k.name;
    }
    fs::remove_all(dir);
  }
}

// A dense slab pressed at the lid over an empty floor, thrown there as one piece: both walls'
// layers read dilute at some phase and the old rules floated it; it is a bouncing bed striking the lid.
TEST(Analysis, ASlabThrownAtTheLidIsABouncingBedThatStrikesIt) {
  SyntheticBed bed;
  bed.base_m = [](int, int j) { return j < 24 ? kSynthH - 6 * kSynthR : 0.010; };  // at the lid, then falling
  bed.velocity = [](int k, int c, int j) {
    std::mt19937 rng(static_cast<unsigned>(k * 7919 + c * 104729 + j));
    std::normal_distribution<double> jitter(0.0, 0.02);
    return Vec3{jitter(rng), jitter(rng), (j < 24 ? 0.1 : -0.8) + jitter(rng)};
  };
  bed.lid_share = 0.5, bed.lid_impulse = 0.5;
  const fs::path dir = synthetic_run("slab_at_lid", bed);
  const RunAnalysis a = analyse_run(RunReader((dir / "run.h5").string()), AnalysisOptions{});
  EXPECT_NEAR(a.order.lid_impulse, 0.5, 1e-6);
  EXPECT_NEAR(a.order.lid_power_share, 0.5, 1e-9);
  EXPECT_LE(a.order.phi_floor, 0.5 * a.order.phi_max) << "the trap: an empty floor at every phase";
  EXPECT_GT(a.order.collective_motion, 1.0);
  EXPECT_EQ(phase_name(a.phase), "bouncing_bed");
  EXPECT_TRUE(strikes_lid(a.order));
  fs::remove_all(dir);
}

// A Leidenfrost cluster (8 d up, its spheres agitated about a still centre of mass) whose gas tail
// reaches the lid: three fast spheres there, 1 % of the lid's share of the work. Leidenfrost; the
// same with the lid doing a fifth of the work on a hot layer of its own is bidirectional.
TEST(Analysis, ALeidenfrostTailAtTheLidIsNotBidirectionalUntilTheLidDrivesIt) {
  SyntheticBed bed;
  bed.at_lid = 3;
  bed.velocity = [](int k, int c, int j) {
    std::mt19937 rng(static_cast<unsigned>(k * 7919 + c * 104729 + j));
    std::normal_distribution<double> thermal(0.0, k >= 87 ? 1.0 : 0.3);
    return Vec3{thermal(rng), thermal(rng), thermal(rng)};
  };
  bed.lid_share = 0.01, bed.lid_impulse = 0.01;
  for (const auto& [share, phase] : {std::pair{0.01, "leidenfrost"}, std::pair{0.2, "bidirectional_leidenfrost"}}) {
    bed.lid_share = share;
    const fs::path dir = synthetic_run("tail_at_lid", bed);
    const RunAnalysis a = analyse_run(RunReader((dir / "run.h5").string()), AnalysisOptions{});
    EXPECT_LT(a.order.collective_motion, 0.1);
    EXPECT_EQ(a.order.lid_contact_fraction, 1.0) << "the old rule's 'gas under the lid' held";
    EXPECT_GT(a.order.lid_temperature_ratio, 1.0);
    EXPECT_LE(a.order.phi_lid, 0.5 * a.order.phi_max);
    EXPECT_EQ(phase_name(a.phase), phase) << "lid share " << share;
    EXPECT_FALSE(strikes_lid(a.order));
    fs::remove_all(dir);
  }
}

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
                  " --quiet --set drive.amplitude_m=0.001 --set output.frames_per_cycle=8"),
            0);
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

// Rolls: a persistent mode-2 mean flow is read at its amplitude with a small noise estimate; noise
// alone, independent in each quarter of a recording, gives a noise estimate about as large as the
// "amplitude" it fakes, so it fails the three-times-its-noise test that real rolls pass.
TEST(Analysis, RollModesTellPersistentFlowFromNoise) {
  const int nx = 40, nz = 10, bins = 8;
  std::mt19937 rng(5);
  std::normal_distribution<double> noise(0.0, 1.0);
  auto quarter = [&](double roll_m_s, double noise_m_s) {
    std::vector<cg::Fields> out(bins);
    for (auto& f : out) {
      f.cells.nx = nx, f.cells.nz = nz;
      f.vz_m_s.resize(nx * nz);
      for (int k = 0; k < nz; ++k)
        for (int i = 0; i < nx; ++i)
          f.vz_m_s[k * nx + i] = roll_m_s * std::cos(2 * std::numbers::pi * 2 * (i + 0.5) / nx) + noise_m_s * noise(rng);
    }
    return roll_modes(out, std::vector<char>(nz, 1), 0, nx);
  };
  auto recording = [&](double roll_m_s, double noise_m_s) {
    std::vector<std::array<std::complex<double>, 5>> parts;
    for (int p = 0; p < 4; ++p) parts.push_back(quarter(roll_m_s, noise_m_s));
    return roll_estimate(parts);
  };
  // Rolls alone, 0.02 m/s: exact, no noise.
  const RollEstimate clean = recording(0.02, 0);
  EXPECT_NEAR(clean.amplitude_m_s, 0.02, 1e-12);
  EXPECT_NEAR(clean.noise_m_s, 0.0, 1e-12);
  // Noise alone (0.1 m/s per cell): over 200 recordings the mode it fakes is never three times its
  // noise estimate.
  int passed = 0;
  double amplitude = 0;
  for (int trial = 0; trial < 200; ++trial) {
    const RollEstimate e = recording(0, 0.1);
    passed += e.amplitude_m_s >= 3 * e.noise_m_s;
    amplitude += e.amplitude_m_s / 200;
  }
  EXPECT_GT(amplitude, 0.001);  // the noise does fake a mode ...
  EXPECT_EQ(passed, 0);         // ... which the test sees through
  // Rolls of 0.01 m/s under a fifth of that noise: read within a tenth, far above three times the noise.
  const RollEstimate both = recording(0.01, 0.02);
  EXPECT_NEAR(both.amplitude_m_s, 0.01, 0.001);
  EXPECT_GT(both.amplitude_m_s, 3 * both.noise_m_s);
  // Flow that reverses from one quarter to the next is no roll: its mean is zero.
  const auto a = quarter(0.02, 0);
  auto b = a;
  for (auto& m : b) m = -m;
  EXPECT_NEAR(roll_estimate({a, b, a, b}).amplitude_m_s, 0.0, 1e-12);
}

// Undulations: a standing wave that swings both ways from cycle to cycle counts at its amplitude; a
// surface that keeps one tilted or dented shape (a heap, the dent over a roll) is no wave.
TEST(Analysis, SurfaceWavesAreWhatSwingsAboutTheMeanShape) {
  const int n = 50;
  std::vector<std::vector<double>> wave, tilt;
  for (int t = 0; t < 64; ++t) {
    std::vector<double> w(n), h(n);
    for (int i = 0; i < n; ++i) {
      const double x = (i + 0.5) / n;
      w[i] = 0.004 * std::cos(2 * std::numbers::pi * 3 * x) * (t % 2 ? 1 : -1);  // mode 3, period doubled
      h[i] = 0.006 * std::cos(std::numbers::pi * 2 * x);                         // a fixed dent
    }
    wave.push_back(w), tilt.push_back(h);
  }
  EXPECT_NEAR(largest_mode(wave[0]), 0.004, 1e-12);
  EXPECT_NEAR(wave_amplitude(wave), 0.004, 1e-12);
  EXPECT_NEAR(largest_mode(tilt[0]), 0.006, 1e-12);
  EXPECT_NEAR(wave_amplitude(tilt), 0.0, 1e-12);
  // Both at once: only the wave.
  for (int t = 0; t < 64; ++t)
    for (int i = 0; i < n; ++i) tilt[t][i] += wave[t][i];
  EXPECT_NEAR(wave_amplitude(tilt), 0.004, 1e-12);
}

}  // namespace
}  // namespace rheomap
