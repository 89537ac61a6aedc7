#include <limits>
#include <type_traits>
#include "maps/analysis/run_summary.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "maps/analysis/json_file.hpp"
#include "maps/analysis/run_analysis.hpp"
#include "sim/drive.hpp"

namespace rheomap {
namespace {
using nlohmann::json;
json mean_spread(const MeanSpread& m) { return {{"mean", m.mean}, {"spread", m.spread}, {"cycles", m.cycles}}; }
json finite_or_null(double x) { return std::isfinite(x) ? json(x) : json(nullptr); }
json half_width_or_null(double hw) { return hw >= 0 ? json(hw) : json(nullptr); }  // -1: no interval
// j[key] as a T where j is an object holding a value of that type; else the fallback. A summary
// written by someone else may hold anything: a wrong type reads as missing, never throws.
template <class T>
T field(const json& j, const char* key, T fallback) {
  if (!j.is_object()) return fallback;
  const auto it = j.find(key);
  if (it == j.end()) return fallback;
  if constexpr (std::is_same_v<T, std::string>) {
    return it->is_string() ? it->template get<std::string>() : fallback;
  } else if constexpr (std::is_same_v<T, bool>) {
    return it->is_boolean() ? it->template get<bool>() : fallback;
  } else if constexpr (std::is_integral_v<T>) {
    if (it->is_number_integer() && it->template get<long long>() >= std::numeric_limits<T>::min() &&
        it->template get<long long>() <= std::numeric_limits<T>::max())
      return static_cast<T>(it->template get<long long>());
    return fallback;
  } else {
    return it->is_number() ? it->template get<T>() : fallback;
  }
}
// j[key] where it is an object, else an empty one.
const json& object_in(const json& j, const char* key) {
  static const json empty = json::object();
  if (!j.is_object()) return empty;
  const auto it = j.find(key);
  return it != j.end() && it->is_object() ? *it : empty;
}

// j[object][key] where it is a number.
std::optional<double> number_in(const json& j, const char* object, const std::string& key) {
  const auto it = j.find(object);
  if (it == j.end() || !it->is_object() || !it->contains(key) || !(*it)[key].is_number()) return std::nullopt;
  return (*it)[key].get<double>();
}

// The order parameters under their summary.json names, in the order the phase rules read them.
std::vector<std::pair<std::string, double>> named_order_parameters(const OrderParameters& o) {
  return {{"gamma", o.gamma},
          {"shaking_strength", o.shaking_strength},
          {"flight_fraction", o.flight_fraction},
          {"lid_contact_fraction", o.lid_contact_fraction},
          {"phi_max", o.phi_max},
          {"z_at_max_over_d", o.z_at_max_over_d},
          {"phi_floor", o.phi_floor},
          {"phi_lid", o.phi_lid},
          {"period_cycles", o.period_cycles},
          {"collective_motion", o.collective_motion},
          {"lid_impulse", o.lid_impulse},
          {"lid_power_share", o.lid_power_share},
          {"lid_temperature_ratio", o.lid_temperature_ratio},
          {"convection", o.convection},
          {"convection_noise", o.convection_noise},
          {"convection_persistence", o.convection_persistence},
          {"undulation_over_d", o.undulation_over_d},
          {"column_wave", o.column_wave}};
}

// Which stiffness the run is in, against what the accuracy study validated (docs/validation.md): the
// automatic scale (or stiffer) with overlaps up to kOverlapMargin x its target, or the real moduli.
// A scale set by hand below the automatic one, or overlaps beyond the margin, leave it: a warning.
constexpr double kOverlapMargin = 1.5;
struct StiffnessRegime {
  std::string name, warning;
  double overlap_warning_over_d = 0;
};
StiffnessRegime stiffness_regime(const Scene& s, const RunResult& r) {
  const NumericsSpec& n = s.numerics;
  StiffnessRegime g;
  char b[400];
  if (n.stiffness_scale >= 1) {
    g.name = "real moduli";
    g.overlap_warning_over_d = INFINITY;
    return g;
  }
  g.overlap_warning_over_d = kOverlapMargin * n.overlap_target_over_d;
  if (n.stiffness_automatic) {
    if (n.stiffness_raise > 1) {
      std::snprintf(b, sizeof b, "automatic x %.3g (numerics.stiffness_raise)", n.stiffness_raise);
      g.name = b;
    } else {
      g.name = "automatic";
    }
  } else if (n.stiffness_scale >= n.automatic_stiffness_scale) {
    g.name = "set by hand, at or above the automatic scale";
  } else {
    g.name = "set by hand, below the automatic scale";
    std::snprintf(b, sizeof b,
                  "numerics.stiffness_scale = %.3g is below the automatic %.3g: softer than the accuracy study validated, "
                  "results depend on the reduced stiffness (leave it automatic, 0)",
                  n.stiffness_scale, n.automatic_stiffness_scale);
    g.warning = b;
    return g;
  }
  if (r.max_overlap_over_d > g.overlap_warning_over_d) {
    std::snprintf(b, sizeof b,
                  "largest overlap %.2f %% of d, beyond %.2f %% (%.1f x the automatic stiffness's target "
                  "numerics.overlap_target_over_d): outside what the accuracy study validated (raise "
                  "numerics.stiffness_scale)",
                  100 * r.max_overlap_over_d, 100 * g.overlap_warning_over_d, kOverlapMargin);
    g.warning = b;
  }
  return g;
}
}  // namespace

RunSummary RunSummary::of_run(const Scene& s, const RunResult& r) {
  const double g = norm(s.gravity_m_s2);
  RunSummary out;
  json& j = out.j_;
  j["scene"] = s.source;
  j["version"] = kVersion;
  j["status"] = r.status;
  if (r.status != "ok") j["error"] = r.error;
  j["amplitude_m"] = s.drive.amplitude_m;
  j["frequency_hz"] = s.drive.frequency_hz;
  j["gamma"] = drive::gamma(s.drive.amplitude_m, s.drive.frequency_hz, g);
  j["shaking_strength"] = drive::shaking_strength(s.drive.amplitude_m, s.drive.frequency_hz, g, s.particles.mean_diameter_m());
  j["particles"] = r.particles;
  j["threads"] = r.threads;
  j["total_mass_kg"] = r.total_mass_kg;
  j["dt_s"] = r.time_step.dt_s;
  j["time_step"] = {{"rayleigh_time_s", r.time_step.rayleigh_s},
                    {"hertz_contact_time_s", r.time_step.hertz_contact_s},
                    {"design_impact_speed_m_s", r.time_step.impact_speed_m_s},
                    {"limited_by", r.time_step.limited_by}};
  j["stiffness"] = {{"scale", s.numerics.stiffness_scale},
                    {"automatic", s.numerics.stiffness_automatic},
                    {"raise", s.numerics.stiffness_raise},
                    {"fill_scale", s.numerics.fill_stiffness_scale},
                    {"overlap_target_over_d", s.numerics.overlap_target_over_d},
                    {"max_overlap_over_d", s.numerics.max_overlap_over_d}};
  j["steps"] = r.steps;
  j["frames"] = r.frames;
  j["neighbour_list_builds"] = r.neighbour_list_builds;
  j["wall_s"] = r.wall_s;
  j["drive_wall_s"] = r.drive_wall_s;
  j["particle_steps_per_s"] = r.particle_steps_per_s;
  j["energy_balance_residual"] = r.energy_balance_residual;
  j["max_overlap_over_d"] = r.max_overlap_over_d;
  j["max_running_residual"] = {{"value", r.max_running_residual}, {"t_s", r.max_running_residual_t_s}};
  j["hertz_overlap_over_d"] = r.hertz_overlap_over_d;
  j["hertz_overlap_real_over_d"] = r.hertz_overlap_real_over_d;
  j["overlap_by_contact"] = {{"pair_max_over_d", r.max_pair_overlap_over_d},
                             {"pair_hertz_over_d", r.hertz_pair_overlap_over_d},
                             {"wall_max_over_d", r.max_wall_overlap_over_d},
                             {"wall_hertz_over_d", r.hertz_wall_overlap_over_d}};
  j["max_impact_speed_m_s"] = {{"pair", r.totals.max_pair_impact_m_s}, {"wall", r.totals.max_wall_impact_m_s}};
  j["dissipated_per_cycle_J"] = r.dissipated_per_cycle_J;
  j["energy_J"] = {{"wall_work", r.totals.wall_work_J},
                   {"normal_damping", r.totals.normal_damping_J},
                   {"tangential_damping", r.totals.tangential_damping_J},
                   {"sliding", r.totals.sliding_J},
                   {"rolling", r.totals.rolling_J},
                   {"stiffening", r.totals.tangential_stiffening_J},
                   {"dissipated", r.totals.dissipated_J()},
                   {"stored_start", r.stored_start.total_J()},
                   {"stored_end", r.stored_end.total_J()},
                   {"kinetic_end", r.stored_end.kinetic_J},
                   {"rotational_end", r.stored_end.rotational_J},
                   {"gravitational_end", r.stored_end.gravitational_J},
                   {"elastic_end", r.stored_end.elastic_J}};
  if (s.host.present()) {
    const HostMotion& m = r.host_end;
    j["host"] = {{"mass_kg", s.host.mass_kg},
                 {"natural_frequency_hz", s.host.natural_frequency_hz},
                 {"damping_ratio", s.host.damping_ratio},
                 {"excitation", s.host.excitation},
                 {"force_amplitude_N", s.host.force_amplitude_N},
                 {"base_amplitude_m", s.host.base_amplitude_m},
                 {"design_amplitude_m", s.drive.amplitude_m},
                 {"energy_J", {{"drive_work", m.drive_work_J},
                               {"damping", m.damping_J},
                               {"work_on_host_by_particles", m.particle_work_J},
                               {"stored_start", r.host_stored_start_J},
                               {"stored_end", r.host_stored_end_J}}},
                 {"balance_residual", r.host_balance_residual}};
  }
  j["fill"] = {{"kind", s.particles.fill},
               {"from_cache", r.fill.from_cache},
               {"cache_file", r.fill.cache_file},
               {"settle_time_s", r.fill.settle_time_s},
               {"settled", r.fill.settled},
               {"insertion", r.fill.lattice_insertion ? "lattice" : "random"},
               {"final_energy_ratio", r.fill.final_energy_ratio}};
  j["active"] = r.active;
  std::vector<std::string> warnings;
  // Which state the driven run started from: the settled bed, or another run's (a warm start).
  if (r.warm_start.run_file.empty())
    j["start"] = {{"from", s.particles.fill == "explicit" ? "explicit spheres" : r.fill.weightless ? "random fill" : "settled bed"}};
  else
    j["start"] = {{"from", "run"},
                  {"run_file", r.warm_start.run_file},
                  {"amplitude_m", r.warm_start.amplitude_m},
                  {"frequency_hz", r.warm_start.frequency_hz},
                  {"frame_t_s", r.warm_start.frame_t_s},
                  {"cycles_run", r.warm_start.cycles_run}};
  if (!r.fill.settled) warnings.push_back("the bed had not settled at particles.settle_max_s");
  if (!r.fill.cache_set_aside.empty()) warnings.push_back(r.fill.cache_set_aside);
  if (!r.checkpoint_set_aside.empty()) warnings.push_back(r.checkpoint_set_aside);
  if (r.fill.weightless) warnings.push_back("no gravity: the spheres start where the random fill put them, at rest (nothing to settle under)");
  if (const double g = norm(s.gravity_m_s2); g > 0 && std::hypot(s.gravity_m_s2.x, s.gravity_m_s2.y) > 1e-9 * g)
    warnings.push_back("gravity is not along the drive (z): Gamma, S and the phase labels assume it is, so they do not describe this bed");
  const StiffnessRegime regime = stiffness_regime(s, r);
  j["stiffness"]["regime"] = regime.name;
  j["stiffness"]["automatic_scale"] = s.numerics.automatic_stiffness_scale;
  j["overlap_warning_over_d"] = finite_or_null(regime.overlap_warning_over_d);
  if (!regime.warning.empty()) warnings.push_back(regime.warning);
  j["run_control"] = {{"mode", s.run_control.mode},
                      {"tolerance", s.run_control.tolerance},
                      {"psi_floor", s.run_control.psi_floor},
                      {"min_stationary_cycles", s.run_control.min_stationary_cycles},
                      {"max_cycles", s.drive.cycles},
                      {"cycles_run", r.cycles.size()},
                      {"recorded_cycles", r.recorded_cycles},
                      {"roll_check_cycles", s.run_control.roll_check_cycles},
                      {"stop_reason", stop_reason_name(r.stop)},
                      {"judged_at_cycle", r.judged_at_cycle >= 0 ? json(r.judged_at_cycle) : json(nullptr)}};
  j["warnings"] = warnings;
  j["run_warnings"] = warnings;  // the run's own: an analysis run again replaces only its part
  return out;
}

std::optional<RunSummary> RunSummary::read(const std::filesystem::path& file) {
  auto j = read_json_file(file);
  if (!j || !j->is_object()) return std::nullopt;
  RunSummary s;
  s.j_ = std::move(*j);
  return s;
}

void RunSummary::write(const std::filesystem::path& file) const { write_json_atomically(file, j_); }

void RunSummary::add_lengthening(const OrderParameters& o, int recorded_cycles_before) {
  j_["run_control"]["lengthened_for"] = {{"reason", "rolls to confirm"},
                                         {"recorded_cycles", recorded_cycles_before},
                                         {"convection", o.convection},
                                         {"convection_noise", o.convection_noise},
                                         {"convection_persistence", o.convection_persistence}};
}

void RunSummary::set_process_cpu_s(double s) { j_["process_cpu_s"] = s; }

void RunSummary::set_stiffness_raised_after(const std::vector<std::string>& stops) {
  if (!stops.empty()) j_["stiffness"]["raised_after"] = stops;
}

void RunSummary::add_analysis(const RunAnalysis& a, const std::vector<std::string>& fields) {
  json& j = j_;
  const DampingMeasures& d = a.damping;
  j["dissipated_per_cycle_J"] = d.dissipated_per_cycle_J.mean;
  j["damping"] = {{"cycles_used", {d.first_cycle, d.last_cycle}},
                  {"dissipated_per_cycle_J", mean_spread(d.dissipated_per_cycle_J)},
                  {"channels_per_cycle_J", mean_spread(d.channels_per_cycle_J)},
                  {"channels_vs_wall_work", d.channels_vs_work},
                  {"reference_energy_J", d.reference_energy_J},
                  {"equivalent_viscous_damping_N_s_m", d.equivalent_viscous_damping_N_s_m},
                  {"steady_state", d.steady},
                  {"steady_state_test", d.steady_test},
                  {"period_doubled", d.period_two},
                  {"period_doubling_test", d.period_two_test}};
  if (d.psi) {
    j["specific_damping_capacity"] = *d.psi;
    j["loss_factor"] = *d.loss_factor;
    j["psi"] = {{"value", *d.psi},
                {"half_width_95", d.psi_half_width ? json(*d.psi_half_width) : json(nullptr)},
                {"upper_bound", d.resting ? json(d.psi_floor) : json(nullptr)},
                {"resting_bed", d.resting},
                {"judged_cycles", d.judged_cycles},
                {"recorded_cycles_value", d.recorded_psi ? json(*d.recorded_psi) : json(nullptr)},
                {"drift_after_stop", d.drift_after_stop},
                {"reported", psi_text(d)}};
  } else {
    j["specific_damping_capacity"] = nullptr;
    j["loss_factor"] = nullptr;
    j["damping"]["specific_damping_capacity_undefined"] =
        "no drive: E_ref = 1/2 M (A omega)^2 is 0, so psi = dE / E_ref is undefined";
  }
  const CycleSeries& cs = d.series;
  auto optional_number = [](const std::optional<double>& x) { return x ? json(*x) : json(nullptr); };
  j["damping"]["cycle_series"] = {
      {"cycles", cs.cycles},
      {"stationary_from_cycle", cs.stationary_from_cycle},
      {"stationary", cs.stationarity_judged ? json(cs.stationary) : json(nullptr)},
      {"period_cycles", cs.period_cycles},
      {"batches", cs.wall_work_J.batches},
      {"effective_samples", cs.wall_work_J.effective_samples},
      {"wall_work_mean_J", cs.wall_work_J.mean},
      {"wall_work_half_width_95_J", half_width_or_null(cs.wall_work_J.half_width)},
      {"psi", optional_number(cs.psi)},
      {"psi_half_width_95", optional_number(cs.psi_half_width)},
      {"two_levels", cs.levels.two_levels},
      {"levels_J", {cs.levels.low, cs.levels.high}},
      {"fraction_high", cs.levels.fraction_high}};
  if (const auto& h = a.host_response; h && h->cycles > 0) {  // no cycle fitted: no response, not X = 0
    j["host_response"] = {{"frequency_hz", h->frequency_hz},
                          {"amplitude_m", h->amplitude_m},
                          {"amplitude_half_width_95_m", half_width_or_null(h->amplitude_half_width_m)},
                          {"lag_rad", h->lag_rad},
                          {"lag_half_width_95_rad", half_width_or_null(h->lag_half_width_rad)},
                          {"fitted_cycles", h->cycles},
                          {"warm_up_cycles", h->warm_up_cycles},
                          {"stationary", h->stationary}};
  } else {
    j.erase("host_response");
  }
  j["apparent_mass_kg"] = finite_or_null(d.apparent_mass_kg.mean);
  j["phase_lag_rad"] = finite_or_null(d.phase_lag_rad.mean);
  j["damping"]["apparent_mass_kg"] = mean_spread(d.apparent_mass_kg);
  j["damping"]["phase_lag_rad"] = mean_spread(d.phase_lag_rad);
  const OrderParameters& o = a.order;
  j["phase"] = a.labelled() ? json(phase_name(a.phase)) : json();  // null: analysed, but no label applies
  if (!a.labelled()) j["phase_note"] = a.unlabelled_why;
  else j.erase("phase_note");
  j["lid_contact"] = strikes_lid(o);  // a bed thrown against the lid (a bouncing bed still)
  j["order_parameters"] = json::object();
  for (const auto& [name, value] : named_order_parameters(o)) j["order_parameters"][name] = value;
  if (!fields.empty()) j["fields"] = fields;
  // The run's warnings and this analysis's (a summary from before run_warnings: those not repeated).
  json warnings = j.contains("run_warnings") ? j["run_warnings"] : j.contains("warnings") ? j["warnings"] : json::array();
  if (!warnings.is_array()) warnings = json::array();
  for (const auto& w : d.warnings)
    if (std::find(warnings.begin(), warnings.end(), w) == warnings.end()) warnings.push_back(w);
  j["warnings"] = warnings;
  if (!j.contains("active")) j["active"] = json::array();
  if (std::find(j["active"].begin(), j["active"].end(), "analysis") == j["active"].end()) j["active"].push_back("analysis");
}

std::optional<double> RunSummary::number(const char* key) const {
  const auto it = j_.find(key);
  if (it == j_.end() || !it->is_number()) return std::nullopt;
  return it->get<double>();
}

bool RunSummary::failed() const { return status() == "failed"; }
std::string RunSummary::status() const { return field<std::string>(j_, "status", ""); }
std::string RunSummary::error() const { return field<std::string>(j_, "error", "failed"); }
bool RunSummary::analysed() const { return j_.contains("phase"); }
std::optional<Phase> RunSummary::phase() const {
  const auto it = j_.find("phase");
  if (it == j_.end() || !it->is_string()) return std::nullopt;
  return phase_from_name(it->get<std::string>());
}
std::optional<double> RunSummary::psi() const { return number("specific_damping_capacity"); }
const std::vector<std::string>& RunSummary::order_parameter_names() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> n;
    for (const auto& [name, value] : named_order_parameters(OrderParameters{})) n.push_back(name);
    return n;
  }();
  return names;
}
std::optional<double> RunSummary::order_parameter(const std::string& name) const {
  return number_in(j_, "order_parameters", name);
}
bool RunSummary::lid_contact() const { return field(j_, "lid_contact", false); }
std::optional<double> RunSummary::psi_half_width() const { return number_in(j_, "psi", "half_width_95"); }
std::string RunSummary::psi_reported() const { return field<std::string>(object_in(j_, "psi"), "reported", ""); }
std::optional<double> RunSummary::psi_upper_bound() const { return number_in(j_, "psi", "upper_bound"); }
std::string RunSummary::stop_reason() const { return field<std::string>(object_in(j_, "run_control"), "stop_reason", ""); }
int RunSummary::cycles_run() const { return field(object_in(j_, "run_control"), "cycles_run", 0); }
int RunSummary::judged_at_cycle() const { return field(object_in(j_, "run_control"), "judged_at_cycle", 0); }
std::optional<MeasuredResponse> RunSummary::host_response() const {
  const json& h = object_in(j_, "host_response");
  const double nan = std::numeric_limits<double>::quiet_NaN();
  MeasuredResponse m;
  m.frequency_hz = field(h, "frequency_hz", nan), m.amplitude_m = field(h, "amplitude_m", nan);
  m.lag_rad = field(h, "lag_rad", nan);
  if (!std::isfinite(m.frequency_hz) || !std::isfinite(m.amplitude_m) || !std::isfinite(m.lag_rad)) return std::nullopt;
  m.amplitude_half_width_m = field(h, "amplitude_half_width_95_m", -1.0);
  m.lag_half_width_rad = field(h, "lag_half_width_95_rad", -1.0);
  m.cycles = field(h, "fitted_cycles", 0), m.warm_up_cycles = field(h, "warm_up_cycles", 0);
  m.stationary = field(h, "stationary", false);
  return m;
}

int RunSummary::judged_cycles() const { return stop_reason() == stop_reason_name(StopReason::Converged) ? judged_at_cycle() : 0; }
std::optional<double> RunSummary::loss_factor() const { return number("loss_factor"); }
std::optional<double> RunSummary::dissipated_per_cycle_J() const { return number("dissipated_per_cycle_J"); }
MeanSpread RunSummary::dissipated_over_cycles() const {
  MeanSpread m;
  const json& de = object_in(object_in(j_, "damping"), "dissipated_per_cycle_J");
  m.mean = field(de, "mean", 0.0), m.spread = field(de, "spread", 0.0), m.cycles = field(de, "cycles", 1);
  return m;
}
std::optional<double> RunSummary::gamma() const { return number("gamma"); }
std::optional<double> RunSummary::shaking_strength() const { return number("shaking_strength"); }
std::optional<double> RunSummary::amplitude_m() const { return number("amplitude_m"); }
std::optional<double> RunSummary::frequency_hz() const { return number("frequency_hz"); }
std::optional<double> RunSummary::energy_balance_residual() const { return number("energy_balance_residual"); }
std::optional<double> RunSummary::max_overlap_over_d() const { return number("max_overlap_over_d"); }
std::optional<double> RunSummary::wall_s() const { return number("wall_s"); }
std::optional<double> RunSummary::process_cpu_s() const { return number("process_cpu_s"); }
std::optional<double> RunSummary::steps() const { return number("steps"); }
std::string RunSummary::started_from() const {
  const json& st = object_in(j_, "start");  // none: a summary from before warm starts
  if (field<std::string>(st, "from", "") == "run") return field<std::string>(st, "run_file", "");
  return field<std::string>(st, "from", "settled bed");
}
std::optional<double> RunSummary::drive_wall_s() const { return number("drive_wall_s"); }
std::optional<double> RunSummary::dt_s() const { return number("dt_s"); }
std::optional<double> RunSummary::total_mass_kg() const { return number("total_mass_kg"); }
std::optional<double> RunSummary::stiffness_scale() const { return number_in(j_, "stiffness", "scale"); }
std::vector<std::string> RunSummary::stiffness_raised_after() const {
  std::vector<std::string> stops;
  const auto st = j_.find("stiffness");
  if (st == j_.end() || !st->is_object()) return stops;
  const auto r = st->find("raised_after");
  if (r == st->end() || !r->is_array()) return stops;
  for (const auto& s : *r)
    if (s.is_string()) stops.push_back(s.get<std::string>());
  return stops;
}

std::optional<CycleSeries> RunSummary::cycle_series() const {
  const json& damping = object_in(j_, "damping");
  if (!damping.contains("cycle_series") || !damping["cycle_series"].is_object()) return std::nullopt;
  const json& c = damping["cycle_series"];
  auto number = [&](const char* key) -> std::optional<double> {
    if (!c.contains(key) || !c[key].is_number()) return std::nullopt;
    return c[key].get<double>();
  };
  CycleSeries s;
  s.cycles = field(c, "cycles", 0);
  s.stationary_from_cycle = field(c, "stationary_from_cycle", 0);
  s.period_cycles = field(c, "period_cycles", 1);
  s.stationarity_judged = c.contains("stationary") && c["stationary"].is_boolean();
  s.stationary = field(c, "stationary", false);
  s.wall_work_J.batches = field(c, "batches", 0);
  s.wall_work_J.effective_samples = number("effective_samples").value_or(0.0);
  s.wall_work_J.mean = number("wall_work_mean_J").value_or(0.0);
  s.wall_work_J.half_width = number("wall_work_half_width_95_J").value_or(-1.0);
  s.psi = number("psi");
  s.psi_half_width = number("psi_half_width_95");
  s.levels.two_levels = field(c, "two_levels", false);
  if (c.contains("levels_J") && c["levels_J"].is_array() && c["levels_J"].size() == 2 && c["levels_J"][0].is_number() &&
      c["levels_J"][1].is_number())
    s.levels.low = c["levels_J"][0].get<double>(), s.levels.high = c["levels_J"][1].get<double>();
  s.levels.fraction_high = number("fraction_high").value_or(0.0);
  return s;
}

bool RunSummary::switches_level() const {
  const auto series = cycle_series();
  return analysed() && series && series->levels.two_levels;
}

std::vector<std::string> RunSummary::warnings() const {
  std::vector<std::string> w;
  if (const auto it = j_.find("warnings"); it != j_.end() && it->is_array())
    for (const auto& x : *it)
      if (x.is_string()) w.push_back(x.get<std::string>());
  return w;
}

}  // namespace rheomap
