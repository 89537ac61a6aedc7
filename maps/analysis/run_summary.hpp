#pragma once
// summary.json (docs/design.md section 5): the run's results, written when the run ends, and its
// analysis (damping, phase, order parameters), added by `rheomap analyze`. The one place that
// names its keys: every reader and writer goes through RunSummary.
#include <filesystem>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "maps/analysis/damping.hpp"
#include "maps/analysis/host_response.hpp"
#include "maps/analysis/phase.hpp"
#include "sim/run.hpp"
#include "sim/scene.hpp"

namespace rheomap {

struct RunAnalysis;
struct OrderParameters;

class RunSummary {
 public:
  static constexpr const char* kFileName = "summary.json";
  static std::filesystem::path in(const std::filesystem::path& run_dir) { return run_dir / kFileName; }

  // The run's part, from the scene it ran and what it measured.
  static RunSummary of_run(const Scene& s, const RunResult& r);
  // nullopt when the file is missing or not valid JSON (a summary being written counts as none).
  static std::optional<RunSummary> read(const std::filesystem::path& file);
  void write(const std::filesystem::path& file) const;  // atomically

  // Adds (or replaces) the analysis; `fields`: the fields asked for, listed as such.
  void add_analysis(const RunAnalysis& a, const std::vector<std::string>& fields);
  // Why the recording was lengthened: the mean flow the shorter one suspected, and its length
  // (run_control.lengthened_for).
  void add_lengthening(const OrderParameters& before, int recorded_cycles_before);
  // The CPU seconds (user + system, every thread) of the process that finished the run and its
  // analysis: a point's cost in core-seconds, whatever else shared the cores. A run resumed from a
  // checkpoint counts only its last process.
  void set_process_cpu_s(double s);
  // The overlap stops after which the run drove again stiffer (none: nothing written).
  void set_stiffness_raised_after(const std::vector<std::string>& stops);

  bool failed() const;  // the run stopped on an error
  std::string error() const;
  std::string status() const;  // "ok" or "failed"
  bool analysed() const;       // the analysis is there (written last: the point is done)
  std::optional<Phase> phase() const;
  bool lid_contact() const;                       // the bed strikes the lid (phase_classifier.hpp: strikes_lid)
  std::optional<double> psi() const;              // the specific damping capacity (none without a drive)
  std::optional<double> psi_half_width() const;   // its 95 % half-width (none: no interval)
  std::optional<double> psi_upper_bound() const;  // a resting bed's: psi < this
  std::string psi_reported() const;               // "< 0.005", "0.234 +- 0.005" (empty before the analysis)
  std::string stop_reason() const;                // run_control's: fixed, converged, solid, maximum
  int cycles_run() const;
  int judged_at_cycle() const;  // the cycles run control had when it stopped (0: it did not)
  // What the analysis judges psi (and the motion's period) on: those cycles for a converged stop,
  // else 0 (all of them); damping_measures' judged_cycles.
  int judged_cycles() const;
  // The order parameters that decided the label (summary.json's order_parameters), by name.
  static const std::vector<std::string>& order_parameter_names();
  std::optional<double> order_parameter(const std::string& name) const;
  // A host's steady response as the analysis measured it (none: no host, or analysed before it was
  // written: `rheomap analyze` writes it from run.h5).
  std::optional<MeasuredResponse> host_response() const;
  std::optional<double> loss_factor() const;
  std::optional<double> dissipated_per_cycle_J() const;
  MeanSpread dissipated_over_cycles() const;  // the analysis's mean, spread and cycles of the wall work
  std::optional<double> gamma() const, shaking_strength() const;
  std::optional<double> amplitude_m() const, frequency_hz() const;
  std::optional<double> energy_balance_residual() const, max_overlap_over_d() const;
  std::optional<double> wall_s() const, drive_wall_s() const, dt_s() const, total_mass_kg() const;
  std::optional<double> process_cpu_s() const;
  std::optional<double> steps() const;  // driven time steps
  // Where the driven run began: "settled bed", "explicit spheres", or a warm start's run.h5 path.
  std::string started_from() const;
  std::vector<std::string> warnings() const;
  std::optional<double> stiffness_scale() const;  // the scale the run used (automatic or set)
  std::vector<std::string> stiffness_raised_after() const;  // the overlap stops that raised it (none: empty)
  // The analysis's per-cycle series (damping.cycle_series), as add_analysis wrote it: none before
  // the analysis.
  std::optional<CycleSeries> cycle_series() const;
  // The analysed run's wall work per cycle switches between two levels: a point that may hold two
  // states (where replicate = "multistable" asks for its replicas).
  bool switches_level() const;

 private:
  std::optional<double> number(const char* key) const;
  nlohmann::json j_ = nlohmann::json::object();
};

}  // namespace rheomap
