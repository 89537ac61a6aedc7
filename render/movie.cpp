#include "render/movie.hpp"

#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>

#include "render/headless_context.hpp"

namespace rheomap::render {

MovieWriter::MovieWriter(const std::string& path, int w, int h, double fps) : path_(path), w_(w), h_(h) {
  if (w % 2 || h % 2) throw RenderError("--size: a movie needs an even width and height (yuv420p)");
  tmp_ = path + ".tmp" + std::to_string(::getpid()) + ".mp4";
  char cmd[1024];
  std::snprintf(cmd, sizeof cmd,
                "ffmpeg -y -loglevel error -f rawvideo -pix_fmt rgb24 -s %dx%d -r %.6g -i - -vf vflip "
                "-c:v libx264 -preset veryfast -crf 20 -pix_fmt yuv420p -movflags +faststart '%s'",
                w, h, fps, tmp_.c_str());
  pipe_ = ::popen(cmd, "w");
  if (!pipe_) throw RenderError("cannot start ffmpeg (apt-get install ffmpeg)");
}

MovieWriter::~MovieWriter() {
  if (pipe_) {
    ::pclose(pipe_);
    std::error_code ec;
    std::filesystem::remove(tmp_, ec);
  }
}

void MovieWriter::add(const Image& f) {
  if (f.width != w_ || f.height != h_) throw RenderError("movie frame of the wrong size");
  if (std::fwrite(f.rgb.data(), 1, f.rgb.size(), pipe_) != f.rgb.size()) throw RenderError("ffmpeg stopped taking frames");
  ++frames_;
}

void MovieWriter::close() {
  const int status = ::pclose(pipe_);
  pipe_ = nullptr;
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) throw RenderError(path_ + ": ffmpeg failed to encode the movie");
  std::filesystem::rename(tmp_, path_);
}

}  // namespace rheomap::render
