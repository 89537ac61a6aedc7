#pragma once
// rheomap report DIR: DIR/report.html, one page for a run (its summary, pictures, movie, files) or a
// sweep (its maps, the plane as a table of cells each linking to its point's page, the points'
// table; every point's page written too). Pictures and movies are inside the page (data URIs), so
// it reads offline and can be mailed; the points' pages and the run files are linked.
#include <filesystem>
#include <string>

namespace rheomap {

struct ReportContext {
  std::string made_by;  // the foot of every page: the program's version and the command
  std::string up;       // a link back (a point's page to its sweep's), empty for none
};

// Writes DIR/report.html (and a sweep's points' pages); returns the path. Throws
// std::runtime_error when DIR is neither a run nor a sweep folder.
std::filesystem::path write_report(const std::filesystem::path& dir, const ReportContext& c);
std::filesystem::path write_run_report(const std::filesystem::path& dir, const ReportContext& c);
std::filesystem::path write_sweep_report(const std::filesystem::path& dir, const ReportContext& c);

}  // namespace rheomap
