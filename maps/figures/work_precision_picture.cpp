#include "maps/figures/work_precision_picture.hpp"

#include <cstdio>

#include "render/chart.hpp"
#include "render/headless_context.hpp"
#include "render/image.hpp"

namespace rheomap {

void draw_work_precision(const std::filesystem::path& file, const std::vector<AccuracySetting>& s, int ref) {
  const double stiff = s[ref].stiffness_scale, fine = s[ref].step_scale;
  std::vector<render::Image> panels;
  for (int panel = 0; panel < 2; ++panel) {
    auto error = [&](const AccuracySetting& x) { return panel == 0 ? x.psi_error : x.profile_error; };
    char a[64], b[64];
    std::snprintf(a, sizeof a, "step (stiffness %.3g)", stiff);
    std::snprintf(b, sizeof b, "stiffness (step x%g)", fine);
    render::PointSeries steps{a, {}, {}, {}, {31, 119, 180}};
    render::PointSeries stiffs{b, {}, {}, {}, {214, 39, 40}};
    render::PointSeries rest{"other settings", {}, {}, {}, {150, 150, 150}, false};
    render::PointSeries twin{"reference's twin", {}, {}, {}, {44, 160, 44}, false};
    for (const auto& x : s) {
      if (!x.ok || !(error(x) > 0)) continue;  // a log axis has no 0 (the reference, against itself)
      char label[32];
      if (x.twin) {
        std::snprintf(label, sizeof label, "twin x%g", x.step_scale);
        twin.x.push_back(x.wall_s), twin.y.push_back(error(x)), twin.labels.push_back(label);
      } else if (x.stiffness_scale == stiff) {
        std::snprintf(label, sizeof label, "x%g", x.step_scale);
        steps.x.push_back(x.wall_s), steps.y.push_back(error(x)), steps.labels.push_back(label);
      } else if (x.step_scale == fine) {
        std::snprintf(label, sizeof label, "%.3g", x.stiffness_scale);  // automatic scales have many digits
        stiffs.x.push_back(x.wall_s), stiffs.y.push_back(error(x)), stiffs.labels.push_back(label);
      } else {
        rest.x.push_back(x.wall_s), rest.y.push_back(error(x));
      }
    }
    // A series with no point would stand in the legend for nothing drawn.
    std::vector<render::PointSeries> drawn;
    for (auto* series : {&steps, &stiffs, &rest, &twin})
      if (!series->x.empty()) drawn.push_back(std::move(*series));
    render::HeadlessContext ctx(render::GlBackend::Egl, 1000, 640);
    panels.push_back(render::draw_log_log(ctx,
                                          panel == 0
                                              ? "Relative error in psi against run time (the reference, error 0, not drawn)"
                                              : "Error in the packing-fraction profile phi(z) (rms / peak)",
                                          "log10 wall time [s]", panel == 0 ? "log10 psi error" : "log10 phi error", drawn));
  }
  render::write_png(render::tile(panels, 2), file.string());
}

}  // namespace rheomap
