#include "maps/figures/work_precision_picture.hpp"

#include <cmath>
#include <cstdio>

#include "maps/analysis/phase.hpp"
#include "render/chart.hpp"
#include "render/headless_context.hpp"
#include "render/image.hpp"

namespace rheomap {
void draw_work_precision(const std::filesystem::path& file, const std::vector<AccuracySetting>& s, int ref,
                         const std::string& point, const AccuracyRule& rule) {
  const double stiff = s[ref].stiffness_scale, fine = s[ref].step_scale;
  char reference[96];  // the setting every error is measured from (not drawn: its error is 0)
  std::snprintf(reference, sizeof reference, " (reference: stiffness %.3g, step x%g)", stiff, fine);
  std::vector<render::Image> panels;
  for (int panel = 0; panel < 2; ++panel) {
    auto error = [&](const AccuracySetting& x) { return panel == 0 ? x.psi_error : x.profile_error; };
    char a[64], b[64];
    // The legend says what the points' labels are: the step's multiplier, the stiffness scale, both.
    std::snprintf(a, sizeof a, "step multiplier x (stiffness %.3g)", stiff);
    std::snprintf(b, sizeof b, "stiffness scale (step x%g)", fine);
    auto steps = render::PointSeries::named(a, {31, 119, 180});
    auto stiffs = render::PointSeries::named(b, {214, 39, 40});
    auto rest = render::PointSeries::named("others: stiffness scale, x step", {150, 150, 150}, false);
    auto twin = render::PointSeries::named("reference's twin", {44, 160, 44}, false);
    auto flipped = render::PointSeries::named("phase differs from the reference's", {20, 20, 20}, false);
    for (const auto& x : s) {
      if (!x.ok || !(error(x) > 0)) continue;  // a log axis has no 0 (the reference, against itself)
      if (x.phase_changed) {
        flipped.x.push_back(x.steps), flipped.y.push_back(error(x));
        flipped.labels.push_back(phase_title(x.phase));
      }
      char label[32];
      if (x.twin) {
        std::snprintf(label, sizeof label, "twin x%g", x.step_scale);
        twin.x.push_back(x.steps), twin.y.push_back(error(x)), twin.labels.push_back(label);
      } else if (x.stiffness_scale == stiff) {
        std::snprintf(label, sizeof label, "x%g", x.step_scale);
        steps.x.push_back(x.steps), steps.y.push_back(error(x)), steps.labels.push_back(label);
      } else if (x.step_scale == fine) {
        std::snprintf(label, sizeof label, "%.3g", x.stiffness_scale);  // automatic scales have many digits
        stiffs.x.push_back(x.steps), stiffs.y.push_back(error(x)), stiffs.labels.push_back(label);
      } else {
        std::snprintf(label, sizeof label, "%.3g x%g", x.stiffness_scale, x.step_scale);
        rest.x.push_back(x.steps), rest.y.push_back(error(x)), rest.labels.push_back(label);
      }
    }
    // A series with no point would stand in the legend for nothing drawn.
    std::vector<render::PointSeries> drawn;
    for (auto* series : {&steps, &stiffs, &rest, &twin, &flipped})
      if (!series->x.empty()) drawn.push_back(std::move(*series));
    std::vector<render::LevelLine> lines;
    const double psi_ref = s[ref].psi;
    if (panel == 0 && psi_ref > 0) {
      lines.push_back({rule.psi_tolerance / std::abs(psi_ref), "tolerance", {20, 20, 20}});  // not the stiffness series' red
      if (rule.bed_spread > 0) {
        char b[64];
        std::snprintf(b, sizeof b, "bed-to-bed spread (%d beds)", rule.spread_beds);
        lines.push_back({rule.bed_spread / std::abs(psi_ref), b, {120, 120, 120}});
      }
    }
    render::HeadlessContext ctx(render::GlBackend::Egl, 1000, 640);
    panels.push_back(render::draw_log_log(ctx,
                                          (panel == 0 ? "Error in ψ against the steps run, " : "Error in the φ(z) profile, ") + point +
                                              reference,
                                          "time steps driven", panel == 0 ? "|ψ − ψ_ref| / ψ_ref" : "rms error / peak φ", drawn,
                                          lines));
  }
  render::write_png(render::tile(panels, 2), file.string());
}

}  // namespace rheomap
