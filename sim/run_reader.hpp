#pragma once
// Reading run.h5 back: layout checks with clear errors, one frame at a time.
#include <string>
#include <vector>

#include "sim/h5.hpp"
#include "sim/scene.hpp"

namespace rheomap {

struct RunFrame {
  double t_s = 0, box_z_m = 0, box_vz_m_s = 0;
  std::vector<float> position, velocity, angular_velocity;  // N x 3, input order
};

class RunReader {
 public:
  explicit RunReader(const std::string& path);  // throws h5::Error naming what is wrong
  std::size_t frames() const { return times_.size(); }
  std::size_t particles() const { return radius_.size(); }
  bool has_angular_velocity() const { return rotation_; }
  const std::vector<double>& times() const { return times_; }
  const std::vector<double>& radius_m() const { return radius_; }
  const Scene& scene() const { return scene_; }
  int frames_per_cycle() const { return frames_per_cycle_; }
  // The cycles the frames cover: drive.record_cycles, or more where the recording was lengthened.
  int recorded_cycles() const { return frames_per_cycle_ > 0 ? static_cast<int>(frames() / frames_per_cycle_) : 0; }
  // The drive cycle a frame closes (frames sit at the ends of the 1/frames_per_cycle steps).
  int cycle_of_frame(std::size_t index) const;
  RunFrame frame(std::size_t index) const;
  std::size_t frame_at_time(double t_s) const;  // nearest frame
  // Per energy sample (/energy/NAME) and per drive cycle (/cycles/NAME).
  std::vector<double> energy(const std::string& name) const;
  std::vector<double> cycles(const std::string& name) const;
  double drive_start_s() const { return drive_start_s_; }
  double total_mass_kg() const;

 private:
  std::string path_;
  h5::Handle file_;
  std::vector<double> times_, box_z_, radius_;
  bool rotation_ = false;
  int frames_per_cycle_ = 0;
  double drive_start_s_ = 0;
  Scene scene_;
};

}  // namespace rheomap
