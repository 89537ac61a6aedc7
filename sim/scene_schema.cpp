#include "sim/scene_schema.hpp"

#include <cstdio>
#include <cstdlib>
#include <sstream>

#include "sim/scene.hpp"

namespace rheomap {
namespace {
constexpr double inf = std::numeric_limits<double>::infinity();
using K = KeyKind;
}  // namespace

const std::vector<KeySpec>& scene_keys() {
  using C = ContainerSpec;
  using D = DriveSpec;
  using P = ParticleSpec;
  using N = NumericsSpec;
  using R = RecordingSpec;
  using Rc = RunControlSpec;
  using S = ContactSpecs;
  using Cs = ContactSpec;
  using H = HostSpec;
  static const std::vector<KeySpec> keys = {
      {"container.size_m", K::Vector3, "m", "", 0, inf, true, false,
       "Inner size of the closed box along x, y, z (gravity along -z).", key_field<&Scene::container, &C::size_m>},
      {"container.wall_material", K::String, "", "", 0, 0, false, false,
       "Material of all six walls (a built-in or a [materials.NAME] table).", key_field<&Scene::container, &C::wall_material>},
      {"drive.amplitude_m", K::Number, "m", "", 0, inf, false, false,
       "A in z_box(t) = A sin(2 pi f t), applied once the bed has settled; 0 = no drive.",
       key_field<&Scene::drive, &D::amplitude_m>},
      {"drive.frequency_hz", K::Number, "Hz", "", 0, inf, true, false,
       "f of the drive; also sets the run length (cycles / f) when A = 0.", key_field<&Scene::drive, &D::frequency_hz>},
      {"drive.cycles", K::Integer, "", "", 1, 1e7, false, false,
       "Drive cycles simulated after settling (an adaptive run's maximum, run_control).", key_field<&Scene::drive, &D::cycles>},
      {"drive.record_cycles", K::Integer, "", "", 0, 1e7, false, false,
       "The last cycles of the run, recorded as frames for the fields, the label and the pictures (<= cycles); an "
       "adaptive run drives this many more once it stops.",
       key_field<&Scene::drive, &D::record_cycles>},
      {"particles.count", K::Integer, "", "", 0, 1e8, false, false,
       "Number of spheres (random fill; an explicit fill has as many as it lists); 0 only for a host's empty box.",
       key_field<&Scene::particles, &P::count>},
      {"particles.diameter_m", K::Number, "m", "", 0, inf, true, false, "Diameter of every sphere (monodisperse).",
       key_field<&Scene::particles, &P::diameter_m>},
      {"particles.diameter_range_m", K::Pair, "m", "none", 0, inf, true, false,
       "[lo, hi]: diameters uniform in this range (polydisperse); replaces diameter_m."},
      {"particles.diameter_list_m", K::NumberList, "m", "none", 0, inf, true, false,
       "Diameters taken in turn (sphere k gets entry k mod length); replaces diameter_m."},
      {"particles.material", K::String, "", "", 0, 0, false, false, "Material of the spheres.",
       key_field<&Scene::particles, &P::material>},
      {"particles.fill",
       K::String,
       "",
       "",
       0,
       0,
       false,
       false,
       "\"random\": random non-overlapping insertion (a jittered loose lattice for fills too dense for it) then settling under "
       "gravity (cached); \"explicit\": the [[particles.explicit]] list, used as given.",
       key_field<&Scene::particles, &P::fill>,
       {"random", "explicit"}},
      {"particles.start_from", K::String, "", "", 0, 0, false, false,
       "A warm start: a run folder (or its run.h5, relative to the working directory) of the same spheres whose last "
       "recorded frame (at the drive's top dead centre) this run starts from, positions and velocities relative to the "
       "box, instead of settling; \"\": the settled bed.",
       key_field<&Scene::particles, &P::start_from>},
      {"particles.seed", K::Integer, "", "", 0, 9e15, false, false, "Seed of the random insertion.",
       key_field<&Scene::particles, &P::seed>},
      {"particles.settle_energy_ratio", K::Number, "", "", 0, 1, true, false,
       "Settling ends when the kinetic energy per sphere < this x m g d (and at least two fall times from the lid have passed).",
       key_field<&Scene::particles, &P::settle_energy_ratio>},
      {"particles.settle_max_s", K::Number, "s", "", 0, inf, true, false,
       "Longest settling time; a bed still moving then is used with a warning.", key_field<&Scene::particles, &P::settle_max_s>},
      {"particles.explicit[].position_m", K::Vector3, "m", "required", -inf, inf, false, false,
       "Centre in the container frame (inner corner at the origin)."},
      {"particles.explicit[].velocity_m_s", K::Vector3, "m/s", "[0, 0, 0]", -inf, inf, false, false, "Initial velocity."},
      {"particles.explicit[].angular_velocity_rad_s", K::Vector3, "rad/s", "[0, 0, 0]", -inf, inf, false, false,
       "Initial angular velocity."},
      {"particles.explicit[].diameter_m", K::Number, "m", "particles.diameter_m", 0, inf, true, false,
       "Diameter of this sphere."},
      {"materials.*.density_kg_m3", K::Number, "kg/m^3", "built-in", 0, inf, true, false,
       "Density. Built-ins: steel 7800, perspex 1190, glass 2500, aluminium 2700."},
      {"materials.*.youngs_modulus_pa", K::Number, "Pa", "built-in", 0, inf, true, false,
       "Young's modulus (before stiffness_scale). Built-ins: steel 2.0e11, perspex 3.3e9, glass 6.3e10, aluminium 7.0e10."},
      {"materials.*.poisson", K::Number, "", "built-in", -1, 0.5, true, true,
       "Poisson's ratio. Built-ins: steel 0.3, perspex 0.35, glass 0.23, aluminium 0.33."},
      {"contact.restitution", K::Number, "", "", 0, 1, true, false, "Normal coefficient of restitution, particle-particle.",
       key_field<&Scene::contact, &S::pair, &Cs::restitution>},
      {"contact.friction", K::Number, "", "", 0, inf, false, false,
       "Sliding (Coulomb) friction, particle-particle. 0 with rolling_friction 0 turns rotation off.",
       key_field<&Scene::contact, &S::pair, &Cs::friction>},
      {"contact.rolling_friction", K::Number, "", "", 0, inf, false, false,
       "Rolling friction (constant directional torque), particle-particle.",
       key_field<&Scene::contact, &S::pair, &Cs::rolling_friction>},
      // The wall's default is the pair's value, whatever the file says it is: read by the loader.
      {"contact.wall.restitution", K::Number, "", "contact.restitution", 0, 1, true, false, "Restitution, particle-wall."},
      {"contact.wall.friction", K::Number, "", "contact.friction", 0, inf, false, false, "Sliding friction, particle-wall."},
      {"contact.wall.rolling_friction", K::Number, "", "contact.rolling_friction", 0, inf, false, false,
       "Rolling friction, particle-wall."},
      {"host.mass_kg", K::Number, "kg", "", 0, inf, false, false,
       "A host structure carrying the box (sim/host.hpp): its mass, the box included, beyond the particles; the box then "
       "moves as M z'' = -k (z - y) - c (z' - y') + F(t) + (the particles' force on the walls). 0: no host, the box follows "
       "the prescribed drive (drive.amplitude_m). The excitation's frequency is drive.frequency_hz.",
       key_field<&Scene::host, &H::mass_kg>},
      {"host.natural_frequency_hz", K::Number, "Hz", "", 0, inf, false, false,
       "The empty host's natural frequency sqrt(k / M) / (2 pi), which sets its spring k (required with a host).",
       key_field<&Scene::host, &H::natural_frequency_hz>},
      {"host.damping_ratio", K::Number, "", "", 0, 1, false, true,
       "The empty host's viscous damping ratio c / (2 sqrt(k M)), its dashpot to ground.",
       key_field<&Scene::host, &H::damping_ratio>},
      {"host.excitation", K::String, "", "", 0, 0, false, false,
       "\"force\": F(t) = host.force_amplitude_N sin(2 pi f t) on the mass; \"base\": the ground under the spring and dashpot "
       "moves as y(t) = host.base_amplitude_m sin(2 pi f t).",
       key_field<&Scene::host, &H::excitation>, {"force", "base"}},
      {"host.force_amplitude_N", K::Number, "N", "", 0, inf, false, false, "F0 of a force excitation.",
       key_field<&Scene::host, &H::force_amplitude_N>},
      {"host.base_amplitude_m", K::Number, "m", "", 0, inf, false, false, "Y of a base excitation.",
       key_field<&Scene::host, &H::base_amplitude_m>},
      {"gravity.g_m_s2", K::Vector3, "m/s^2", "", -inf, inf, false, false, "Gravitational acceleration.",
       key_field<&Scene::gravity_m_s2>},
      {"numerics.stiffness_scale", K::Number, "", "0 (automatic)", 0, 1, false, false,
       "Multiplies every Young's modulus (reduced-stiffness practice; overlaps grow as scale^-2/5). "
       "0 chooses it: the scale at which Hertz's overlap of the softer pairing at the drive's design impact "
       "speed (2 A omega + sqrt(2 g L_z)) is overlap_target_over_d, at most 1; the bed settles at the scale "
       "for a fall from the lid; an overlap stop there runs again stiffer (stiffness_raise). The choice and its evidence: "
       "docs/validation.md.",
       key_field<&Scene::numerics, &N::stiffness_scale>},
      {"numerics.stiffness_raise", K::Number, "", "", 1, 1e6, false, false,
       "Multiplies the automatic scale (at most the real moduli; only with stiffness_scale = 0). A run whose automatic "
       "stiffness lets an overlap pass max_overlap_over_d runs again from the settled bed with this raised, and says so.",
       key_field<&Scene::numerics, &N::stiffness_raise>},
      {"numerics.max_stiffness_raise", K::Number, "", "", 1, 1e6, false, false,
       "The largest stiffness_raise such reruns may reach (1: a run stopped by an overlap fails at once).",
       key_field<&Scene::numerics, &N::max_stiffness_raise>},
      {"numerics.overlap_target_over_d", K::Number, "", "", 0, 1, true, false,
       "The automatic stiffness's target: Hertz's largest overlap, in diameters.",
       key_field<&Scene::numerics, &N::overlap_target_over_d>},
      {"numerics.max_overlap_over_d", K::Number, "", "", 0, 1, true, false,
       "The run stops (status failed, exit 3) when any overlap exceeds this many diameters: the contacts are too soft for the "
       "drive.",
       key_field<&Scene::numerics, &N::max_overlap_over_d>},
      {"numerics.rayleigh_fraction", K::Number, "", "", 0, 1, true, false,
       "Time step as a fraction of the Rayleigh time of the smallest sphere.",
       key_field<&Scene::numerics, &N::rayleigh_fraction>},
      {"numerics.contact_time_fraction", K::Number, "", "", 0, 1, true, false,
       "Time step at most this fraction x sqrt(smallest restitution) of the Hertz contact time at the largest impact speed the "
       "drive can make, 2 A omega + sqrt(2 g L_z) (1/40).",
       key_field<&Scene::numerics, &N::contact_time_fraction>},
      {"numerics.step_scale", K::Number, "", "", 0, 10, true, false,
       "Multiplies the automatic time step (both rules): the time-step knob of `rheomap accuracy`.",
       key_field<&Scene::numerics, &N::step_scale>},
      {"numerics.dt_s", K::Number, "s", "0 (automatic)", 0, inf, false, false,
       "Fixed time step; 0 chooses it from the two rules above.", key_field<&Scene::numerics, &N::dt_s>},
      {"numerics.max_energy_residual", K::Number, "", "", 0, 1, true, false,
       "The run stops (status failed, exit 3) when the energy ledger's residual exceeds this at any energy sample: the step or "
       "the stiffness no longer resolves the contacts.",
       key_field<&Scene::numerics, &N::max_energy_residual>},
      {"numerics.skin_over_d", K::Number, "", "", 0, 2, true, false, "Verlet skin of the neighbour list, in mean diameters.",
       key_field<&Scene::numerics, &N::skin_over_d>},
      {"run_control.mode",
       K::String,
       "",
       "",
       0,
       0,
       false,
       false,
       "\"adaptive\": a driven run stops once psi's 95 % half-width is within max(tolerance |psi|, psi_floor) over at "
       "least min_stationary_cycles stationary cycles, or once the bed rests on the floor (psi then a bound, < psi_floor), "
       "or at drive.cycles; then it records drive.record_cycles more. A host's run is judged on the host's amplitude "
       "instead (its 95 % half-width within tolerance x it). \"fixed\": drive.cycles, the last record_cycles recorded.",
       key_field<&Scene::run_control, &Rc::mode>,
       {"adaptive", "fixed"}},
      {"run_control.tolerance", K::Number, "", "", 0, 1, true, false,
       "Relative 95 % half-width on psi (a host's run: on the host's amplitude) at which an adaptive run stops.", key_field<&Scene::run_control, &Rc::tolerance>},
      {"run_control.psi_floor", K::Number, "", "", 0, 1, false, false,
       "Absolute half-width on psi that is always enough; a resting bed's psi is reported as below it.",
       key_field<&Scene::run_control, &Rc::psi_floor>},
      {"run_control.min_stationary_cycles", K::Integer, "", "", 4, 1e7, false, false,
       "Stationary cycles (after the MSER-5 warm-up cut) an adaptive run needs before it may stop converged.",
       key_field<&Scene::run_control, &Rc::min_stationary_cycles>},
      {"run_control.replicas", K::Integer, "", "", 1, 1000, false, false,
       "Independent beds of the point (insertion seeds particles.seed, +1, ...), pooled in replicas.json.",
       key_field<&Scene::run_control, &Rc::replicas>},
      {"run_control.replicate",
       K::String,
       "",
       "",
       0,
       0,
       false,
       false,
       "\"always\": every replica runs; \"multistable\": the others only where the first run's per-cycle series switches "
       "between two levels.",
       key_field<&Scene::run_control, &Rc::replicate>,
       {"always", "multistable"}},
      {"run_control.roll_check_cycles", K::Integer, "", "", 0, 1e6, false, false,
       "Cycles recorded in addition, once, where the run's analysis finds a mean flow of roll size over a floated or "
       "fluidised bed that its recording is too short to confirm or reject (output.analyze); 0: never.",
       key_field<&Scene::run_control, &Rc::roll_check_cycles>},
      {"output.frames_per_cycle", K::Integer, "", "", 1, 10000, false, false, "Particle frames written per recorded drive cycle.",
       key_field<&Scene::recording, &R::frames_per_cycle>},
      {request_keys::kAnalyze, K::Boolean, "", "false", 0, 0, false, false,
       "Analyse the run when it ends (as `rheomap analyze DIR`): fields.h5, damping, phase label.", Request{}},
      {request_keys::kFields, K::StringList, "", "[]", 0, 0, false, false,
       "Fields the analysis is asked for (all are written): packing_fraction, density, velocity_x, velocity_z, speed, "
       "temperature.",
       Request{}},
      {request_keys::kSnapshot, K::Boolean, "", "false", 0, 0, false, false,
       "With `rheomap run --render`: draw snapshot.png of the last frame.", Request{}},
      {request_keys::kMovie, K::Boolean, "", "false", 0, 0, false, false,
       "With `rheomap run --render`: draw movie.mp4 of the recorded frames.", Request{}},
      {request_keys::kColourBy,
       K::String,
       "",
       "\"speed\"",
       0,
       0,
       false,
       false,
       "What colours the spheres in pictures: speed, vz, height, spin or none.",
       Request{},
       {"speed", "vz", "height", "spin", "none"}},
      {"output.energy_samples_per_cycle", K::Integer, "", "", 1, 100000, false, false,
       "Energy-ledger and wall-force samples per drive cycle (whole driven run).",
       key_field<&Scene::recording, &R::energy_samples_per_cycle>},
  };
  return keys;
}

namespace {
std::string toml_float(double x) {
  char b[32];
  // The fewest digits that read back as the same double (array defaults are parsed from this text).
  for (int digits = 6; digits <= 17; ++digits)
    if (std::snprintf(b, sizeof b, "%.*g", digits, x); std::strtod(b, nullptr) == x) break;
  std::string t = b;
  if (t.find_first_of(".en") == std::string::npos) t += ".0";  // a float, as TOML writes it
  return t;
}

// A bound key's default: its member in a default Scene, as TOML.
struct DefaultText {
  Scene& defaults;
  std::string operator()(std::monostate) const { return ""; }
  std::string operator()(Request) const { return ""; }
  std::string operator()(double& (*f)(Scene&)) const { return toml_float(f(defaults)); }
  std::string operator()(int& (*f)(Scene&)) const { return std::to_string(f(defaults)); }
  std::string operator()(std::uint64_t& (*f)(Scene&)) const { return std::to_string(f(defaults)); }
  std::string operator()(std::string& (*f)(Scene&)) const {
    std::string q(1, '"');
    q.append(f(defaults)).push_back('"');
    return q;
  }
  std::string operator()(Vec3& (*f)(Scene&)) const {
    const Vec3 v = f(defaults);
    std::string t(1, '[');
    t.append(toml_float(v.x)).append(", ").append(toml_float(v.y)).append(", ").append(toml_float(v.z)).push_back(']');
    return t;
  }
};
}  // namespace

std::string default_text(const KeySpec& k) {
  if (!k.default_text.empty()) return k.default_text;
  static Scene defaults;  // every member at its initial value
  return std::visit(DefaultText{defaults}, k.bind);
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
    md << "| `" << k.path << "` | " << type << " | " << k.unit << " | " << default_text(k) << " | " << range_text(k) << " | "
       << k.doc << " |\n";
  }
  md << "\nCross-checks: `drive.record_cycles` <= `drive.cycles`; the spheres' volume must be "
        "below 0.6 of the box volume (random close packing is 0.64); every diameter smaller "
        "than each box dimension; explicit spheres inside the box; at most one of "
        "`diameter_range_m` and `diameter_list_m`, with lo <= hi.\n";
  return md.str();
}

}  // namespace rheomap
