#include "paper_bed.hpp"

#include "fill.hpp"
#include "setup.hpp"
#include "time_step.hpp"

#ifndef RHEOMAP_SOURCE_DIR
#define RHEOMAP_SOURCE_DIR "."
#endif

namespace rheomap {

System vibrating_paper_bed(const std::vector<std::string>& sets, double warm_up_cycles) {
  const Scene s = load_scene_file(std::string(RHEOMAP_SOURCE_DIR) + "/gallery/scenes/paper.toml", sets);
  FillOptions fo;
  fo.cache_dir = default_cache_dir();
  FillInfo info;
  const auto spheres = initial_spheres(s, fo, info);
  System sys = make_system(s, spheres, choose_time_step(s, drive_impact_speed_m_s(s)).dt_s);
  sys.box.amplitude_m = s.amplitude_m;
  sys.box.frequency_hz = s.frequency_hz;
  while (sys.t_s < warm_up_cycles / s.frequency_hz) sys.step();
  return sys;
}

}  // namespace rheomap
