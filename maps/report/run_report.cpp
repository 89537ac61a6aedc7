// A run's page: what was run and what it measured, then its pictures and movie inside the page,
// then its files.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <stdexcept>
#include <utility>
#include <vector>

#include "maps/analysis/run_summary.hpp"
#include "maps/report/html.hpp"
#include "maps/report/report.hpp"

namespace rheomap {
namespace fs = std::filesystem;
namespace {

constexpr std::uintmax_t kLargestInlinedMovie = 32u << 20;  // bytes: a longer movie is linked

// What each picture a run folder can hold shows, in the order the page shows them.
const std::vector<std::pair<std::string, std::string>>& run_pictures() {
  static const std::vector<std::pair<std::string, std::string>> p = {
      {"snapshot.png", "The last recorded frame: spheres coloured by their speed relative to the box."},
      {"montage_tile.png", "The last frame as the sweep's montage shows it (speed relative to the box over A ω)."},
      {"series.png", "The run over time: heights and wall forces over the last cycles; every cycle's wall work, the warm-up cut, the stationary mean and its interval."},
      {"space_time.png", "Packing fraction φ(z, t) across the box over every recorded frame: the bed's rhythm at a glance."},
      {"fields/packing_fraction.png", "Time-averaged packing fraction φ over the recorded cycles (coarse-grained)."},
      {"fields/packing_fraction_by_phase.png", "Packing fraction at each phase of the drive cycle."},
      {"fields/temperature.png", "Granular temperature, time-averaged."},
      {"fields/speed.png", "Mean flow speed, time-averaged."},
      {"energy/dissipation_by_channel.png", "Where the energy goes: dissipation by contact channel per cycle."},
      {"energy/power_over_cycle.png", "Power the box puts in over the drive cycle."},
      {"energy/energy_over_cycle.png", "The bed's energy over the drive cycle."},
  };
  return p;
}

std::string number(std::optional<double> v, const char* format, double scale = 1) {
  if (!v) return "–";
  char b[64];
  std::snprintf(b, sizeof b, format, *v * scale);
  return b;
}

std::string row(const std::string& name, const std::string& value) {
  return "<tr><th>" + html::escape(name) + "</th><td>" + html::escape(value) + "</td></tr>\n";
}

}  // namespace

fs::path write_run_report(const fs::path& dir, const ReportContext& c) {
  const auto s = RunSummary::read(RunSummary::in(dir));
  if (!s) throw std::runtime_error((dir / "summary.json").string() + ": no readable summary");
  const std::string where = "A = " + number(s->amplitude_m(), "%g", 1e3) + " mm, f = " + number(s->frequency_hz(), "%g") + " Hz";
  std::string body;
  if (!c.up.empty()) body += "<p><a href=\"" + html::escape(c.up) + "\">↑ the sweep</a></p>\n";
  body += "<h1>Run at " + html::escape(where) + "</h1>\n";
  body += "<table>\n";
  body += row("folder", dir.lexically_normal().string());
  body += row("status", s->failed() ? "failed: " + s->error() : s->status());
  body += row("Γ = A ω² / g", number(s->gamma(), "%.3g"));
  body += row("S = A² ω² / (g d)", number(s->shaking_strength(), "%.3g"));
  if (const auto p = s->phase()) body += row("phase", phase_title(*p));
  if (std::string psi = s->psi_reported(); !psi.empty()) {
    if (const auto at = psi.find("+-"); at != std::string::npos) psi.replace(at, 2, "±");
    body += row("ψ, specific damping capacity (95 % interval)", psi);
  }
  body += row("loss factor η", number(s->loss_factor(), "%.3g"));
  body += row("energy dissipated per cycle", number(s->dissipated_per_cycle_J(), "%.4g J"));
  body += row("cycles run", std::to_string(s->cycles_run()) + (s->stop_reason().empty() ? "" : " (" + s->stop_reason() + ")"));
  body += row("started from", s->started_from());
  body += row("largest overlap", number(s->max_overlap_over_d(), "%.2f %% of d", 100));
  body += row("energy ledger's residual", number(s->energy_balance_residual(), "%.2g J"));
  body += row("wall time", number(s->wall_s(), "%.0f s"));
  body += row("CPU time", number(s->process_cpu_s(), "%.0f core-s"));
  for (const auto& w : s->warnings()) body += row("warning", w);
  body += "</table>\n";
  std::string pictures;
  for (const auto& [file, caption] : run_pictures()) {
    if (!fs::exists(dir / file)) continue;
    if (file == "montage_tile.png" && fs::exists(dir / "snapshot.png")) continue;  // the snapshot says more
    const std::string uri = html::data_uri(dir / file, "image/png");
    if (uri.empty()) continue;
    pictures += "<figure><img src=\"" + uri + "\" alt=\"" + html::escape(file) + "\"><figcaption>" + html::escape(caption) +
                " <span class=\"file\">(" + html::escape(file) + ")</span></figcaption></figure>\n";
  }
  if (!pictures.empty()) body += "<h2>Pictures</h2>\n" + pictures;
  if (fs::exists(dir / "movie.mp4")) {
    const bool inline_movie = fs::file_size(dir / "movie.mp4") <= kLargestInlinedMovie;
    body += "<h2>Movie</h2>\n<video id=\"movie\" controls preload=\"auto\" src=\"" +
            (inline_movie ? html::data_uri(dir / "movie.mp4", "video/mp4") : std::string("movie.mp4")) +
            "\"></video>\n";
  }
  std::string files;
  for (const char* f : {"summary.json", "run.xdmf", "run.h5", "fields.h5"})
    if (fs::exists(dir / f))
      files += "<li><a href=\"" + std::string(f) + "\">" + f + "</a>" +
               (std::string(f) == "run.xdmf" ? " (open in ParaView: the particles over time)" : "") + "</li>\n";
  if (!files.empty()) body += "<h2>Files</h2>\n<ul>\n" + files + "</ul>\n";
  const fs::path out = dir / "report.html";
  std::ofstream(out) << html::page("rheomap: run at " + where, body, c.made_by);
  return out;
}

}  // namespace rheomap
