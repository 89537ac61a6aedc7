// A sweep's page: its maps, the plane as a table of cells in the phases' colours each linking to
// its point's page, and a row per point; every point that ran gets its own page.
#include <cstdio>
#include <fstream>
#include <utility>
#include <vector>

#include "maps/figures/plane_labels.hpp"
#include "maps/report/html.hpp"
#include "maps/report/report.hpp"
#include "maps/sweep/sweep_table.hpp"

namespace rheomap {
namespace fs = std::filesystem;
namespace {

const std::vector<std::pair<std::string, std::string>>& sweep_pictures() {
  static const std::vector<std::pair<std::string, std::string>> p = {
      {"phase_map.png", "The phase of each point, ψ with its 95 % interval, lines of constant Γ."},
      {"damping_contour.png", "ψ over the plane (log scale; linear over a narrow range), the phase boundaries in white."},
      {"damping_curves.png", "ψ against f at each amplitude: the damping curves."},
      {"damping_vs_gamma.png", "ψ against Γ for every point, by phase."},
      {"montage.png", "Each point's last frame, framed in its phase's colour."},
      {"hdsp_regions.png", "Where the high-damping suspended phases lie, for each value of the study's parameter."},
  };
  return p;
}

std::string hex(render::Rgb c) {
  char b[8];
  std::snprintf(b, sizeof b, "#%02x%02x%02x", c.r, c.g, c.b);
  return b;
}

// The plane as a table: the second axis up (its largest value on top), the first across.
std::string plane_table(const SweepTable& t, const SweepPlane& p) {
  std::string s = "<table class=\"map\">\n";
  for (int k = p.nz - 1; k >= 0; --k) {
    s += "<tr><th>" + html::escape(t.axes[p.az].text(t.axes[p.az].values[k])) + "</th>";
    for (int i = 0; i < p.nx; ++i) {
      const int q = p.point[static_cast<std::size_t>(k) * p.nx + i];
      if (q < 0) {
        s += "<td></td>";
        continue;
      }
      const SweepTable::Point& pt = t.points[q];
      const int c = map_category(pt);
      const render::Rgb colour = c < 0 ? render::Rgb{255, 255, 255} : pt.inferred ? pale(category_colours()[c].second) : category_colours()[c].second;
      const std::string name = c < 0 ? "not run" : category_colours()[c].first + (pt.inferred ? " (inferred, not run)" : "");
      const std::string text = pt.failed ? "failed" : pt.has_psi() ? psi_value_label(pt) : "";
      s += "<td style=\"background:" + hex(colour) + "\"" + (pt.inferred || c < 0 ? " class=\"pale\"" : "") + " title=\"" +
           html::escape(name) + "\">";
      if (pt.summary) s += "<a href=\"" + html::escape(pt.folder) + "/report.html\">" + html::escape(text) + "</a>";
      else s += html::escape(text);
      s += "</td>";
    }
    s += "</tr>\n";
  }
  s += "<tr><th></th>";
  for (int i = 0; i < p.nx; ++i) s += "<th>" + html::escape(t.axes[p.ax].text(t.axes[p.ax].values[i])) + "</th>";
  s += "</tr>\n</table>\n<p>Across: " + html::escape(axis_title(t.axes[p.ax].key)) + "; up: " +
       html::escape(axis_title(t.axes[p.az].key)) + ". Each cell: ψ, linking to the point's page.</p>\n";
  std::string legend;
  for (const auto& [n, colour] : category_colours())
    legend += "<span style=\"display:inline-block;width:1em;height:1em;background:" + hex(colour) + "\"></span> " + html::escape(n) + " &nbsp; ";
  return s + "<p>" + legend + "</p>\n";
}

}  // namespace

fs::path write_sweep_report(const fs::path& dir, const ReportContext& c) {
  const SweepTable t = read_sweep_table(dir);
  std::string body = "<h1>Sweep " + html::escape(fs::absolute(dir).lexically_normal().filename().string()) + "</h1>\n";
  int run = 0, failed = 0, inferred = 0;
  for (const auto& q : t.points) run += q.summary && !q.failed, failed += q.failed, inferred += q.inferred;
  body += "<p>" + std::to_string(t.points.size()) + " points: " + std::to_string(run) + " run, " + std::to_string(failed) +
          " failed" + (inferred ? ", " + std::to_string(inferred) + " inferred (a refined map)" : "") + ". The table: <a href=\"" +
          SweepTable::kCsvName + "\">" + SweepTable::kCsvName + "</a>.</p>\n";
  if (t.axes.size() == 2) body += "<h2>The plane</h2>\n" + plane_table(t, sweep_plane(t));
  for (const auto& [file, caption] : sweep_pictures()) {
    const std::string uri = fs::exists(dir / file) ? html::data_uri(dir / file, "image/png") : "";
    if (uri.empty()) continue;
    body += "<h2>" + html::escape(file) + "</h2>\n<figure><img src=\"" + uri + "\" alt=\"" + html::escape(file) +
            "\"><figcaption>" + html::escape(caption) + "</figcaption></figure>\n";
  }
  body += "<h2>Points</h2>\n<table>\n<tr><th>point</th>";
  for (const auto& a : t.axes) body += "<th>" + html::escape(axis_title(a.key)) + "</th>";
  body += "<th>phase</th><th>ψ (95 % interval)</th><th>status</th></tr>\n";
  ReportContext point_context = c;
  point_context.up = "../report.html";
  for (const auto& q : t.points) {
    const bool page = q.summary.has_value();
    if (page) write_run_report(dir / q.folder, point_context);
    body += "<tr><td>" + (page ? "<a href=\"" + html::escape(q.folder) + "/report.html\">" + html::escape(q.folder) + "</a>" : html::escape(q.folder)) + "</td>";
    for (std::size_t a = 0; a < t.axes.size(); ++a) body += "<td>" + html::escape(t.axes[a].text(q.values[a])) + "</td>";
    const int cat = map_category(q);
    body += "<td>" + html::escape(cat >= 0 ? category_colours()[cat].first : "") + "</td><td>" +
            html::escape(q.summary ? q.summary->psi_reported() : q.inferred && q.has_psi() ? psi_value_label(q) : "") + "</td><td>" +
            (q.failed ? "failed" : q.summary ? "ok" : q.inferred ? "inferred" : "not run") + "</td></tr>\n";
  }
  body += "</table>\n";
  const fs::path out = dir / "report.html";
  std::ofstream(out) << html::page("rheomap: sweep " + dir.filename().string(), body, c.made_by);
  return out;
}

}  // namespace rheomap
