#pragma once
// fields.h5 (docs/design.md section 5): a run's coarse-grained fields on the (x, z) cells, time-
// averaged and by drive phase (over one cycle, and the packing fraction over the motion's period),
// and their profiles phi(z), ... averaged over x. The one place that reads and writes it.
#include <filesystem>
#include <map>
#include <string>
#include <vector>

namespace rheomap {

struct RunAnalysis;
struct AnalysisOptions;

struct FieldsFile {
  static constexpr const char* kFileName = "fields.h5";
  static std::filesystem::path in(const std::filesystem::path& run_dir) { return run_dir / kFileName; }

  int nx = 0, nz = 0, phase_bins = 0;
  double dx_m = 0, dz_m = 0, depth_m = 0, kernel_width_over_d = 0;
  // By field name (kFieldNames): nz x nx values (row k at height (k + 1/2) dz), bins x nz x nx, nz.
  std::map<std::string, std::vector<double>> time_averaged, phase_binned, profiles;
  // The packing fraction over the motion's period of period_cycles drive cycles: (period_cycles x
  // phase_bins) x nz x nx, cycle by cycle (a file without it: the one cycle's bins, period 1).
  int period_cycles = 1;
  std::vector<double> period_packing_fraction;

  // Throws h5::Error when the file is missing or not a fields file.
  static FieldsFile read(const std::filesystem::path& file);
  // Writes the analysis's fields (via a temporary file and a rename).
  static void write(const std::filesystem::path& file, const RunAnalysis& a, const AnalysisOptions& opt);
};

}  // namespace rheomap
