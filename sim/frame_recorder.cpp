#include "sim/frame_recorder.hpp"

namespace rheomap {

FrameRecorder::FrameRecorder(const System& sys)
    : pos_(3 * sys.p.n), vel_(3 * sys.p.n), ang_(sys.terms.rotation() ? 3 * sys.p.n : 0) {}

void FrameRecorder::record(const System& sys, const DriveSchedule& d, int frames_per_cycle, DriveLoop& loop,
                           RunFileWriter* file) {
  for (std::size_t k = 0; k < sys.p.n; ++k) {
    const std::size_t o = 3 * static_cast<std::size_t>(sys.p.id[k]);
    const Vec3 v = sys.synced_velocity(k);
    pos_[o] = static_cast<float>(sys.p.x[k]);
    pos_[o + 1] = static_cast<float>(sys.p.y[k]);
    pos_[o + 2] = static_cast<float>(sys.p.z[k]);
    vel_[o] = static_cast<float>(v.x);
    vel_[o + 1] = static_cast<float>(v.y);
    vel_[o + 2] = static_cast<float>(v.z);
    if (!ang_.empty()) {
      const Vec3 w = sys.synced_angular_velocity(k);
      ang_[o] = static_cast<float>(w.x);
      ang_[o + 1] = static_cast<float>(w.y);
      ang_[o + 2] = static_cast<float>(w.z);
    }
  }
  if (file) file->append_frame(sys.t_s, sys.box.synced_z_m(sys.t_s), sys.box.synced_vz_m_s(sys.t_s), pos_, vel_, ang_);
  loop.frame_times.push_back(sys.t_s);
  ++loop.frame_index;
  loop.next_frame = d.step_at(d.record_start + loop.frame_index * d.period / frames_per_cycle);
}

}  // namespace rheomap
