#pragma once
// A scene: everything one run needs, in SI units, validated, in the parts each layer reads.
// Loaded from TOML (scene_loader.cpp) with the keys of scene_schema.cpp, which also gives every
// key's default (the initial values below are those defaults).
#include <cstdint>
#include <map>
#include <stdexcept>
#include <string>
#include <variant>
#include <vector>

#include "sim/host.hpp"
#include "sim/material.hpp"
#include "sim/vec3.hpp"

namespace rheomap {

// Bad input: the message names the file, the key and the problem.
struct SceneError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

struct ContainerSpec {
  Vec3 size_m{0.100, 0.006, 0.050};
  std::string wall_material = "perspex";
};

// z_box(t) = A sin(2 pi f t) once the bed has settled.
struct DriveSpec {
  double amplitude_m = 0.002;
  double frequency_hz = 30.0;
  int cycles = 60;
  int record_cycles = 40;

  bool driven() const { return amplitude_m > 0 && frequency_hz > 0; }
};

struct ExplicitParticle {
  Vec3 position_m;  // container frame
  Vec3 velocity_m_s;
  Vec3 angular_velocity_rad_s;
  double diameter_m = 0;
};

struct ParticleSpec {
  int count = 2000;
  double diameter_m = 0.002;
  double diameter_lo_m = 0, diameter_hi_m = 0;  // uniform range when hi > 0
  std::vector<double> diameter_list_m;          // particle k gets entry k mod size
  std::string material = "steel";
  std::string fill = "random";
  std::uint64_t seed = 1;
  // A warm start: a run folder (or its run.h5) whose last recorded frame, at the drive's top dead
  // centre, this run starts from instead of the settled bed (sim/warm_start.hpp). Empty: none.
  std::string start_from;
  std::vector<ExplicitParticle> explicit_particles;
  double settle_energy_ratio = 1e-4;  // settled when E_kin per particle < ratio * m g d
  double settle_max_s = 5.0;

  double max_diameter_m() const;
  double mean_diameter_m() const;
  double min_diameter_m() const;
};

struct ContactSpec {
  double restitution = 0.92;
  double friction = 0.3;
  double rolling_friction = 0.01;
};

struct ContactSpecs {
  ContactSpec pair, wall;
};

struct NumericsSpec {
  // Multiplies every Young's modulus. The loader resolves 0 (automatic) to the scale at which
  // Hertz's overlap at the drive's design impact speed is overlap_target_over_d.
  double stiffness_scale = 0;
  double fill_stiffness_scale = 0;  // the settling bed's: automatic at a fall from the lid (one fill serves a whole (A, f) map)
  bool stiffness_automatic = true;
  double automatic_stiffness_scale = 0;  // what automatic would choose (also where the scale is set by hand)
  double stiffness_raise = 1;       // multiplies the automatic scale: raised by a rerun after an overlap stop
  double max_stiffness_raise = 20;  // the largest stiffness_raise such reruns reach (each costs a run, at a smaller step)
  double overlap_target_over_d = 0.03;
  double max_overlap_over_d = 0.05;  // beyond it the run stops
  double rayleigh_fraction = 0.2;
  double contact_time_fraction = 1.0 / 40.0;
  double step_scale = 1;              // multiplies the automatic step (the accuracy study's time-step knob)
  double dt_s = 0;                    // 0: automatic
  double skin_over_d = 0.1;           // Verlet skin, in mean diameters
  double max_energy_residual = 0.05;  // the ledger's bound, checked at every energy sample: beyond it the run stops
};

// How long a driven run lasts and how many beds a point gets (docs/design.md section 4, run
// control): "adaptive" stops once psi is known to max(tolerance |psi|, psi_floor) or the bed rests
// on the floor (a host's run: once the host's amplitude is known to tolerance); "fixed" runs
// drive.cycles, which is the adaptive run's maximum too.
struct RunControlSpec {
  std::string mode = "adaptive";
  double tolerance = 0.03;           // relative, on psi's 95 % half-width
  double psi_floor = 0.005;          // absolute: below it no ranking of damper settings turns
  int min_stationary_cycles = 20;    // before the interval is believed
  int replicas = 1;                  // independent beds of the point (insertion seeds seed, seed + 1, ...)
  std::string replicate = "always";  // or "multistable": the others only where the first switches level
  int roll_check_cycles = 24;        // recorded in addition where the analysis suspects rolls

  bool adaptive() const { return mode == "adaptive"; }
};

struct RecordingSpec {
  int frames_per_cycle = 8;
  int energy_samples_per_cycle = 64;
};

// What a scene asks of the layers above the simulation (the analysis, the pictures), by key, as the
// schema types it; each layer reads its own (maps/analysis/analysis_request.hpp, ...).
using RequestValue = std::variant<bool, std::string, std::vector<std::string>>;

struct Scene {
  std::string source = "<scene>";  // where it came from, for messages
  std::string text;                // the effective TOML (overrides applied)
  // The file's own text and the overrides, as given: what reloads the scene to the last bit
  // (the effective TOML is written with fewer digits than a double holds).
  std::string file_text;
  std::vector<std::string> overrides;

  ContainerSpec container;
  DriveSpec drive;  // with a host: the excitation's frequency; amplitude_m its design amplitude (see host)
  HostSpec host;
  ParticleSpec particles;
  std::map<std::string, Material> materials;
  ContactSpecs contact;
  Vec3 gravity_m_s2{0, 0, -9.81};
  NumericsSpec numerics;
  RecordingSpec recording;
  RunControlSpec run_control;
  std::map<std::string, RequestValue> requests;

  const Material& material(const std::string& name) const { return materials.at(name); }
  template <class T>
  const T& request(const std::string& key) const {
    return std::get<T>(requests.at(key));
  }
};

// Parse, apply "--set section.key=value" overrides, validate. Throws SceneError.
Scene load_scene_file(const std::string& path, const std::vector<std::string>& overrides = {});
Scene load_scene_text(const std::string& toml_text, const std::string& source_name,
                      const std::vector<std::string>& overrides = {});

// Markdown reference of every key (docs/scene.md is this text).
std::string scene_reference_markdown();

}  // namespace rheomap
