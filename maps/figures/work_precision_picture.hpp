#pragma once
// The accuracy study's picture: error in psi and in the packing-fraction profile against run time,
// one curve per knob through the reference's neighbours, the rest grey, the reference's twin green.
#include <filesystem>
#include <string>
#include <vector>

#include "maps/analysis/accuracy.hpp"

namespace rheomap {

// `point`: the drive the study is at, for the titles ("A = 5 mm, f = 60 Hz"); the rule's tolerance
// and the bed-to-bed spread drawn as lines on the psi panel; a setting whose phase differs from
// the reference's marked.
void draw_work_precision(const std::filesystem::path& file, const std::vector<AccuracySetting>& s, int reference,
                         const std::string& point, const AccuracyRule& rule);

}  // namespace rheomap
