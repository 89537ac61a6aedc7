// rheomap render DIR: the run's snapshot and movie, its fields and its energy budget.
#include <cstdio>

#include "app/commands.hpp"
#include "maps/figures/energy_pictures.hpp"
#include "maps/figures/series_pictures.hpp"
#include "maps/figures/fields_pictures.hpp"
#include "maps/figures/run_pictures.hpp"

namespace rheomap {

void add_render_command(CLI::App& app) {
  auto req = std::make_shared<RenderRequest>();
  struct Texts {
    std::string first, second, third;  // size, range, cycles
  };
  auto opts = std::make_shared<Texts>();
  auto flags = std::make_shared<std::pair<bool, bool>>(false, false);  // --snapshot, --movie
  auto* cmd = app.add_subcommand("render", "Draw a run: DIR/snapshot.png and DIR/movie.mp4 (default: both)");
  cmd->add_option("dir", req->dir, "Run folder (with run.h5)")->required();
  cmd->add_flag("--snapshot", flags->first, "A snapshot (of the last frame unless --frame/--time)");
  cmd->add_flag("--movie", flags->second, "A movie of the recorded frames");
  cmd->add_flag("--png-frames", req->png_frames, "Also write every movie frame as DIR/frames/frame_NNNNN.png");
  cmd->add_option("--frame", req->frame, "Frame index for the snapshot");
  cmd->add_option("--time", req->time_s, "Time (s) for the snapshot: the nearest frame");
  cmd->add_option("--color-by", req->colour_by, "speed relative to the box (default), lab_speed, vz, height, spin or none; speed and vz on a range to their 99th percentile over the frames unless --range");
  cmd->add_option("--gl", req->gl, "egl (default) or osmesa");
  cmd->add_option("--size", opts->first, "WxH in pixels (default 1280x720)");
  cmd->add_option("--range", opts->second, "lo:hi colour range, to compare runs side by side");
  cmd->add_option("--fps", req->fps, "Movie frames per second (default 25)");
  cmd->add_option("--frames-per-cycle", req->frames_per_cycle, "Movie frames per drive cycle (a divisor of the recorded)");
  cmd->add_option("--cycles", opts->third, "FIRST:LAST drive cycles in the movie, counted from 1 as the pictures count them (default: all recorded)");
  cmd->add_flag("--quiet", req->quiet, "No progress line");
  auto fields = std::make_shared<bool>(false), energy = std::make_shared<bool>(false), series = std::make_shared<bool>(false);
  cmd->add_flag("--series", *series,
                "Draw the run over time into DIR/series.png: heights and wall forces over the last cycles, the wall work of "
                "every cycle with the warm-up cut, the stationary mean and its interval");
  cmd->add_flag("--energy", *energy, "Draw the energy budget (dissipation by channel, power over a cycle) into DIR/energy/");
  cmd->add_flag("--fields", *fields, "Draw the coarse-grained fields (DIR/fields.h5, from rheomap analyze) into DIR/fields/");
  cmd->callback([req, opts, flags, fields, energy, series] {
    RenderRequest r = *req;
    if ((*fields || *energy || *series) && !flags->first && !flags->second) r.snapshot = r.movie = false;  // only what was asked for
    if (flags->first || flags->second) {
      r.snapshot = flags->first;
      r.movie = flags->second;
    }
    if (!opts->first.empty() && std::sscanf(opts->first.c_str(), "%dx%d", &r.width, &r.height) != 2) {
      std::fprintf(stderr, "rheomap render: --size: expected WxH, got \"%s\"\n", opts->first.c_str());
      return set_exit_code(2);
    }
    if (!opts->second.empty()) {
      if (std::sscanf(opts->second.c_str(), "%lf:%lf", &r.lo, &r.hi) != 2 || !(r.hi > r.lo)) {
        std::fprintf(stderr, "rheomap render: --range: expected lo:hi with lo < hi, got \"%s\"\n", opts->second.c_str());
        return set_exit_code(2);
      }
      r.range_given = true;
    }
    if (!opts->third.empty() && std::sscanf(opts->third.c_str(), "%d:%d", &r.first_cycle, &r.last_cycle) != 2) {
      std::fprintf(stderr, "rheomap render: --cycles: expected FIRST:LAST, got \"%s\"\n", opts->third.c_str());
      return set_exit_code(2);
    }
    int code = r.snapshot || r.movie || r.png_frames ? render_run(r) : 0;
    if (code == 0 && *fields) code = draw_fields(r.dir, r.gl, r.width, r.height, r.quiet);
    if (code == 0 && *energy) code = draw_energy(r.dir, r.gl, r.width, r.height, r.quiet);
    if (code == 0 && *series) code = draw_series(r.dir, r.gl, r.width, r.height, r.quiet);
    set_exit_code(code);
  });
}

}  // namespace rheomap
