#pragma once
// The accuracy study's picture: error in psi and in the packing-fraction profile against run time,
// one curve per knob through the reference's neighbours, the rest grey, the reference's twin green.
#include <filesystem>
#include <vector>

#include "maps/analysis/accuracy.hpp"

namespace rheomap {

void draw_work_precision(const std::filesystem::path& file, const std::vector<AccuracySetting>& s, int reference);

}  // namespace rheomap
