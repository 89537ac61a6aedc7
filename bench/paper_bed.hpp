#pragma once
// The paper scene's settled bed (cached fill), driven (A = 2 mm, f = 30 Hz unless sets say
// otherwise) for warm-up cycles: the state the core benchmarks measure from.
#include <string>
#include <vector>

#include "sim/system.hpp"

namespace rheomap {
System vibrating_paper_bed(const std::vector<std::string>& sets, double warm_up_cycles = 2);
// The settled bed laid `copies` times side by side in a box as many times longer in x (the paper
// scene scaled up, as gallery/scenes/paper_20k.toml and paper_100k.toml, without settling 100 000
// spheres: an hour and more on two cores), at rest with the drive set; the caller drives it on its threads.
System tiled_paper_bed(int copies, const std::vector<std::string>& sets);
}  // namespace rheomap
