#pragma once
// One run's analysis: coarse-grained fields (time-averaged and by drive phase), damping measures,
// order parameters and the phase label.
#include <optional>
#include <string>
#include <vector>

#include "maps/analysis/cg_fields.hpp"
#include "maps/analysis/damping.hpp"
#include "maps/analysis/host_response.hpp"
#include "maps/analysis/phase.hpp"
#include "maps/analysis/phase_classifier.hpp"
#include "sim/run_reader.hpp"

namespace rheomap {

struct AnalysisOptions {
  double kernel_width_over_d = 0.5;
  double cell_over_d = 0.5;
  int phase_bins = 8;
  int judged_cycles = 0;  // a converged stop's cycles (damping_measures): psi is judged on them
};

struct RunAnalysis {
  DampingMeasures damping;
  cg::Fields time_averaged;
  // Bin b covers drive phase [2 pi (b - s) / B, 2 pi (b + 1 - s) / B), s = half a frame spacing in
  // bins (B / (2 fpc)), so that no recorded frame sits on an edge.
  std::vector<cg::Fields> phase_binned;
  // The same bins over the motion's whole period (order.period_cycles cycles, period x B bins, cycle
  // by cycle): a bed that lands every second cycle is seen landing.
  std::vector<cg::Fields> period_binned;
  OrderParameters order;
  // A host's steady response over the cycles judged (the one its run control stopped on).
  std::optional<MeasuredResponse> host_response;
  Phase phase = Phase::solid;
  // The phase rules read a bed under gravity along the drive; one without (weightless, or gravity
  // along another axis) gets no label, and this says why.
  std::string unlabelled_why;
  bool labelled() const { return unlabelled_why.empty(); }
};

extern const std::vector<std::string> kFieldNames;

// The drive-phase bin of a frame at this phase (see RunAnalysis::phase_binned).
int phase_bin(double phase_rad, int bins, int frames_per_cycle);  // what fields.h5 holds and --fields may name

RunAnalysis analyse_run(const RunReader& run, const AnalysisOptions& opt);
const std::vector<double>& field_by_name(const cg::Fields& f, const std::string& name);  // speed is derived

}  // namespace rheomap
