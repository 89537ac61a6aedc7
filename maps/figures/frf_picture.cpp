#include "maps/figures/frf_picture.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "render/chart.hpp"
#include "render/headless_context.hpp"

namespace rheomap {

render::Image frf_picture(const FrequencyResponse& r) {
  if (r.points.empty()) return {};
  const double lo = r.points.front().frequency_hz, hi = r.points.back().frequency_hz;
  auto empty = render::PointSeries::named("empty host (exact)", {120, 120, 120}, true, false);
  auto rigid = render::PointSeries::named("bed as rigid mass (exact)", {44, 120, 200}, true, false);
  constexpr int kCurve = 200;
  for (int k = 0; k <= kCurve; ++k) {
    const double f = lo * std::pow(hi / lo, double(k) / kCurve);
    empty.x.push_back(f), empty.y.push_back(1e3 * steady_response(r.host, r.host.mass_kg, f).amplitude_m);
    rigid.x.push_back(f), rigid.y.push_back(1e3 * steady_response(r.host, r.host.mass_kg + r.particle_mass_kg, f).amplitude_m);
  }
  auto runs = render::PointSeries::named("runs, 95 % (*: drifting)", {214, 39, 40});
  for (const auto& q : r.points) {
    runs.x.push_back(q.frequency_hz), runs.y.push_back(1e3 * q.amplitude_m);
    const double hw = std::max(0.0, q.amplitude_half_width_m);
    runs.y_lo.push_back(1e3 * (q.amplitude_m - hw)), runs.y_hi.push_back(1e3 * (q.amplitude_m + hw));
    runs.labels.push_back(q.stationary ? "" : "*");
  }
  char title[240];
  const int n = std::snprintf(title, sizeof title, "Host response: resonance %.4g Hz, ζ_eff %.2g (peak)", r.peak_hz, r.zeta_from_peak);
  if (r.zeta_half_power && n > 0) std::snprintf(title + n, sizeof title - n, ", %.2g (half power)", *r.zeta_half_power);
  render::HeadlessContext ctx(render::GlBackend::Egl, 1280, 800);
  return render::draw_log_log(ctx, title, "f (Hz)", "host amplitude X (mm)", {empty, rigid, runs});
}

}  // namespace rheomap
