#pragma once
// The paper scene's settled bed (cached fill), driven (A = 2 mm, f = 30 Hz unless sets say
// otherwise) for warm-up cycles: the state the core benchmarks measure from.
#include <string>
#include <vector>

#include "system.hpp"

namespace rheomap {
System vibrating_paper_bed(const std::vector<std::string>& sets, double warm_up_cycles = 2);
}
