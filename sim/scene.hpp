#pragma once
// A scene: everything one run needs, in SI units, validated. Loaded from TOML
// (scene_loader.cpp) with the keys of scene_schema.cpp.
#include <cstdint>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

#include "material.hpp"
#include "vec3.hpp"

namespace rheomap {

// Bad input: the message names the file, the key and the problem.
struct SceneError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

struct ExplicitParticle {
  Vec3 position_m;  // container frame
  Vec3 velocity_m_s;
  Vec3 angular_velocity_rad_s;
  double diameter_m = 0;
};

struct ContactSpec {
  double restitution = 0.92;
  double friction = 0.3;
  double rolling_friction = 0.01;
};

struct Scene {
  std::string source = "<scene>";  // where it came from, for messages
  std::string text;                // the effective TOML (overrides applied)
  // The file's own text and the overrides, as given: what reloads the scene to the last bit
  // (the effective TOML is written with fewer digits than a double holds).
  std::string file_text;
  std::vector<std::string> overrides;

  Vec3 size_m{0.100, 0.006, 0.050};
  std::string wall_material = "perspex";

  double amplitude_m = 0.002;
  double frequency_hz = 30.0;
  int cycles = 60;
  int record_cycles = 40;

  int count = 2000;
  double diameter_m = 0.002;
  double diameter_lo_m = 0, diameter_hi_m = 0;  // uniform range when hi > 0
  std::vector<double> diameter_list_m;          // particle k gets entry k mod size
  std::string particle_material = "steel";
  std::string fill = "random";
  std::uint64_t seed = 1;
  std::vector<ExplicitParticle> explicit_particles;
  double settle_energy_ratio = 1e-4;  // settled when E_kin per particle < ratio * m g d
  double settle_max_s = 5.0;

  std::map<std::string, Material> materials;
  ContactSpec pair, wall;
  Vec3 gravity_m_s2{0, 0, -9.81};

  // Multiplies every Young's modulus. The loader resolves 0 (automatic) to the scale at which
  // Hertz's overlap at the drive's design impact speed is overlap_target_over_d.
  double stiffness_scale = 0;
  double fill_stiffness_scale = 0;  // the settling bed's: automatic at a fall from the lid (one fill serves a whole (A, f) map)
  bool stiffness_automatic = true;
  double overlap_target_over_d = 0.03;
  double max_overlap_over_d = 0.05;  // beyond it the run stops
  double rayleigh_fraction = 0.2;
  double contact_time_fraction = 1.0 / 40.0;
  double step_scale = 1;      // multiplies the automatic step (the accuracy study's time-step knob)
  double dt_s = 0;            // 0: automatic
  double skin_over_d = 0.1;   // Verlet skin, in mean diameters
  double max_energy_residual = 0.05;  // the ledger's bound, checked at every energy sample: beyond it the run stops

  int frames_per_cycle = 8;
  int energy_samples_per_cycle = 64;
  bool analyze = false;             // analyse when the run ends
  std::vector<std::string> fields;  // fields asked for
  bool snapshot = false;  // what `run --render` draws
  bool movie = false;
  std::string color_by = "speed";

  const Material& material(const std::string& name) const { return materials.at(name); }
  double max_diameter_m() const;
  double mean_diameter_m() const;
  double min_diameter_m() const;
  bool driven() const { return amplitude_m > 0 && frequency_hz > 0; }
};

// Parse, apply "--set section.key=value" overrides, validate. Throws SceneError.
Scene load_scene_file(const std::string& path, const std::vector<std::string>& overrides = {});
Scene load_scene_text(const std::string& toml_text, const std::string& source_name,
                      const std::vector<std::string>& overrides = {});

// Markdown reference of every key (docs/scene.md is this text).
std::string scene_reference_markdown();

}  // namespace rheomap
