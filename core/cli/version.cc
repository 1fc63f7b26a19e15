#include "core/cli/version.h"

#include <fmt/format.h>
#include <torch/version.h>
#include <opencv2/core/version.hpp>

#include <exception>

#include "core/render/egl_context.h"
#include "ppc_git_version.h"

namespace ppc {

std::string GitDescribe() { return PPC_GIT_DESCRIBE; }

std::string VersionReport(const std::string& tool) {
  std::string gl;
  try {
    const EglContext context;
    gl =
        fmt::format("{} ({} EGL platform), OpenGL {}", context.gl_renderer(), context.platform(), context.gl_version());
  } catch (const std::exception& e) {
    gl = fmt::format("unavailable ({})", e.what());
  }
  return fmt::format("{} {}\nlibtorch {} (headers)\nOpenCV {}\nGL {}\n", tool, GitDescribe(), TORCH_VERSION, CV_VERSION,
                     gl);
}

}  // namespace ppc
