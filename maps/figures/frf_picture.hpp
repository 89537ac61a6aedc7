#pragma once
// The host's frequency response as an engineer reads a damper by: its steady amplitude against the
// frequency with the particles (each run's mean and 95 % interval), the empty host's and the rigid
// added mass's exact curves, and the effective damping ratio in the title.
#include "maps/analysis/host_response.hpp"
#include "render/image.hpp"

namespace rheomap {

render::Image frf_picture(const FrequencyResponse& r);
// Designs compared on one host: each design's measured response (its interval) over its mass held
// rigid (exact, a paler curve of its colour, what its reduction is read against), and the empty
// host's exact curve; the legend names each design with its peak reduction against its mass held rigid.
render::Image frf_designs_picture(const std::vector<DesignResponse>& designs);

}  // namespace rheomap
