#include "scene_schema.hpp"

#include <sstream>

#include "scene.hpp"

namespace rheomap {
namespace {
constexpr double inf = std::numeric_limits<double>::infinity();
using K = KeyKind;
}  // namespace

const std::vector<KeySpec>& scene_keys() {
  static const std::vector<KeySpec> keys = {
      {"container.size_m", K::Vector3, "m", "[0.100, 0.006, 0.050]", 0, inf, true, false,
       "Inner size of the closed box along x, y, z (gravity along -z)."},
      {"container.wall_material", K::String, "", "\"perspex\"", 0, 0, false, false,
       "Material of all six walls (a built-in or a [materials.NAME] table)."},
      {"drive.amplitude_m", K::Number, "m", "0.002", 0, inf, false, false,
       "A in z_box(t) = A sin(2 pi f t), applied once the bed has settled; 0 = no drive."},
      {"drive.frequency_hz", K::Number, "Hz", "30.0", 0, inf, true, false,
       "f of the drive; also sets the run length (cycles / f) when A = 0."},
      {"drive.cycles", K::Integer, "", "60", 1, 1e7, false, false,
       "Drive cycles simulated after settling."},
      {"drive.record_cycles", K::Integer, "", "40", 0, 1e7, false, false,
       "The last cycles recorded as frames and analysed (<= cycles)."},
      {"particles.count", K::Integer, "", "2000", 1, 1e8, false, false,
       "Number of spheres (random fill; an explicit fill has as many as it lists)."},
      {"particles.diameter_m", K::Number, "m", "0.002", 0, inf, true, false,
       "Diameter of every sphere (monodisperse)."},
      {"particles.diameter_range_m", K::Pair, "m", "none", 0, inf, true, false,
       "[lo, hi]: diameters uniform in this range (polydisperse); replaces diameter_m."},
      {"particles.diameter_list_m", K::NumberList, "m", "none", 0, inf, true, false,
       "Diameters taken in turn (sphere k gets entry k mod length); replaces diameter_m."},
      {"particles.material", K::String, "", "\"steel\"", 0, 0, false, false,
       "Material of the spheres."},
      {"particles.fill", K::String, "", "\"random\"", 0, 0, false, false,
       "\"random\": random non-overlapping insertion (a jittered loose lattice for fills too dense for it) then settling under gravity (cached); "
       "\"explicit\": the [[particles.explicit]] list, used as given."},
      {"particles.seed", K::Integer, "", "1", 0, 9e15, false, false,
       "Seed of the random insertion."},
      {"particles.settle_energy_ratio", K::Number, "", "1e-4", 0, 1, true, false,
       "Settling ends when the kinetic energy per sphere < this x m g d (and at least two "
       "fall times from the lid have passed)."},
      {"particles.settle_max_s", K::Number, "s", "5.0", 0, inf, true, false,
       "Longest settling time; a bed still moving then is used with a warning."},
      {"particles.explicit[].position_m", K::Vector3, "m", "required", -inf, inf, false, false,
       "Centre in the container frame (inner corner at the origin)."},
      {"particles.explicit[].velocity_m_s", K::Vector3, "m/s", "[0, 0, 0]", -inf, inf, false,
       false, "Initial velocity."},
      {"particles.explicit[].angular_velocity_rad_s", K::Vector3, "rad/s", "[0, 0, 0]", -inf,
       inf, false, false, "Initial angular velocity."},
      {"particles.explicit[].diameter_m", K::Number, "m", "particles.diameter_m", 0, inf, true,
       false, "Diameter of this sphere."},
      {"materials.*.density_kg_m3", K::Number, "kg/m^3", "built-in", 0, inf, true, false,
       "Density. Built-ins: steel 7800, perspex 1190, glass 2500, aluminium 2700."},
      {"materials.*.youngs_modulus_pa", K::Number, "Pa", "built-in", 0, inf, true, false,
       "Young's modulus (before stiffness_scale). Built-ins: steel 2.0e11, perspex 3.3e9, "
       "glass 6.3e10, aluminium 7.0e10."},
      {"materials.*.poisson", K::Number, "", "built-in", -1, 0.5, true, true,
       "Poisson's ratio. Built-ins: steel 0.3, perspex 0.35, glass 0.23, aluminium 0.33."},
      {"contact.restitution", K::Number, "", "0.92", 0, 1, true, false,
       "Normal coefficient of restitution, particle-particle."},
      {"contact.friction", K::Number, "", "0.3", 0, inf, false, false,
       "Sliding (Coulomb) friction, particle-particle. 0 with rolling_friction 0 turns "
       "rotation off."},
      {"contact.rolling_friction", K::Number, "", "0.01", 0, inf, false, false,
       "Rolling friction (constant directional torque), particle-particle."},
      {"contact.wall.restitution", K::Number, "", "contact.restitution", 0, 1, true, false,
       "Restitution, particle-wall."},
      {"contact.wall.friction", K::Number, "", "contact.friction", 0, inf, false, false,
       "Sliding friction, particle-wall."},
      {"contact.wall.rolling_friction", K::Number, "", "contact.rolling_friction", 0, inf,
       false, false, "Rolling friction, particle-wall."},
      {"gravity.g_m_s2", K::Vector3, "m/s^2", "[0.0, 0.0, -9.81]", -inf, inf, false, false,
       "Gravitational acceleration."},
      {"numerics.stiffness_scale", K::Number, "", "0 (automatic)", 0, 1, false, false,
       "Multiplies every Young's modulus (reduced-stiffness practice; overlaps grow as scale^-2/5). "
       "0 chooses it: the scale at which Hertz's overlap of the softer pairing at the drive's design impact "
       "speed (2 A omega + sqrt(2 g L_z)) is overlap_target_over_d, at most 1; the bed settles at the scale "
       "for a fall from the lid. The choice and its evidence: README, Accuracy."},
      {"numerics.overlap_target_over_d", K::Number, "", "0.03", 0, 1, true, false,
       "The automatic stiffness's target: Hertz's largest overlap, in diameters."},
      {"numerics.max_overlap_over_d", K::Number, "", "0.05", 0, 1, true, false,
       "The run stops (status failed, exit 3) when any overlap exceeds this many diameters: the "
       "contacts are too soft for the drive."},
      {"numerics.rayleigh_fraction", K::Number, "", "0.2", 0, 1, true, false,
       "Time step as a fraction of the Rayleigh time of the smallest sphere."},
      {"numerics.contact_time_fraction", K::Number, "", "0.025", 0, 1, true, false,
       "Time step at most this fraction x sqrt(smallest restitution) of the Hertz contact time "
       "at the largest impact speed the drive can make, 2 A omega + sqrt(2 g L_z) (1/40)."},
      {"numerics.step_scale", K::Number, "", "1", 0, 10, true, false,
       "Multiplies the automatic time step (both rules): the time-step knob of `rheomap accuracy`."},
      {"numerics.dt_s", K::Number, "s", "0 (automatic)", 0, inf, false, false,
       "Fixed time step; 0 chooses it from the two rules above."},
      {"numerics.max_energy_residual", K::Number, "", "0.05", 0, 1, true, false,
       "The run stops (status failed, exit 3) when the energy ledger's residual exceeds this at any energy sample: "
       "the step or the stiffness no longer resolves the contacts."},
      {"numerics.skin_over_d", K::Number, "", "0.1", 0, 2, true, false,
       "Verlet skin of the neighbour list, in mean diameters."},
      {"output.frames_per_cycle", K::Integer, "", "8", 1, 10000, false, false,
       "Particle frames written per recorded drive cycle."},
      {"output.analyze", K::Boolean, "", "false", 0, 0, false, false,
       "Analyse the run when it ends (as `rheomap analyze DIR`): fields.h5, damping, phase label."},
      {"output.fields", K::StringList, "", "[] (all are written)", 0, 0, false, false,
       "Fields the analysis is asked for: packing_fraction, density, velocity_x, velocity_z, speed, temperature."},
      {"output.snapshot", K::Boolean, "", "false", 0, 0, false, false,
       "With `rheomap run --render`: draw snapshot.png of the last frame."},
      {"output.movie", K::Boolean, "", "false", 0, 0, false, false,
       "With `rheomap run --render`: draw movie.mp4 of the recorded frames."},
      {"output.color_by", K::String, "", "\"speed\"", 0, 0, false, false,
       "What colours the spheres in pictures: speed, vz, height, spin or none."},
      {"output.energy_samples_per_cycle", K::Integer, "", "64", 1, 100000, false, false,
       "Energy-ledger and wall-force samples per drive cycle (whole driven run)."},
  };
  return keys;
}

const KeySpec* find_key_spec(const std::string& path) {
  for (const auto& k : scene_keys())
    if (k.path == path) return &k;
  return nullptr;
}

std::string range_text(const KeySpec& k) {
  if (k.kind == KeyKind::String || k.kind == KeyKind::Boolean || k.kind == KeyKind::StringList) return "";
  std::ostringstream s;
  const bool has_lo = k.lo > -inf, has_hi = k.hi < inf;
  if (has_lo && has_hi)
    s << (k.lo_open ? "(" : "[") << k.lo << ", " << k.hi << (k.hi_open ? ")" : "]");
  else if (has_lo)
    s << (k.lo_open ? "> " : ">= ") << k.lo;
  else if (has_hi)
    s << (k.hi_open ? "< " : "<= ") << k.hi;
  else
    s << "any";
  return s.str();
}

std::string scene_reference_markdown() {
  std::ostringstream md;
  md << "# Scene reference\n\n"
        "A scene is a TOML file. Every key is optional except where the default says "
        "`required`; units are SI. Any key can be overridden on the command line with "
        "`--set section.key=value` (the value is TOML: `--set drive.amplitude_m=0.003`, "
        "`--set particles.material=\\\"glass\\\"` or simply `--set particles.material=glass`).\n\n"
        "Unknown keys, wrong types and values outside the range are errors (exit code 2) "
        "that name the file and the key; nothing is written.\n\n"
        "This page is generated by `rheomap scene-keys`; a test keeps it in step.\n\n"
        "| key | type | unit | default | valid | meaning |\n|---|---|---|---|---|---|\n";
  for (const auto& k : scene_keys()) {
    const char* type = "";
    switch (k.kind) {
      case KeyKind::Number: type = "number"; break;
      case KeyKind::Integer: type = "integer"; break;
      case KeyKind::Boolean: type = "boolean"; break;
      case KeyKind::String: type = "string"; break;
      case KeyKind::Vector3: type = "[x, y, z]"; break;
      case KeyKind::Pair: type = "[lo, hi]"; break;
      case KeyKind::NumberList: type = "list of numbers"; break;
      case KeyKind::StringList: type = "list of strings"; break;
    }
    md << "| `" << k.path << "` | " << type << " | " << k.unit << " | " << k.default_text
       << " | " << range_text(k) << " | " << k.doc << " |\n";
  }
  md << "\nCross-checks: `drive.record_cycles` <= `drive.cycles`; the spheres' volume must be "
        "below 0.6 of the box volume (random close packing is 0.64); every diameter smaller "
        "than each box dimension; explicit spheres inside the box; at most one of "
        "`diameter_range_m` and `diameter_list_m`, with lo <= hi.\n";
  return md.str();
}

}  // namespace rheomap
