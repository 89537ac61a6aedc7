#pragma once
#include <string>

namespace rheomap {
// DIR/fields.h5 -> DIR/fields/*.png. Returns the exit code (2: no fields.h5, with a message).
int draw_fields(const std::string& dir, const std::string& gl, int width, int height, bool quiet);
}  // namespace rheomap
