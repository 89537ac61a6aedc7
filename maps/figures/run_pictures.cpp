#include <algorithm>
#include "maps/figures/run_pictures.hpp"

#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>

#include "maps/analysis/run_summary.hpp"
#include "maps/figures/plane_labels.hpp"
#include "render/movie.hpp"
#include "render/snapshot.hpp"
#include "sim/drive.hpp"
#include "sim/run_reader.hpp"
#include "sim/scene_schema.hpp"

namespace rheomap {
namespace {
namespace fs = std::filesystem;

struct Quantity {
  const char* name;
  const char* title;
  render::ColourMap map;
  bool needs_spin;
};
const Quantity kQuantities[] = {
    // Relative to the box: in the lab frame the box's own motion colours every sphere alike.
    {"speed", "|v−v_box| [m/s]", render::ColourMap::Sequential, false},
    {"lab_speed", "speed [m/s]", render::ColourMap::Sequential, false},
    {"vz", "vertical velocity [m/s]", render::ColourMap::Diverging, false},
    {"height", "height [mm]", render::ColourMap::Sequential, false},
    {"spin", "angular speed [rad/s]", render::ColourMap::Sequential, true},
    {"none", "", render::ColourMap::Sequential, false},
};

std::vector<float> values_of(const Quantity& q, const RunFrame& f) {
  const std::size_t n = f.position.size() / 3;
  std::vector<float> v(n);
  for (std::size_t k = 0; k < n; ++k) {
    const float* u = &f.velocity[3 * k];
    if (!std::strcmp(q.name, "speed")) {
      const double w = u[2] - f.box_vz_m_s;
      v[k] = static_cast<float>(std::sqrt(u[0] * u[0] + u[1] * u[1] + w * w));
    } else if (!std::strcmp(q.name, "lab_speed"))
      v[k] = std::sqrt(u[0] * u[0] + u[1] * u[1] + u[2] * u[2]);
    else if (!std::strcmp(q.name, "vz"))
      v[k] = u[2];
    else if (!std::strcmp(q.name, "height"))
      v[k] = static_cast<float>((f.position[3 * k + 2] - f.box_z_m) * 1e3);
    else if (!std::strcmp(q.name, "spin")) {
      const float* w = &f.angular_velocity[3 * k];
      v[k] = std::sqrt(w[0] * w[0] + w[1] * w[1] + w[2] * w[2]);
    }
  }
  return v;
}

std::string title_of(const Scene& s, std::size_t spheres, double t, const std::string& phase) {
  char b[256];
  std::snprintf(b, sizeof b, "A = %.3g mm   f = %.3g Hz   Γ = %.3g   %d spheres   t = %.3f s%s%s", s.drive.amplitude_m * 1e3,
                s.drive.frequency_hz, drive::gamma(s.drive.amplitude_m, s.drive.frequency_hz, norm(s.gravity_m_s2)),
                static_cast<int>(spheres), t, phase.empty() ? "" : "   ", phase.c_str());
  return b;
}
}  // namespace

int render_run(const RenderRequest& r) {
  auto fail = [](const std::string& m) {
    std::fprintf(stderr, "rheomap render: %s\n", m.c_str());
    return 2;
  };
  const Quantity* q = nullptr;
  for (const auto& c : kQuantities)
    if (r.colour_by == c.name) q = &c;
  if (!q) return fail("--color-by: unknown quantity \"" + r.colour_by + "\" (speed, lab_speed, vz, height, spin, none)");
  try {
    const RunReader run((fs::path(r.dir) / "run.h5").string());
    if (run.frames() == 0) return fail(r.dir + "/run.h5: the run recorded no frames (drive.record_cycles = 0?)");
    if (q->needs_spin && !run.has_angular_velocity())
      return fail("--color-by spin: the run did not record angular velocities (rotation was off)");
    std::size_t snap = run.frames() - 1;
    if (r.frame >= 0) {
      if (static_cast<std::size_t>(r.frame) >= run.frames())
        return fail("--frame " + std::to_string(r.frame) + ": out of range, the run has frames 0.." +
                    std::to_string(run.frames() - 1));
      snap = static_cast<std::size_t>(r.frame);
    } else if (r.time_s >= 0) {
      if (r.time_s < run.times().front() - 1e-9 || r.time_s > run.times().back() + 1e-9)
        return fail("--time: outside the recorded times " + std::to_string(run.times().front()) + ".." +
                    std::to_string(run.times().back()) + " s");
      snap = run.frame_at_time(r.time_s);
    }
    std::string phase;
    if (const auto summary = RunSummary::read(RunSummary::in(r.dir)); summary && summary->phase())
      phase = phase_words(*summary);
    const Scene& s = run.scene();
    render::SnapshotStyle style;
    style.box_width_m = s.container.size_m.x;
    style.box_height_m = s.container.size_m.z;
    style.travel_m = s.drive.driven() ? s.drive.amplitude_m : 0.0;
    style.quantity = q->title;
    style.map = q->map;
    // One range for every picture of this call: given, or over all recorded frames.
    if (r.range_given) {
      style.lo = r.lo;
      style.hi = r.hi;
    } else if (!std::strcmp(q->name, "height")) {
      style.lo = 0;
      style.hi = s.container.size_m.z * 1e3;
    } else {
      // A robust range: the 99th percentile of |value| over every recorded frame, so that a few
      // spheres thrown fast do not put the rest in one shade (the fastest read as the top colour).
      std::vector<float> all;
      for (std::size_t k = 0; k < run.frames(); ++k)
        for (float v : values_of(*q, run.frame(k))) all.push_back(std::fabs(v));
      double m = 0;
      if (!all.empty()) {
        const std::size_t at = static_cast<std::size_t>(0.99 * (all.size() - 1));
        std::nth_element(all.begin(), all.begin() + static_cast<std::ptrdiff_t>(at), all.end());
        m = all[at];
      }
      if (!(m > 0)) m = 1;
      style.lo = q->map == render::ColourMap::Diverging ? -m : 0.0;
      style.hi = m;
      style.clipped = std::any_of(all.begin(), all.end(), [&](float v) { return v > m; });
    }
    std::vector<float> x(run.particles()), z(run.particles()), radius(run.radius_m().begin(), run.radius_m().end());
    auto split = [&](const RunFrame& f) {
      for (std::size_t k = 0; k < x.size(); ++k) x[k] = f.position[3 * k], z[k] = f.position[3 * k + 2];
    };
    render::HeadlessContext ctx(render::parse_backend(r.gl), r.width, r.height);
    render::SnapshotRenderer draw(ctx, style);
    if (r.snapshot) {
      const RunFrame f = run.frame(snap);
      split(f);
      render::write_png(draw.draw(x, z, radius, values_of(*q, f), f.box_z_m, title_of(s, run.particles(), f.t_s, phase)),
                        (fs::path(r.dir) / "snapshot.png").string());
      if (!r.quiet) std::printf("%s/snapshot.png: frame %zu, t = %.4f s\n", r.dir.c_str(), snap, f.t_s);
    }
    // The movie's frames: the chosen cycles, at the chosen number per cycle.
    std::vector<std::size_t> movie_frames;
    const int rec_fpc = run.frames_per_cycle();
    if (r.frames_per_cycle && (r.frames_per_cycle > rec_fpc || rec_fpc % r.frames_per_cycle))
      return fail("--frames-per-cycle " + std::to_string(r.frames_per_cycle) + ": must divide the " + std::to_string(rec_fpc) +
                  " frames per cycle the run recorded");
    const int every = r.frames_per_cycle ? rec_fpc / r.frames_per_cycle : 1;
    // Cycles counted from 1, as every picture counts them (the reader's index is from 0).
    const int c_first = run.cycle_of_frame(0) + 1, c_last = run.cycle_of_frame(run.frames() - 1) + 1;
    const int a = r.first_cycle >= 0 ? r.first_cycle : c_first, b = r.last_cycle >= 0 ? r.last_cycle : c_last;
    if (a < c_first || b > c_last || a > b)
      return fail("--cycles " + std::to_string(a) + ":" + std::to_string(b) + ": the run recorded cycles " +
                  std::to_string(c_first) + ".." + std::to_string(c_last));
    for (std::size_t k = 0; k < run.frames(); ++k) {
      const int c = run.cycle_of_frame(k) + 1;
      if (c >= a && c <= b && (k + 1) % every == 0) movie_frames.push_back(k);
    }
    if (r.movie || r.png_frames) {
      std::unique_ptr<render::MovieWriter> movie;
      if (r.movie)
        movie = std::make_unique<render::MovieWriter>((fs::path(r.dir) / "movie.mp4").string(), r.width, r.height, r.fps);
      if (r.png_frames) fs::create_directories(fs::path(r.dir) / "frames");
      for (std::size_t n = 0; n < movie_frames.size(); ++n) {
        const std::size_t k = movie_frames[n];
        const RunFrame f = run.frame(k);
        split(f);
        const render::Image img = draw.draw(x, z, radius, values_of(*q, f), f.box_z_m, title_of(s, run.particles(), f.t_s, phase));
        if (movie) movie->add(img);
        if (r.png_frames) {
          char name[32];
          std::snprintf(name, sizeof name, "frame_%05zu.png", k);
          render::write_png(img, (fs::path(r.dir) / "frames" / name).string());
        }
        if (!r.quiet && (n % 20 == 0 || n + 1 == movie_frames.size()))
          std::fprintf(stderr, "\rmovie: frame %zu / %zu", n + 1, movie_frames.size());
      }
      if (!r.quiet) std::fprintf(stderr, "\n");
      if (movie) {
        movie->close();
        if (!r.quiet) std::printf("%s/movie.mp4: %ld frames at %g frames/s\n", r.dir.c_str(), movie->frames(), r.fps);
      }
    }
  } catch (const h5::Error& e) {
    return fail(e.what());
  } catch (const render::RenderError& e) {
    return fail(e.what());
  }
  return 0;
}

PictureRequest picture_request(const Scene& s) {
  return {s.request<bool>(request_keys::kSnapshot), s.request<bool>(request_keys::kMovie),
          s.request<std::string>(request_keys::kColourBy)};
}

}  // namespace rheomap
