#include "sim/run_reader.hpp"

#include <algorithm>
#include <cmath>

namespace rheomap {

namespace {
// Far beyond any run (the scene allows 10^4 frames a cycle), well inside an int.
constexpr int kMostFramesPerCycle = 1000000;
constexpr double kMostCycles = 1e9;
// The rows of a 1-D series that read back: a run killed between two flushes may leave its tail unwritten.
std::vector<double> readable_prefix(hid_t f, const std::string& path) {
  try {
    return h5::read_doubles(f, path);
  } catch (const h5::Error&) {
  }
  hsize_t lo = 0, hi = h5::dims(f, path).at(0);
  while (lo < hi) {
    const hsize_t mid = (lo + hi + 1) / 2;
    try {
      h5::read_rows(f, path, 0, mid);
      lo = mid;
    } catch (const h5::Error&) {
      hi = mid - 1;
    }
  }
  return lo ? h5::read_rows(f, path, 0, lo) : std::vector<double>{};
}
}  // namespace

RunReader::RunReader(const std::string& path) : path_(path) {
  file_ = h5::open_file_read(path);
  for (const char* need : {"/time", "/container/z", "/particles/radius", "/particles/position", "/particles/velocity"})
    if (!h5::exists(file_, need)) throw h5::Error(path + ": not a rheomap run file (no " + std::string(need) + ")");
  times_ = readable_prefix(file_, "/time");
  box_z_ = readable_prefix(file_, "/container/z");
  radius_ = h5::read_doubles(file_, "/particles/radius");
  rotation_ = h5::exists(file_, "/particles/angular_velocity");
  const auto d = h5::dims(file_, "/particles/position");
  if (d.size() != 3 || d[1] != radius_.size() || d[2] != 3)
    throw h5::Error(path + ": /particles/position does not match /particles/radius");
  // The frames every dataset holds and whose data reads back: a run killed between two flushes
  // can leave its last frame's rows unwritten (unreadable, or the fill value 0, which no sphere
  // centre inside the box can be).
  std::size_t n = std::min({times_.size(), box_z_.size(), static_cast<std::size_t>(d[0]),
                            static_cast<std::size_t>(h5::dims(file_, "/particles/velocity").at(0))});
  if (rotation_) n = std::min(n, static_cast<std::size_t>(h5::dims(file_, "/particles/angular_velocity").at(0)));
  auto written = [&](std::size_t k) {
    if (k > 0 && !(times_[k] > times_[k - 1])) return false;
    try {
      const auto x = h5::read_rows(file_, "/particles/position", k, 1);
      h5::read_rows(file_, "/particles/velocity", k, 1);
      if (rotation_) h5::read_rows(file_, "/particles/angular_velocity", k, 1);
      return x.empty() || std::any_of(x.begin(), x.end(), [](double v) { return v != 0; });  // an empty box's frames hold no sphere
    } catch (const h5::Error&) {
      return false;
    }
  };
  while (n > 0 && !written(n - 1)) --n;
  times_.resize(n);
  box_z_.resize(n);
  try {
    scene_ = load_scene_text(h5::read_string_attribute(file_, "scene"), path + " (scene attribute)");
    // Files from before drive_start_s was written: the recording began (cycles - record_cycles) after it.
    drive_start_s_ = H5Aexists(file_, "drive_start_s") > 0
                         ? h5::read_double_attribute(file_, "drive_start_s")
                         : h5::read_double_attribute(file_, "record_start_s") -
                               (scene_.drive.cycles - scene_.drive.record_cycles) / scene_.drive.frequency_hz;
  } catch (const std::exception& e) {
    throw h5::Error(path + ": the run's scene cannot be read: " + e.what());
  }
  try {
    frames_per_cycle_ = h5::read_count_attribute(file_, "frames_per_cycle", 1, kMostFramesPerCycle);
  } catch (const h5::Error& e) {
    throw h5::Error(path + ": " + e.what());
  }
  // The frame times the analysis turns into cycles (ints) checked as times of the drive first: a
  // hostile file's 1e93 s would overflow the int it becomes.
  if (!std::isfinite(drive_start_s_)) throw h5::Error(path + ": drive_start_s is not a time");
  for (double t : times_)
    if (!(std::fabs((t - drive_start_s_) * scene_.drive.frequency_hz) < kMostCycles))
      throw h5::Error(path + ": /time holds " + std::to_string(t) + " s, no time of this run's drive");
}

RunFrame RunReader::frame(std::size_t k) const {
  if (k >= frames())
    throw h5::Error(path_ + ": frame " + std::to_string(k) + " is out of range (the run has " + std::to_string(frames()) +
                    " frames, 0.." + std::to_string(frames() ? frames() - 1 : 0) + ")");
  RunFrame f;
  f.t_s = times_[k];
  f.box_z_m = box_z_[k];
  if (h5::exists(file_, "/container/vz")) f.box_vz_m_s = h5::read_rows(file_, "/container/vz", k, 1).at(0);
  auto floats = [&](const char* set) {
    const auto d = h5::read_rows(file_, set, k, 1);
    return std::vector<float>(d.begin(), d.end());
  };
  f.position = floats("/particles/position");
  f.velocity = floats("/particles/velocity");
  if (rotation_) f.angular_velocity = floats("/particles/angular_velocity");
  return f;
}

std::vector<double> RunReader::energy(const std::string& name) const { return h5::read_doubles(file_, "/energy/" + name); }

std::vector<double> RunReader::cycles(const std::string& name) const { return h5::read_doubles(file_, "/cycles/" + name); }

double RunReader::total_mass_kg() const {
  const double rho = scene_.material(scene_.particles.material).density_kg_m3;
  double m = 0;
  for (double r : radius_) m += rho * 4.0 / 3.0 * M_PI * r * r * r;
  return m;
}

int RunReader::cycle_of_frame(std::size_t k) const {
  const double cycles = (times_.at(k) - drive_start_s_) * scene_.drive.frequency_hz;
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
