#include "maps/analysis/analyse_folder.hpp"

#include <algorithm>

#include "maps/analysis/fields_file.hpp"
#include "sim/h5.hpp"
#include "sim/run_control.hpp"
#include "sim/run_file.hpp"

namespace rheomap {

RunAnalysis analyse_run_folder(const std::filesystem::path& dir, const std::vector<std::string>& fields, RunSummary& summary) {
  for (const auto& f : fields)
    if (std::find(kFieldNames.begin(), kFieldNames.end(), f) == kFieldNames.end()) {
      std::string known;
      for (const auto& k : kFieldNames) known += (known.empty() ? "" : ", ") + k;
      throw AnalysisError("--fields: unknown field \"" + f + "\" (known: " + known + ")");
    }
  const auto path = RunSummary::in(dir);
  if (!std::filesystem::exists(path)) throw AnalysisError(path.string() + ": missing (the run did not finish)");
  auto read = RunSummary::read(path);
  if (!read) throw AnalysisError(path.string() + ": not valid JSON");
  summary = std::move(*read);
  RunAnalysis a;
  AnalysisOptions opt;
  opt.judged_cycles = summary.judged_cycles();
  try {
    const RunReader run(run_file_path(dir).string());
    a = analyse_run(run, opt);
    FieldsFile::write(FieldsFile::in(dir), a, opt);
  } catch (const h5::Error& e) {
    throw AnalysisError(dir.string() + ": " + e.what());
  }
  summary.add_analysis(a, fields);
  summary.write(path);
  return a;
}

}  // namespace rheomap
