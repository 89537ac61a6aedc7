#pragma once
// A run's particle pictures: run.h5 -> snapshot.png, movie.mp4 (and frames/*.png), coloured by
// speed, vertical velocity, height or spin, titled with the drive and the phase.
#include <string>

#include "sim/scene.hpp"

namespace rheomap {

struct RenderRequest {
  std::string dir;
  bool snapshot = true, movie = true, png_frames = false;
  long frame = -1;     // -1: the last (or --time)
  double time_s = -1;  // < 0: not given
  std::string colour_by = "speed";
  std::string gl = "egl";
  int width = 1280, height = 720;
  bool range_given = false;
  double lo = 0, hi = 0;
  double fps = 25;
  int first_cycle = -1, last_cycle = -1;  // movie: drive cycles to show (default: all recorded)
  int frames_per_cycle = 0;               // movie: 0 = as recorded; else a divisor of it
  bool quiet = false;
};

// What a scene asks to be drawn ([output] snapshot, movie, color_by), read from its requests.
struct PictureRequest {
  bool snapshot = false, movie = false;
  std::string colour_by = "speed";
};
PictureRequest picture_request(const Scene& s);

// Returns the exit code: 0 ok, 2 bad input (message printed).
int render_run(const RenderRequest& r);

}  // namespace rheomap
