#include "render/headless_context.hpp"

#include <EGL/egl.h>
#include <EGL/eglext.h>
#include <GL/osmesa.h>
#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkSmartPointer.h>

#include <vector>

namespace rheomap::render {

namespace {
GlBackend g_active = GlBackend::Egl;  // which backend GLEW's lookups go to
}  // namespace

// GLEW resolves every GL function through glXGetProcAddressARB; there is no GLX here, so the
// executable exports its own and sends the lookup to the backend in use.
extern "C" __attribute__((visibility("default"))) void (*glXGetProcAddressARB(const unsigned char* name))() {
  const char* n = reinterpret_cast<const char*>(name);
  if (g_active == GlBackend::OsMesa) return reinterpret_cast<void (*)()>(OSMesaGetProcAddress(n));
  return reinterpret_cast<void (*)()>(eglGetProcAddress(n));
}

// glewInit() ends with glxewInit(), which fails without an X display and makes VTK log an error
// on every frame; there is no GLX to initialise.
extern "C" __attribute__((visibility("default"))) unsigned int glxewInit() { return 0; }

GlBackend parse_backend(const std::string& name) {
  if (name == "egl") return GlBackend::Egl;
  if (name == "osmesa") return GlBackend::OsMesa;
  throw RenderError("--gl: expected egl or osmesa, got \"" + name + "\"");
}

struct HeadlessContext::Impl {
  GlBackend backend;
  int w, h;
  EGLDisplay dpy = EGL_NO_DISPLAY;
  EGLSurface surface = EGL_NO_SURFACE;
  EGLContext egl_ctx = EGL_NO_CONTEXT;
  OSMesaContext os_ctx = nullptr;
  std::vector<unsigned char> os_buffer;
  vtkSmartPointer<vtkGenericOpenGLRenderWindow> win;

  void make_egl() {
    auto get_display = reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(eglGetProcAddress("eglGetPlatformDisplayEXT"));
    if (!get_display) throw RenderError("EGL: eglGetPlatformDisplayEXT is missing (install libegl-mesa0)");
    dpy = get_display(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
    EGLint major = 0, minor = 0;
    if (dpy == EGL_NO_DISPLAY || !eglInitialize(dpy, &major, &minor))
      throw RenderError("EGL: no surfaceless Mesa display (install libegl-mesa0 libgl1-mesa-dri)");
    const EGLint config_attr[] = {EGL_SURFACE_TYPE,
                                  EGL_PBUFFER_BIT,
                                  EGL_RED_SIZE,
                                  8,
                                  EGL_GREEN_SIZE,
                                  8,
                                  EGL_BLUE_SIZE,
                                  8,
                                  EGL_ALPHA_SIZE,
                                  8,
                                  EGL_DEPTH_SIZE,
                                  24,
                                  EGL_RENDERABLE_TYPE,
                                  EGL_OPENGL_BIT,
                                  EGL_NONE};
    EGLConfig config;
    EGLint n = 0;
    if (!eglChooseConfig(dpy, config_attr, &config, 1, &n) || n < 1) throw RenderError("EGL: no RGBA8 pbuffer config");
    const EGLint pb_attr[] = {EGL_WIDTH, w, EGL_HEIGHT, h, EGL_NONE};
    surface = eglCreatePbufferSurface(dpy, config, pb_attr);
    eglBindAPI(EGL_OPENGL_API);
    const EGLint ctx_attr[] = {
        EGL_CONTEXT_MAJOR_VERSION,           3,       EGL_CONTEXT_MINOR_VERSION, 2, EGL_CONTEXT_OPENGL_PROFILE_MASK,
        EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT, EGL_NONE};
    egl_ctx = eglCreateContext(dpy, config, EGL_NO_CONTEXT, ctx_attr);
    if (surface == EGL_NO_SURFACE || egl_ctx == EGL_NO_CONTEXT || !eglMakeCurrent(dpy, surface, surface, egl_ctx))
      throw RenderError("EGL: cannot create an OpenGL 3.2 core context");
  }

  void make_osmesa() {
    const int attr[] = {OSMESA_FORMAT,
                        OSMESA_RGBA,
                        OSMESA_DEPTH_BITS,
                        24,
                        OSMESA_STENCIL_BITS,
                        8,
                        OSMESA_PROFILE,
                        OSMESA_CORE_PROFILE,
                        OSMESA_CONTEXT_MAJOR_VERSION,
                        3,
                        OSMESA_CONTEXT_MINOR_VERSION,
                        2,
                        0};
    os_ctx = OSMesaCreateContextAttribs(attr, nullptr);
    if (!os_ctx) throw RenderError("OSMesa: cannot create an OpenGL 3.2 core context (install libosmesa6)");
    os_buffer.assign(static_cast<std::size_t>(w) * h * 4, 0);
    if (!OSMesaMakeCurrent(os_ctx, os_buffer.data(), 0x1401 /* GL_UNSIGNED_BYTE */, w, h))
      throw RenderError("OSMesa: cannot make the context current");
  }
};

HeadlessContext::HeadlessContext(GlBackend backend, int width, int height) : impl_(std::make_unique<Impl>()) {
  if (width < 16 || height < 16 || width > 8192 || height > 8192)
    throw RenderError("--size: " + std::to_string(width) + "x" + std::to_string(height) + " is outside 16..8192");
  impl_->backend = backend;
  impl_->w = width;
  impl_->h = height;
  g_active = backend;
  if (backend == GlBackend::Egl)
    impl_->make_egl();
  else
    impl_->make_osmesa();
  auto win = vtkSmartPointer<vtkGenericOpenGLRenderWindow>::New();
  win->SetIsDirect(1);
  win->SetSupportsOpenGL(1);
  win->SetOwnContext(0);
  win->SetMapped(1);
  win->SetOffScreenRendering(1);
  win->SetSize(width, height);
  win->SetIsCurrent(true);
  win->SetReadyForRendering(true);
  win->SetMultiSamples(0);
  impl_->win = win;
}

HeadlessContext::~HeadlessContext() {
  impl_->win = nullptr;  // VTK releases its GL objects while the context is still alive
  if (impl_->egl_ctx != EGL_NO_CONTEXT) {
    eglMakeCurrent(impl_->dpy, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
    eglDestroyContext(impl_->dpy, impl_->egl_ctx);
    eglDestroySurface(impl_->dpy, impl_->surface);
    eglTerminate(impl_->dpy);
  }
  if (impl_->os_ctx) OSMesaDestroyContext(impl_->os_ctx);
}

vtkGenericOpenGLRenderWindow* HeadlessContext::window() const { return impl_->win; }
int HeadlessContext::width() const { return impl_->w; }
int HeadlessContext::height() const { return impl_->h; }
GlBackend HeadlessContext::backend() const { return impl_->backend; }

}  // namespace rheomap::render
