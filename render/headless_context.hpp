#pragma once
// A Mesa OpenGL context with no display: EGL surfaceless (default) or OSMesa. The one place
// that knows how Debian's X-only VTK 9.1 is made to render headless (shared/notes/headless-stack.md).
#include <memory>
#include <stdexcept>
#include <string>

class vtkGenericOpenGLRenderWindow;

namespace rheomap::render {

enum class GlBackend { Egl, OsMesa };

struct RenderError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

GlBackend parse_backend(const std::string& name);  // "egl" | "osmesa"; throws RenderError

class HeadlessContext {
 public:
  HeadlessContext(GlBackend backend, int width, int height);
  ~HeadlessContext();
  HeadlessContext(const HeadlessContext&) = delete;
  HeadlessContext& operator=(const HeadlessContext&) = delete;

  // A VTK window that renders into this context (made current, sized, offscreen).
  vtkGenericOpenGLRenderWindow* window() const;
  int width() const;
  int height() const;
  GlBackend backend() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace rheomap::render
