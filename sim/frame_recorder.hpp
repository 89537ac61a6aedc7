#pragma once
// Recording a particle frame: positions and velocities synchronised to the same instant, in the
// spheres' original order, as floats.
#include <memory>
#include <vector>

#include "sim/drive_loop.hpp"
#include "sim/run_file.hpp"
#include "sim/system.hpp"

namespace rheomap {

class FrameRecorder {
 public:
  explicit FrameRecorder(const System& sys);
  // Writes the frame (when there is a file) and schedules the next.
  void record(const System& sys, const DriveSchedule& d, int frames_per_cycle, DriveLoop& loop, RunFileWriter* file);

 private:
  std::vector<float> pos_, vel_, ang_;
};

}  // namespace rheomap
