// What --version prints: ppc's git describe (taken at build time), the libtorch and OpenCV versions
// it was compiled against, and the OpenGL renderer and version an EGL context reports at run time
// (Mesa's version is part of GL_VERSION, e.g. "4.5 (Core Profile) Mesa 22.3.6").
#pragma once

#include <string>

namespace ppc {

// `git describe --always --dirty --tags` of the source tree at build time ("unknown" outside git).
std::string GitDescribe();

// Multi-line version report of `tool`; creates (and drops) an EGL context to read the GL strings,
// and says "unavailable (reason)" when that fails.
std::string VersionReport(const std::string& tool);

}  // namespace ppc
