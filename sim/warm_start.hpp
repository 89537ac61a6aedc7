#pragma once
// A warm start (particles.start_from): the bed as another run of the same spheres left it, for a
// point whose drive differs a little from that run's. Its last recorded frame closes a cycle at
// the drive's top dead centre, where every run starts, so positions and velocities relative to
// the box carry over at the same phase; the tangential springs start afresh.
#include <string>
#include <vector>

#include "sim/scene.hpp"
#include "sim/setup.hpp"

namespace rheomap {

struct WarmStart {
  std::string run_file;                      // the run.h5 read
  double amplitude_m = 0, frequency_hz = 0;  // that run's drive
  double frame_t_s = 0;                      // the frame's time in that run
  int cycles_run = 0;                        // the cycles that run had driven by then
};

// The spheres of s.particles.start_from's last frame, in the container frame with velocities
// relative to the box. Throws SceneError (naming particles.start_from) when the run cannot be read
// or holds other spheres (count or diameters).
std::vector<SphereState> warm_start_spheres(const Scene& s, WarmStart& from);

}  // namespace rheomap
