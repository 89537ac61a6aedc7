#pragma once
// The paper scene's settled bed (cached fill), driven into steady vibration (A = 2 mm,
// f = 30 Hz) for two cycles: the state both core benchmarks measure from.
#include <string>
#include <vector>

#include "system.hpp"

namespace rheomap {
System vibrating_paper_bed(const std::vector<std::string>& sets);
}
