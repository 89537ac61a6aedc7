#include "sim/warm_start.hpp"

#include <cmath>
#include <filesystem>

#include "sim/fill.hpp"
#include "sim/run_reader.hpp"

namespace rheomap {

std::vector<SphereState> warm_start_spheres(const Scene& s, WarmStart& from) {
  const std::filesystem::path given = s.particles.start_from;
  const std::filesystem::path file = std::filesystem::is_directory(given) ? given / "run.h5" : given;
  auto fail = [&](const std::string& why) {
    return SceneError(s.source + ": particles.start_from: " + file.string() + ": " + why);
  };
  try {
    const RunReader run(file.string());
    if (run.frames() == 0) throw fail("the run recorded no frame");
    const std::vector<double> d = sphere_diameters(s);
    if (run.particles() != d.size())
      throw fail("holds " + std::to_string(run.particles()) + " spheres, this scene " + std::to_string(d.size()));
    for (std::size_t k = 0; k < d.size(); ++k)
      if (std::abs(2 * run.radius_m()[k] - d[k]) > 1e-9 * d[k])
        throw fail("sphere " + std::to_string(k) + " has another diameter (another fill: seed, diameters)");
    const std::size_t last = run.frames() - 1;
    const RunFrame f = run.frame(last);
    std::vector<SphereState> out(d.size());
    for (std::size_t k = 0; k < d.size(); ++k) {
      SphereState& p = out[k];
      p.position_m = {f.position[3 * k], f.position[3 * k + 1], f.position[3 * k + 2] - f.box_z_m};
      p.velocity_m_s = {f.velocity[3 * k], f.velocity[3 * k + 1], f.velocity[3 * k + 2] - f.box_vz_m_s};
      if (!f.angular_velocity.empty())
        p.angular_velocity_rad_s = {f.angular_velocity[3 * k], f.angular_velocity[3 * k + 1], f.angular_velocity[3 * k + 2]};
      p.diameter_m = d[k];
    }
    from.run_file = std::filesystem::absolute(file).lexically_normal().string();
    from.amplitude_m = run.scene().drive.amplitude_m;
    from.frequency_hz = run.scene().drive.frequency_hz;
    from.frame_t_s = f.t_s;
    from.cycles_run = run.cycle_of_frame(last) + 1;
    return out;
  } catch (const h5::Error& e) {
    throw fail(std::string("cannot be read: ") + e.what());
  }
}

}  // namespace rheomap
