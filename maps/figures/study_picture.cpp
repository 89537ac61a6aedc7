// A parameter study (the paper's gap, diameter and container studies): for each high-damping
// suspended phase, where on the plane it sits at each value of the third axis, as outlines.
#include <algorithm>

#include "maps/figures/sweep_pictures.hpp"
#include "render/headless_context.hpp"

namespace rheomap {

render::Image study_picture(const SweepTable& t) {
  static const std::vector<render::Rgb> kValueColours = {{31, 119, 180},  {214, 39, 40}, {44, 160, 44},
                                                         {148, 103, 189}, {140, 86, 75}, {227, 119, 194}};
  const SweepPlane first = sweep_plane(t, 0);
  const auto& param = t.axes[first.a3];
  const int values = static_cast<int>(param.values.size());
  std::vector<render::Image> panels;
  for (const Phase phase : kPhases) {
    // A phase no point of the study holds gets no panel (an empty frame says nothing).
    const bool held = std::any_of(t.points.begin(), t.points.end(), [&](const auto& q) { return q.phase == phase; });
    if (!is_high_damping_suspended(phase) || !held) continue;
    const int W = 720, H = 640;
    render::HeadlessContext ctx(render::GlBackend::Egl, W, H);
    render::PlaneView view(ctx, {0, 0, double(first.nx), double(first.nz)}, {130, 100, W - 30, H - 150});
    const int font = 13;
    for (int i = 0; i <= first.nx; ++i) view.add_polyline({double(i), double(i)}, {0.0, double(first.nz)}, {225, 225, 225}, 1);
    for (int k = 0; k <= first.nz; ++k) view.add_polyline({0.0, double(first.nx)}, {double(k), double(k)}, {225, 225, 225}, 1);
    std::vector<std::string> labels;
    std::vector<render::Rgb> colours;
    for (int v = 0; v < values; ++v) {
      const SweepPlane p = sweep_plane(t, v);
      const render::Rgb c = kValueColours[v % kValueColours.size()];
      auto inside = [&](int i, int k) {
        if (i < 0 || k < 0 || i >= p.nx || k >= p.nz) return false;
        const int q = p.point[static_cast<std::size_t>(k) * p.nx + i];
        return q >= 0 && t.points[q].phase == phase;
      };
      // Each value's outline shifted a little, so that shared edges stay visible.
      const double d = 0.05 * (v - (values - 1) / 2.0);
      int cells = 0;
      for (int k = 0; k < p.nz; ++k)
        for (int i = 0; i < p.nx; ++i) {
          if (!inside(i, k)) continue;
          ++cells;
          if (!inside(i - 1, k)) view.add_polyline({i + d, i + d}, {k + d, k + 1 + d}, c, 3);
          if (!inside(i + 1, k)) view.add_polyline({i + 1 + d, i + 1 + d}, {k + d, k + 1 + d}, c, 3);
          if (!inside(i, k - 1)) view.add_polyline({i + d, i + 1 + d}, {k + d, k + d}, c, 3);
          if (!inside(i, k + 1)) view.add_polyline({i + d, i + 1 + d}, {k + 1 + d, k + 1 + d}, c, 3);
        }
      labels.push_back(axis_title(param.key) + " = " + param.text(param.values[v]) + (cells ? "" : " (none)"));
      colours.push_back(c);
    }
    view.add_rectangle({0, 0, double(first.nx), double(first.nz)}, {40, 40, 40}, 1.5);
    label_plane(view, t, first, 1.0, 1.0, font);
    view.add_text(phase_title(phase) + ": its region at each value", 130, H - 40, 18, {20, 20, 20});
    view.add_legend(labels, colours, W - 330, H - 60);
    panels.push_back(view.render());
  }
  if (panels.empty()) return {};
  return render::tile(panels, render::columns_within(panels.front().width, static_cast<int>(panels.size())));
}

}  // namespace rheomap
