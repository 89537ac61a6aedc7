#pragma once
// H.264 MP4 (yuv420p, faststart: plays in a browser) from RGB frames, encoded by ffmpeg in a
// second process, so it runs on the other core while this one renders.
#include <cstdio>
#include <string>

#include "render/image.hpp"

namespace rheomap::render {

class MovieWriter {
 public:
  MovieWriter(const std::string& path, int width, int height, double frames_per_s);
  ~MovieWriter();
  void add(const Image& frame);
  void close();  // waits for ffmpeg; throws RenderError if it failed
  long frames() const { return frames_; }

 private:
  std::string path_, tmp_;
  int w_, h_;
  FILE* pipe_ = nullptr;
  long frames_ = 0;
};

}  // namespace rheomap::render
