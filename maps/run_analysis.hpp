#pragma once
// One run's analysis: coarse-grained fields (time-averaged and by drive phase), damping measures,
// order parameters and the phase label.
#include <string>
#include <vector>

#include "cg_fields.hpp"
#include "damping.hpp"
#include "phase_classifier.hpp"
#include "run_reader.hpp"

namespace rheomap {

struct AnalysisOptions {
  double kernel_width_over_d = 0.5;
  double cell_over_d = 0.5;
  int phase_bins = 8;
};

struct RunAnalysis {
  DampingMeasures damping;
  cg::Fields time_averaged;
  std::vector<cg::Fields> phase_binned;  // bin b covers drive phase [2 pi b / B, 2 pi (b+1) / B)
  OrderParameters order;
  std::string phase;
};

extern const std::vector<std::string> kFieldNames;  // what fields.h5 holds and --fields may name

RunAnalysis analyse_run(const RunReader& run, const AnalysisOptions& opt);
void write_fields_h5(const std::string& path, const RunAnalysis& a, const AnalysisOptions& opt);
const std::vector<double>& field_by_name(const cg::Fields& f, const std::string& name);  // speed is derived

}  // namespace rheomap
