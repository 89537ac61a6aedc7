#pragma once
// Analysing a finished run in its folder: run.h5 in; fields.h5 and the analysis in summary.json out.
#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

#include "maps/analysis/run_analysis.hpp"
#include "maps/analysis/run_summary.hpp"

namespace rheomap {

// Bad input: an unknown field, no summary (the run did not finish), an unreadable run.h5.
struct AnalysisError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// Throws AnalysisError before writing anything when the input is bad. `fields`: the fields asked
// for (all are written; these are listed as asked for in the summary).
RunAnalysis analyse_run_folder(const std::filesystem::path& dir, const std::vector<std::string>& fields, RunSummary& summary);

}  // namespace rheomap
