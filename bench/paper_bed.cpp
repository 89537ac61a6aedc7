#include "bench/paper_bed.hpp"

#include "sim/fill.hpp"
#include "sim/setup.hpp"
#include "sim/time_step.hpp"

#ifndef RHEOMAP_SOURCE_DIR
#define RHEOMAP_SOURCE_DIR "."
#endif

namespace rheomap {

namespace {
Scene paper_scene(const std::vector<std::string>& sets) {
  return load_scene_file(std::string(RHEOMAP_SOURCE_DIR) + "/gallery/scenes/paper.toml", sets);
}

std::vector<SphereState> settled_bed(const Scene& s) {
  FillOptions fo;
  fo.cache_dir = default_cache_dir();
  FillInfo info;
  return initial_spheres(s, fo, info);
}

System driven(const Scene& s, const std::vector<SphereState>& spheres, double warm_up_cycles) {
  System sys = make_system(s, spheres, choose_time_step(s, drive_impact_speed_m_s(s)).dt_s);
  sys.box.amplitude_m = s.drive.amplitude_m;
  sys.box.frequency_hz = s.drive.frequency_hz;
  while (sys.t_s < warm_up_cycles / s.drive.frequency_hz) sys.step();
  return sys;
}
}  // namespace

System vibrating_paper_bed(const std::vector<std::string>& sets, double warm_up_cycles) {
  const Scene s = paper_scene(sets);
  return driven(s, settled_bed(s), warm_up_cycles);
}

System tiled_paper_bed(int copies, const std::vector<std::string>& sets) {
  Scene s = paper_scene(sets);
  const std::vector<SphereState> tile = settled_bed(s);
  std::vector<SphereState> spheres;
  spheres.reserve(tile.size() * copies);
  for (int k = 0; k < copies; ++k)
    for (SphereState b : tile) {
      b.position_m.x += k * s.container.size_m.x;  // a tile's spheres touching its end wall meet the next tile's
      spheres.push_back(b);
    }
  s.container.size_m.x *= copies;
  s.particles.count = static_cast<int>(spheres.size());
  return driven(s, spheres, 0);
}

}  // namespace rheomap
