#include "sweep_maps.hpp"

#include <algorithm>
#include <cstdio>
#include <fstream>

#include "drawing_errors.hpp"
#include "sweep_pictures.hpp"

namespace rheomap {
namespace fs = std::filesystem;
namespace {

std::string number_text(const nlohmann::json& j, const char* key) {
  if (!j.contains(key) || !j[key].is_number()) return "";
  char b[32];
  std::snprintf(b, sizeof b, "%.6g", j[key].get<double>());
  return b;
}

// The points with a psi, best first.
std::vector<int> ranked_by_psi(const SweepTable& t) {
  std::vector<int> order;
  for (std::size_t q = 0; q < t.points.size(); ++q)
    if (t.points[q].has_psi()) order.push_back(static_cast<int>(q));
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return t.points[a].psi > t.points[b].psi; });
  return order;
}

void write_csv(const fs::path& dir, const SweepTable& t, const std::vector<int>& ranked) {
  std::vector<int> rank(t.points.size(), 0);
  for (std::size_t r = 0; r < ranked.size(); ++r) rank[ranked[r]] = static_cast<int>(r) + 1;
  std::ofstream csv(dir / "sweep.csv.tmp");
  csv << "point";
  for (const auto& a : t.axes) csv << "," << a.key;
  csv << ",gamma,shaking_strength,phase,specific_damping_capacity,loss_factor,dissipated_per_cycle_J,"
         "energy_balance_residual,psi_rank,high_damping_suspended,wall_s,status\n";
  for (std::size_t q = 0; q < t.points.size(); ++q) {
    const auto& p = t.points[q];
    const auto& j = p.summary;
    csv << p.folder;
    for (std::size_t a = 0; a < p.values.size(); ++a)
      if (t.axes[a].labels.empty()) csv << "," << p.values[a];
      else csv << "," << t.axes[a].text(p.values[a]);
    csv << "," << number_text(j, "gamma") << "," << number_text(j, "shaking_strength") << "," << j.value("phase", "") << ","
        << number_text(j, "specific_damping_capacity") << "," << number_text(j, "loss_factor") << ","
        << number_text(j, "dissipated_per_cycle_J") << "," << number_text(j, "energy_balance_residual") << ","
        << (rank[q] ? std::to_string(rank[q]) : "") << "," << (is_high_damping_suspended(p.phase) ? "yes" : "no") << ","
        << number_text(j, "wall_s") << "," << j.value("status", p.summary.empty() ? "missing" : "") << "\n";
  }
  csv.close();
  fs::rename(dir / "sweep.csv.tmp", dir / "sweep.csv");
}

// Candidates of a design sweep ranked by psi; * marks a high-damping suspended phase.
void print_ranking(const SweepTable& t, const std::vector<int>& ranked) {
  std::printf("\nrank  point ");
  for (const auto& a : t.axes) std::printf(" %16.16s", axis_title(a.key).c_str());
  std::printf("  %-26s %8s\n", "phase", "psi");
  for (std::size_t r = 0; r < ranked.size(); ++r) {
    const auto& p = t.points[ranked[r]];
    std::printf("%4zu  %-6s", r + 1, p.folder.c_str());
    for (std::size_t a = 0; a < t.axes.size(); ++a) std::printf(" %16s", t.axes[a].text(p.values[a]).c_str());
    std::printf("  %-26s %8.3f%s\n", p.phase.c_str(), p.psi, is_high_damping_suspended(p.phase) ? " *" : "");
  }
  std::printf("* a high-damping suspended phase (leidenfrost, buoyancy_convection, bidirectional_leidenfrost)\n");
}

bool design_sweep(const SweepTable& t) {
  for (const auto& a : t.axes)
    if (!a.key.starts_with("drive.") && a.key != "gamma" && a.key != "shaking_strength") return true;
  return false;
}

// One picture per value of the third axis, side by side (or the one plane).
template <class Draw>
void write_tiled(const fs::path& file, const SweepTable& t, Draw&& draw, bool quiet) {
  const SweepPlane first = sweep_plane(t, 0);
  const int slices = first.a3 < 0 ? 1 : static_cast<int>(t.axes[first.a3].values.size());
  std::vector<render::Image> panels;
  for (int s = 0; s < slices; ++s) {
    const SweepPlane p = sweep_plane(t, s);
    const std::string at = p.a3 < 0 ? "" : " at " + axis_title(t.axes[p.a3].key) + " = " + t.axes[p.a3].text(t.axes[p.a3].values[s]);
    render::Image img = draw(p, at);
    if (img.rgb.empty()) return;  // nothing to draw on this plane
    panels.push_back(std::move(img));
  }
  render::write_png(render::tile(panels, std::min(slices, 3)), file.string());
  if (!quiet) std::printf("%s\n", file.string().c_str());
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
  const auto ranked = ranked_by_psi(t);
  write_csv(dir, t, ranked);
  if (!quiet) std::printf("%s\n", (dir / "sweep.csv").string().c_str());
  if (!quiet && design_sweep(t)) print_ranking(t, ranked);
  if (t.axes.size() < 2 || t.axes.size() > 3) {
    if (!quiet) std::printf("(maps need two grid axes, or three for a parameter study)\n");
    return 0;
  }
  return exit_code_of_drawing([&] {
    write_tiled(dir / "phase_map.png", t, [&](const SweepPlane& p, const std::string& at) {
      return phase_map_picture(t, p, "Phase map" + at + " (psi: specific damping capacity)");
    }, quiet);
    write_tiled(dir / "damping_contour.png", t, [&](const SweepPlane& p, const std::string& at) {
      return damping_contour_picture(t, p, "Specific damping capacity psi" + at + "; white lines: phase boundaries");
    }, quiet);
    write_tiled(dir / "montage.png", t, [&](const SweepPlane& p, const std::string& at) {
      return montage_picture(dir, t, p, "Montage" + at + ": each point's last frame, framed in its phase's colour");
    }, quiet);
    if (t.axes.size() == 3) {
      render::write_png(study_picture(t), (dir / "hdsp_regions.png").string());
      if (!quiet) std::printf("%s\n", (dir / "hdsp_regions.png").string().c_str());
    }
  });
}

}  // namespace rheomap
