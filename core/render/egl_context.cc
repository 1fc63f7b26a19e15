#include "core/render/egl_context.h"

#include <epoxy/egl.h>  // EGL through libepoxy too: <EGL/egl.h> clashes with <epoxy/gl.h>
#include <epoxy/gl.h>

#include <cstdlib>
#include <mutex>
#include <set>
#include <vector>

#include "core/util/check.h"
#include "core/util/errors.h"
#include "core/util/logging.h"

namespace ppc {
namespace {

const char* kHint =
    "; check that libegl1, libegl-mesa0 and libgl1-mesa-dri are installed (or the NVIDIA EGL driver "
    "and its /usr/share/glvnd/egl_vendor.d file), and rerun with EGL_LOG_LEVEL=debug for details";

std::string EglErrorString(EGLint error) {
  switch (error) {
    case EGL_NOT_INITIALIZED:
      return "EGL_NOT_INITIALIZED";
    case EGL_BAD_ACCESS:
      return "EGL_BAD_ACCESS";
    case EGL_BAD_ALLOC:
      return "EGL_BAD_ALLOC";
    case EGL_BAD_ATTRIBUTE:
      return "EGL_BAD_ATTRIBUTE";
    case EGL_BAD_CONFIG:
      return "EGL_BAD_CONFIG";
    case EGL_BAD_CONTEXT:
      return "EGL_BAD_CONTEXT";
    case EGL_BAD_DISPLAY:
      return "EGL_BAD_DISPLAY";
    case EGL_BAD_MATCH:
      return "EGL_BAD_MATCH";
    case EGL_BAD_PARAMETER:
      return "EGL_BAD_PARAMETER";
    default:
      return "EGL error " + std::to_string(error);
  }
}

[[noreturn]] void ThrowEgl(const std::string& what) {
  throw RenderError(what + " failed (" + EglErrorString(eglGetError()) + ")" + kHint);
}

bool HasExtension(const char* extensions, const std::string& name) {
  if (extensions == nullptr) return false;
  const std::string all = std::string(" ") + extensions + " ";
  return all.find(" " + name + " ") != std::string::npos;
}

template <typename F>
F LoadEglProc(const char* name) {
  return reinterpret_cast<F>(eglGetProcAddress(name));
}

// A hardware EGL device (NVIDIA CUDA device or a DRM device that is not Mesa's software device),
// or EGL_NO_DEVICE_EXT.
EGLDeviceEXT FindHardwareDevice() {
  const char* client = eglQueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS);
  if (!HasExtension(client, "EGL_EXT_device_enumeration") && !HasExtension(client, "EGL_EXT_device_base"))
    return EGL_NO_DEVICE_EXT;
  auto query_devices = LoadEglProc<PFNEGLQUERYDEVICESEXTPROC>("eglQueryDevicesEXT");
  auto query_string = LoadEglProc<PFNEGLQUERYDEVICESTRINGEXTPROC>("eglQueryDeviceStringEXT");
  if (query_devices == nullptr || query_string == nullptr) return EGL_NO_DEVICE_EXT;
  EGLDeviceEXT devices[16];
  EGLint count = 0;
  if (!query_devices(16, devices, &count)) return EGL_NO_DEVICE_EXT;
  EGLDeviceEXT drm = EGL_NO_DEVICE_EXT;
  for (EGLint i = 0; i < count; ++i) {
    const char* ext = query_string(devices[i], EGL_EXTENSIONS);
    if (HasExtension(ext, "EGL_NV_device_cuda")) return devices[i];
    if (drm == EGL_NO_DEVICE_EXT && HasExtension(ext, "EGL_EXT_device_drm") &&
        !HasExtension(ext, "EGL_MESA_device_software"))
      drm = devices[i];
  }
  return drm;
}

struct SharedDisplay {
  EGLDisplay display = EGL_NO_DISPLAY;
  std::string platform;
};

EGLDisplay InitializeDisplay(EGLenum platform, void* native) {
  auto get_platform_display = LoadEglProc<PFNEGLGETPLATFORMDISPLAYEXTPROC>("eglGetPlatformDisplayEXT");
  if (get_platform_display == nullptr)
    throw RenderError(std::string("eglGetPlatformDisplayEXT is not available (EGL_EXT_platform_base)") + kHint);
  EGLDisplay display = get_platform_display(platform, native, nullptr);
  if (display == EGL_NO_DISPLAY) return EGL_NO_DISPLAY;
  EGLint major = 0, minor = 0;
  if (!eglInitialize(display, &major, &minor)) return EGL_NO_DISPLAY;
  return display;
}

// The process-wide display, initialised once and kept for the life of the process (terminating it
// would destroy the contexts of other threads).
const SharedDisplay& GetSharedDisplay() {
  static std::mutex mutex;
  static SharedDisplay shared;
  std::lock_guard<std::mutex> lock(mutex);
  if (shared.display != EGL_NO_DISPLAY) return shared;
  const char* forced_env = std::getenv("PPC_EGL_PLATFORM");
  const std::string forced = forced_env ? forced_env : "";
  PPC_CHECK_MSG(forced.empty() || forced == "device" || forced == "surfaceless",
                "PPC_EGL_PLATFORM must be 'device' or 'surfaceless', got '" << forced << "'");
  if (forced != "surfaceless") {
    const EGLDeviceEXT device = FindHardwareDevice();
    if (device != EGL_NO_DEVICE_EXT) {
      shared.display = InitializeDisplay(EGL_PLATFORM_DEVICE_EXT, device);
      shared.platform = "device";
    }
    if (shared.display == EGL_NO_DISPLAY && forced == "device")
      throw RenderError(std::string("PPC_EGL_PLATFORM=device but no usable hardware EGL device") + kHint);
  }
  if (shared.display == EGL_NO_DISPLAY) {
    const char* client = eglQueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS);
    if (!HasExtension(client, "EGL_MESA_platform_surfaceless"))
      throw RenderError(std::string("no hardware EGL device and no EGL_MESA_platform_surfaceless") + kHint);
    shared.display = InitializeDisplay(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY);
    shared.platform = "surfaceless";
    if (shared.display == EGL_NO_DISPLAY) ThrowEgl("eglInitialize on the Mesa surfaceless platform");
  }
  return shared;
}

std::string GlString(GLenum name) {
  const GLubyte* s = glGetString(name);
  return s ? reinterpret_cast<const char*>(s) : "";
}

void LogRendererOnce(const std::string& platform, const std::string& renderer, const std::string& version) {
  static std::mutex mutex;
  static std::set<std::string> logged;
  std::lock_guard<std::mutex> lock(mutex);
  if (logged.insert(renderer).second)
    PPC_LOG_INFO("EGL platform {}: GL_RENDERER {}, GL_VERSION {}", platform, renderer, version);
}

}  // namespace

void EglContextOptions::Check() const {
  PPC_CHECK_GE(gl_major, 3);
  PPC_CHECK_GE(gl_minor, 0);
}

bool IsSoftwareRenderer(const std::string& gl_renderer) {
  for (const char* name : {"llvmpipe", "softpipe", "swrast", "Software Rasterizer"})
    if (gl_renderer.find(name) != std::string::npos) return true;
  return false;
}

struct EglContext::Impl {
  EGLDisplay display = EGL_NO_DISPLAY;
  EGLContext context = EGL_NO_CONTEXT;
};

EglContext::EglContext(const EglContextOptions& options) : impl_(std::make_unique<Impl>()) {
  options.Check();
  const SharedDisplay& shared = GetSharedDisplay();
  impl_->display = shared.display;
  platform_ = shared.platform;
  if (!eglBindAPI(EGL_OPENGL_API)) ThrowEgl("eglBindAPI(EGL_OPENGL_API)");
  const char* ext = eglQueryString(impl_->display, EGL_EXTENSIONS);
  if (!HasExtension(ext, "EGL_KHR_surfaceless_context"))
    throw RenderError("the EGL display lacks EGL_KHR_surfaceless_context (needed for FBO-only rendering)" +
                      std::string(kHint));
  EGLConfig config = EGL_NO_CONFIG_KHR;
  if (!HasExtension(ext, "EGL_KHR_no_config_context")) {
    const EGLint attribs[] = {EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT, EGL_SURFACE_TYPE, EGL_PBUFFER_BIT, EGL_NONE};
    EGLint n = 0;
    if (!eglChooseConfig(impl_->display, attribs, &config, 1, &n) || n < 1)
      ThrowEgl("eglChooseConfig (desktop OpenGL, pbuffer)");
  }
  const EGLint context_attribs[] = {EGL_CONTEXT_MAJOR_VERSION,
                                    options.gl_major,
                                    EGL_CONTEXT_MINOR_VERSION,
                                    options.gl_minor,
                                    EGL_CONTEXT_OPENGL_PROFILE_MASK,
                                    EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT,
                                    EGL_NONE};
  impl_->context = eglCreateContext(impl_->display, config, EGL_NO_CONTEXT, context_attribs);
  if (impl_->context == EGL_NO_CONTEXT)
    ThrowEgl("eglCreateContext (OpenGL " + std::to_string(options.gl_major) + "." + std::to_string(options.gl_minor) +
             " core profile)");
  MakeCurrent();
  gl_renderer_ = GlString(GL_RENDERER);
  gl_version_ = GlString(GL_VERSION);
  ReleaseCurrent();
  LogRendererOnce(platform_, gl_renderer_, gl_version_);
  if (options.require_gpu && IsSoftware()) {
    eglDestroyContext(impl_->display, impl_->context);
    throw RenderError("a GPU renderer was required (require_gpu) but EGL gave the software rasteriser '" +
                      gl_renderer_ + "' on the " + platform_ +
                      " platform; is the NVIDIA driver's EGL library installed and the GPU visible "
                      "(nvidia-smi)? Set require_gpu: false to render on the CPU");
  }
}

EglContext::~EglContext() {
  if (impl_->context == EGL_NO_CONTEXT) return;
  try {
    ReleaseCurrent();
  } catch (const RenderError& e) {  // a destructor must not throw (std::terminate)
    PPC_LOG_ERROR("{}", e.what());
  }
  eglDestroyContext(impl_->display, impl_->context);
}

bool EglContext::IsCurrent() const {
  eglBindAPI(EGL_OPENGL_API);
  return eglGetCurrentContext() == impl_->context;
}

void EglContext::MakeCurrent() {
  if (IsCurrent()) return;
  if (!eglMakeCurrent(impl_->display, EGL_NO_SURFACE, EGL_NO_SURFACE, impl_->context))
    ThrowEgl("eglMakeCurrent (is this context current in another thread? use one per thread)");
}

void EglContext::ReleaseCurrent() {
  if (!IsCurrent()) return;
  if (!eglMakeCurrent(impl_->display, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT))
    ThrowEgl("eglMakeCurrent(EGL_NO_CONTEXT)");
}

bool EglContext::IsSoftware() const { return IsSoftwareRenderer(gl_renderer_); }

void ReleaseEglThread() { eglReleaseThread(); }

}  // namespace ppc
