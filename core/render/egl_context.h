// A headless OpenGL 3.3+ core-profile context through EGL, without a display server:
// `eglGetPlatformDisplayEXT` on the EGL device platform (EGL_PLATFORM_DEVICE_EXT) when a hardware
// device (NVIDIA, or a DRM device) is present, else Mesa's surfaceless platform
// (EGL_PLATFORM_SURFACELESS_MESA, llvmpipe on CPU-only machines). The context has no surface;
// renderers draw into their own framebuffer objects. `eglGetDisplay(EGL_DEFAULT_DISPLAY)` is never
// used (it needs X or Wayland). Environment: PPC_EGL_PLATFORM=surfaceless|device forces a platform.
//
// Threading: an EGL context is current in at most one thread at a time. Use one EglContext per thread
// (create it in that thread, after any fork), or make it current with `MakeCurrent` / release it with
// `ReleaseCurrent` around each use, as Renderer does.
#pragma once

#include <memory>
#include <string>

namespace ppc {

struct EglContextOptions {
  bool require_gpu = false;        // throw RenderError if the GL renderer is a software rasteriser
  int gl_major = 3, gl_minor = 3;  // desktop OpenGL core profile version asked for
  void Check() const;
};

class EglContext {
 public:
  // Creates the display (shared per process, initialised once) and a core-profile context, makes it
  // current to read GL_RENDERER (logged once per renderer string), and releases it again.
  // Throws RenderError with a hint when EGL or the context cannot be set up, or when
  // `options.require_gpu` and the renderer is llvmpipe/softpipe/swrast.
  explicit EglContext(const EglContextOptions& options = {});
  ~EglContext();
  EglContext(const EglContext&) = delete;
  EglContext& operator=(const EglContext&) = delete;

  // Makes the context current in the calling thread (no-op if it already is). Throws RenderError
  // if it is current in another thread.
  void MakeCurrent();
  // Releases the context from the calling thread if it is current there.
  void ReleaseCurrent();
  // True if this context is current in the calling thread.
  bool IsCurrent() const;

  // GL_RENDERER / GL_VERSION strings, e.g. "llvmpipe (LLVM 15.0.6, 256 bits)".
  const std::string& gl_renderer() const { return gl_renderer_; }
  const std::string& gl_version() const { return gl_version_; }
  // "device" or "surfaceless": the EGL platform the display was obtained from.
  const std::string& platform() const { return platform_; }
  // True for Mesa's software rasterisers (llvmpipe, softpipe, swrast).
  bool IsSoftware() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  std::string gl_renderer_, gl_version_, platform_;
};

// True if `gl_renderer` names a software rasteriser (llvmpipe, softpipe, swrast).
bool IsSoftwareRenderer(const std::string& gl_renderer);

// Frees the calling thread's EGL state (eglReleaseThread): call it at the end of a thread that
// rendered, after its contexts are gone, so the driver's per-thread state is not left to thread exit.
void ReleaseEglThread();

}  // namespace ppc
