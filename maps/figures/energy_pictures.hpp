#pragma once
#include <string>

namespace rheomap {
// The energy budget of a run (the paper's energy transformation and dissipation analysis):
// DIR/energy/{dissipation_by_channel,power_over_cycle,energy_over_cycle}.png. Returns the exit code.
int draw_energy(const std::string& dir, const std::string& gl, int width, int height, bool quiet);
}  // namespace rheomap
