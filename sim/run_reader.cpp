#include "run_reader.hpp"

#include <cmath>

namespace rheomap {

RunReader::RunReader(const std::string& path) : path_(path) {
  file_ = h5::open_file_read(path);
  for (const char* need : {"/time", "/container/z", "/particles/radius", "/particles/position", "/particles/velocity"})
    if (!h5::exists(file_, need)) throw h5::Error(path + ": not a rheomap run file (no " + std::string(need) + ")");
  times_ = h5::read_doubles(file_, "/time");
  box_z_ = h5::read_doubles(file_, "/container/z");
  radius_ = h5::read_doubles(file_, "/particles/radius");
  rotation_ = h5::exists(file_, "/particles/angular_velocity");
  const auto d = h5::dims(file_, "/particles/position");
  if (d.size() != 3 || d[1] != radius_.size() || d[2] != 3 || d[0] < times_.size())
    throw h5::Error(path + ": /particles/position does not match /time and /particles/radius");
  try {
    scene_ = load_scene_text(h5::read_string_attribute(file_, "scene"), path + " (scene attribute)");
    frames_per_cycle_ = static_cast<int>(h5::read_double_attribute(file_, "frames_per_cycle"));
    // Files from before drive_start_s was written: the recording began (cycles - record_cycles) after it.
    drive_start_s_ = H5Aexists(file_, "drive_start_s") > 0
                         ? h5::read_double_attribute(file_, "drive_start_s")
                         : h5::read_double_attribute(file_, "record_start_s") -
                               (scene_.cycles - scene_.record_cycles) / scene_.frequency_hz;
  } catch (const std::exception& e) {
    throw h5::Error(path + ": the run's scene cannot be read: " + e.what());
  }
}

RunFrame RunReader::frame(std::size_t k) const {
  if (k >= frames())
    throw h5::Error(path_ + ": frame " + std::to_string(k) + " is out of range (the run has " +
                    std::to_string(frames()) + " frames, 0.." + std::to_string(frames() ? frames() - 1 : 0) + ")");
  RunFrame f;
  f.t_s = times_[k];
  f.box_z_m = box_z_[k];
  auto floats = [&](const char* set) {
    const auto d = h5::read_rows(file_, set, k, 1);
    return std::vector<float>(d.begin(), d.end());
  };
  f.position = floats("/particles/position");
  f.velocity = floats("/particles/velocity");
  if (rotation_) f.angular_velocity = floats("/particles/angular_velocity");
  return f;
}

std::vector<double> RunReader::energy(const std::string& name) const {
  return h5::read_doubles(file_, "/energy/" + name);
}

std::vector<double> RunReader::cycles(const std::string& name) const {
  return h5::read_doubles(file_, "/cycles/" + name);
}

double RunReader::total_mass_kg() const {
  const double rho = scene_.material(scene_.particle_material).density_kg_m3;
  double m = 0;
  for (double r : radius_) m += rho * 4.0 / 3.0 * M_PI * r * r * r;
  return m;
}

int RunReader::cycle_of_frame(std::size_t k) const {
  const double cycles = (times_.at(k) - drive_start_s_) * scene_.frequency_hz;
  // Half a frame spacing of slack: frame times are rounded to whole steps.
  return static_cast<int>(std::ceil(cycles - 0.5 / std::max(1, frames_per_cycle_))) - 1;
}

std::size_t RunReader::frame_at_time(double t) const {
  std::size_t best = 0;
  for (std::size_t k = 1; k < times_.size(); ++k)
    if (std::fabs(times_[k] - t) < std::fabs(times_[best] - t)) best = k;
  return best;
}

}  // namespace rheomap
