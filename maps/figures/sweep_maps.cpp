#include "maps/figures/sweep_maps.hpp"

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <optional>

#include "maps/figures/drawing_errors.hpp"
#include "maps/figures/sweep_pictures.hpp"

namespace rheomap {
namespace fs = std::filesystem;
namespace {

// Candidates of a design sweep ranked by psi, each with its 95 % interval where run control gave
// one (overlapping intervals: not told apart), and whether its phase is a high-damping suspended one.
void print_ranking(const SweepTable& t, const std::vector<int>& ranked) {
  std::printf("\nrank  point ");
  for (const auto& a : t.axes) std::printf(" %16.16s", axis_title(a.key).c_str());
  std::printf("  %-26s %8s %8s  %s\n", "phase", "psi", "+- 95 %", "suspended");
  for (std::size_t r = 0; r < ranked.size(); ++r) {
    const auto& p = t.points[ranked[r]];
    std::printf("%4zu  %-6s", r + 1, p.folder.c_str());
    for (std::size_t a = 0; a < t.axes.size(); ++a) std::printf(" %16s", t.axes[a].text(p.values[a]).c_str());
    const auto hw = p.summary ? p.summary->psi_half_width() : std::nullopt;
    char interval[16] = "-";
    if (hw) std::snprintf(interval, sizeof interval, "%.3f", *hw);
    std::printf("  %-26s %8.3f %8s  %s\n", p.phase ? phase_name(*p.phase).c_str() : "", p.psi, interval,
                is_high_damping_suspended(p.phase) ? "yes" : "no");
  }
  std::printf("+- 95 %%: the half-width of psi's interval (-: none, a fixed-length run); suspended: %s\n",
              high_damping_suspended_names().c_str());
}

// The drive that no axis varies, the same at every point, and the sweep's name: " at A = 4 mm
// (sweep convection_search_friction)", for the pictures' titles (a search or a screening is read
// at its drive, and beside its neighbours' pictures by its name).
std::string fixed_drive(const fs::path& dir, const SweepTable& t) {
  bool amplitude_axis = false, frequency_axis = false;
  for (const auto& a : t.axes) {
    const bool both = is_drive_axis(a.key) && !a.key.starts_with("drive.");  // Gamma, S: A and f together
    amplitude_axis = amplitude_axis || both || a.key == "drive.amplitude_m";
    frequency_axis = frequency_axis || both || a.key == "drive.frequency_hz";
  }
  std::optional<double> amp, hz;
  bool same_amp = !amplitude_axis, same_hz = !frequency_axis;
  for (const auto& q : t.points) {
    if (!q.summary) continue;
    const auto a = q.summary->amplitude_m(), f = q.summary->frequency_hz();
    if (!a || (amp && *a != *amp)) same_amp = false;
    if (!f || (hz && *f != *hz)) same_hz = false;
    if (a) amp = a;
    if (f) hz = f;
  }
  std::string at;
  char b[64];
  if (same_amp && amp) std::snprintf(b, sizeof b, "A = %g mm", *amp * 1e3), at += b;
  if (same_hz && hz) std::snprintf(b, sizeof b, "%sf = %g Hz", at.empty() ? "" : ", ", *hz), at += b;
  if (!at.empty()) at = " at " + at;
  // The folder's own name, also for "." or "runs/quick/" (absolute, then without a trailing slash).
  fs::path whole = fs::absolute(dir).lexically_normal();
  if (whole.filename().empty()) whole = whole.parent_path();
  const std::string name = whole.filename().string();
  return name.empty() ? at : at + " (sweep " + name + ")";
}

// One picture per value of the third axis, side by side as far as a screen's width allows, else
// one under another (or the one plane).
template <class Draw>
void write_tiled(const fs::path& file, const fs::path& dir, const SweepTable& t, Draw&& draw, bool quiet) {
  const SweepPlane first = sweep_plane(t, 0);
  const int slices = first.a3 < 0 ? 1 : static_cast<int>(t.axes[first.a3].values.size());
  std::vector<render::Image> panels;
  for (int s = 0; s < slices; ++s) {
    const SweepPlane p = sweep_plane(t, s);
    const std::string at = p.a3 < 0 ? fixed_drive(dir, t)
                                    : " at " + axis_value_phrase(t.axes[p.a3].key, t.axes[p.a3].text(t.axes[p.a3].values[s])) +
                                          fixed_drive(dir, t);
    render::Image img = draw(p, at);
    if (img.rgb.empty()) return;  // nothing to draw on this plane
    panels.push_back(std::move(img));
  }
  render::write_png(render::tile(panels, render::columns_within(panels.front().width, slices)), file.string());
  if (!quiet) std::printf("%s\n", file.string().c_str());
}
void write_damping_vs_gamma(const fs::path& dir, const SweepTable& t, bool quiet) {
  if (render::Image g = damping_vs_gamma_picture(t, fixed_drive(dir, t)); !g.rgb.empty()) {
    render::write_png(g, (dir / "damping_vs_gamma.png").string());
    if (!quiet) std::printf("%s\n", (dir / "damping_vs_gamma.png").string().c_str());
  } else {
    std::filesystem::remove(dir / "damping_vs_gamma.png");  // an earlier map's, which this sweep no longer draws
  }
}
// Each point's last frame on the plane (or the line), framed in its phase's colour.
void write_montage(const fs::path& dir, const SweepTable& t, bool quiet) {
  write_tiled(
      dir / "montage.png", dir, t,
      [&](const SweepPlane& p, const std::string& at) {
        return montage_picture(dir, t, p, "Montage" + at + ": each point's last frame, framed in its phase's colour");
      },
      quiet);
}

// A design sweep's candidates in order of psi.
void write_ranking(const fs::path& dir, const SweepTable& t, bool quiet) {
  if (!design_sweep(t)) return;
  if (render::Image r = ranking_picture(t, fixed_drive(dir, t)); !r.rgb.empty()) {
    render::write_png(r, (dir / "ranking.png").string());
    if (!quiet) std::printf("%s\n", (dir / "ranking.png").string().c_str());
  }
}
}  // namespace

int write_maps(const fs::path& dir, bool quiet) {
  SweepTable t;
  try {
    t = read_sweep_table(dir);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "rheomap map: %s\n", e.what());
    return 2;
  }
  const auto ranked = t.ranked_by_psi();
  write_sweep_csv(dir, t);
  if (!quiet) std::printf("%s\n", (dir / SweepTable::kCsvName).string().c_str());
  if (!quiet && design_sweep(t)) print_ranking(t, ranked);
  if (t.axes.size() == 1)  // a line of points: their montage, their damping (a design key's: its ranking), no plane
    return exit_code_of_drawing([&] {
      write_montage(dir, t, quiet);
      write_damping_vs_gamma(dir, t, quiet);
      write_ranking(dir, t, quiet);
    });
  if (t.axes.size() > 3) {
    if (!quiet) std::printf("(maps need one to three grid axes)\n");
    return 0;
  }
  return exit_code_of_drawing([&] {
    write_tiled(
        dir / "phase_map.png", dir, t,
        [&](const SweepPlane& p, const std::string& at) {
          return phase_map_picture(t, p, "Phase map" + at);
        },
        quiet);
    write_tiled(
        dir / "damping_contour.png", dir, t,
        [&](const SweepPlane& p, const std::string& at) {
          return damping_contour_picture(t, p, "Specific damping capacity ψ" + at);
        },
        quiet);
    write_montage(dir, t, quiet);
    write_damping_vs_gamma(dir, t, quiet);
    write_tiled(
        dir / "damping_curves.png", dir, t, [&](const SweepPlane& p, const std::string& at) { return damping_curves_picture(t, p, at); },
        quiet);
    write_ranking(dir, t, quiet);
    if (t.axes.size() == 3) {
      if (render::Image s = study_picture(t); !s.rgb.empty()) {
        render::write_png(s, (dir / "hdsp_regions.png").string());
        if (!quiet) std::printf("%s\n", (dir / "hdsp_regions.png").string().c_str());
      } else {
        std::filesystem::remove(dir / "hdsp_regions.png");  // an earlier map's: no point is in such a phase now
        if (!quiet) std::printf("no point is in a high-damping suspended phase (%s): no hdsp_regions.png\n",
                                high_damping_suspended_names().c_str());
      }
    }
  });
}

}  // namespace rheomap
