#pragma once
#include <string>

namespace rheomap {
// A run over time (DIR/series.png): the box floor's and the bed's centre-of-mass heights and the
// floor's and lid's forces over the bed's weight across the last recorded cycles, and the wall work
// of every driven cycle with the warm-up cut, the stationary mean and its 95 % interval, and the
// period found: where a reader sees the steady state, the rhythm and a bed that switches level.
// With it DIR/space_time.png: the packing fraction phi(z, t) in the box's frame over every recorded
// frame (a slab thrown at the lid, a gas layer, a period of several cycles read at a glance).
// Returns the exit code.
int draw_series(const std::string& dir, const std::string& gl, int width, int height, bool quiet);
}  // namespace rheomap
