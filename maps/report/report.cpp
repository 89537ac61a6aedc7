#include "maps/report/report.hpp"

#include <stdexcept>

#include "maps/analysis/run_summary.hpp"

namespace rheomap {
namespace fs = std::filesystem;

fs::path write_report(const fs::path& dir, const ReportContext& c) {
  if (fs::exists(dir / "sweep.json")) return write_sweep_report(dir, c);
  if (fs::exists(RunSummary::in(dir.string()))) return write_run_report(dir, c);
  throw std::runtime_error(dir.string() + ": neither a run folder (summary.json) nor a sweep folder (sweep.json)");
}

}  // namespace rheomap
