#include "maps/figures/frf_picture.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "maps/figures/plane_labels.hpp"
#include "render/chart.hpp"
#include "render/colour_map.hpp"
#include "render/headless_context.hpp"

namespace rheomap {
namespace {
// A mass's exact steady response on the host, a curve over [lo, hi] spaced evenly in log f.
render::PointSeries exact_curve(std::string name, render::Rgb colour, const HostSpec& h, double mass_kg, double lo, double hi) {
  constexpr int kCurve = 200;
  auto c = render::PointSeries::named(std::move(name), colour, true, false);
  for (int k = 0; k <= kCurve; ++k) {
    const double f = lo * std::pow(hi / lo, double(k) / kCurve);
    c.x.push_back(f), c.y.push_back(1e3 * steady_response(h, mass_kg, f).amplitude_m);
  }
  return c;
}
// The marks' key, listed by glyphs: the bars, and an open mark where some run still drifts.
void add_mark_key(std::vector<render::PointSeries>& series) {
  bool open = false;
  for (const auto& s : series) open = open || std::find(s.open.begin(), s.open.end(), 1) != s.open.end();
  series.push_back(render::PointSeries::key("I", "bar: 95 % interval of X (inside the mark where unseen)"));
  if (open) series.push_back(render::PointSeries::key("□", "amplitude still drifting"));
}
}  // namespace

render::Image frf_picture(const FrequencyResponse& r) {
  if (r.points.empty()) return {};
  const double lo = r.points.front().frequency_hz, hi = r.points.back().frequency_hz;
  const auto empty = exact_curve("empty host (exact)", {120, 120, 120}, r.host, r.host.mass_kg, lo, hi);
  const auto rigid = exact_curve("bed as rigid mass (exact)", {44, 120, 200}, r.host, r.host.mass_kg + r.particle_mass_kg, lo, hi);
  auto runs = render::PointSeries::named("runs", {214, 39, 40});
  for (const auto& q : r.points) {
    runs.x.push_back(q.frequency_hz), runs.y.push_back(1e3 * q.amplitude_m);
    const double hw = std::max(0.0, q.amplitude_half_width_m);
    runs.y_lo.push_back(1e3 * (q.amplitude_m - hw)), runs.y_hi.push_back(1e3 * (q.amplitude_m + hw));
    runs.open.push_back(!q.stationary);
  }
  char title[240];
  const int n = std::snprintf(title, sizeof title, "Host response: resonance %.4g Hz, ζ_eff %.2g (peak)", r.peak_hz, r.zeta_from_peak);
  if (r.zeta_half_power && n > 0) std::snprintf(title + n, sizeof title - n, ", %.2g (half power)", *r.zeta_half_power);
  render::HeadlessContext ctx(render::GlBackend::Egl, 1280, 800);
  std::vector<render::PointSeries> series{empty, rigid, runs};
  add_mark_key(series);
  return render::draw_log_log(ctx, title, "f (Hz)", "host amplitude X (mm)", series);
}

render::Image frf_designs_picture(const std::vector<DesignResponse>& designs) {
  double lo = 1e300, hi = 0;
  for (const auto& d : designs)
    for (const auto& q : d.response.points) lo = std::min(lo, q.frequency_hz), hi = std::max(hi, q.frequency_hz);
  if (!(hi > lo)) return {};
  const HostSpec& host = designs.front().response.host;
  std::vector<render::PointSeries> series{exact_curve("empty host (exact)", {120, 120, 120}, host, host.mass_kg, lo, hi)}, held;
  const int n = static_cast<int>(designs.size());
  for (int d = 0; d < n; ++d) {
    const FrequencyResponse& r = designs[d].response;
    if (r.points.empty()) continue;
    char name[160];
    std::snprintf(name, sizeof name, "%s: %.1f %%", designs[d].name.c_str(), 100 * r.reduction_vs_rigid());
    // Ordered designs in ordered colours (the sequential map), as the damping curves' amplitudes;
    // each one's mass held rigid (what its reduction is read against) a paler curve of its colour.
    const render::Rgb colour = render::map_colour(render::ColourMap::Sequential, n > 1 ? 0.85 * d / (n - 1) : 0.0);
    held.push_back(exact_curve(designs[d].name + ", held rigid (exact)", pale(colour), host, host.mass_kg + r.particle_mass_kg, lo, hi));
    auto s = render::PointSeries::named(name, colour);
    for (const auto& q : r.points) {
      const double hw = std::max(0.0, q.amplitude_half_width_m);
      s.x.push_back(q.frequency_hz), s.y.push_back(1e3 * q.amplitude_m);
      s.y_lo.push_back(1e3 * (q.amplitude_m - hw)), s.y_hi.push_back(1e3 * (q.amplitude_m + hw));
      s.open.push_back(!q.stationary);
    }
    series.push_back(std::move(s));
  }
  series.insert(series.begin() + 1, held.begin(), held.end());  // under the runs
  add_mark_key(series);
  render::HeadlessContext ctx(render::GlBackend::Egl, 1280, 800);
  return render::draw_log_log(ctx, "Host response by design (%: its peak's reduction against its mass held rigid)", "f (Hz)",
                              "host amplitude X (mm)", series);
}

}  // namespace rheomap
