#pragma once
// Drawing a run's pictures: bad input (run.h5, fields.h5, the GL backend) is a message and exit 2.
#include <cstdio>

#include "render/headless_context.hpp"
#include "sim/h5.hpp"

namespace rheomap {

template <class Draw>
int exit_code_of_drawing(Draw&& draw) {
  try {
    draw();
  } catch (const h5::Error& e) {
    std::fprintf(stderr, "rheomap render: %s\n", e.what());
    return 2;
  } catch (const render::RenderError& e) {
    std::fprintf(stderr, "rheomap render: %s\n", e.what());
    return 2;
  }
  return 0;
}

}  // namespace rheomap
