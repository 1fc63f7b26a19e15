// RAII owners of OpenGL object names (buffers, vertex arrays, framebuffers, renderbuffers, shaders,
// programs). Internal to core/render: include only where <epoxy/gl.h> is wanted. An object must be
// destroyed while the context that created it is current in the calling thread.
#pragma once

#include <epoxy/gl.h>

#include <string>
#include <utility>

namespace ppc::gl {

// Owns one GL name and deletes it with `deleter` (a plain function, e.g. a captureless lambda).
class Object {
 public:
  using Deleter = void (*)(GLuint);
  Object() = default;
  Object(GLuint id, Deleter deleter) : id_(id), deleter_(deleter) {}
  ~Object() { Reset(); }
  Object(Object&& other) noexcept : id_(std::exchange(other.id_, 0)), deleter_(other.deleter_) {}
  Object& operator=(Object&& other) noexcept {
    if (this != &other) {
      Reset();
      id_ = std::exchange(other.id_, 0);
      deleter_ = other.deleter_;
    }
    return *this;
  }
  Object(const Object&) = delete;
  Object& operator=(const Object&) = delete;

  GLuint id() const { return id_; }
  explicit operator bool() const { return id_ != 0; }
  void Reset() {
    if (id_ != 0 && deleter_ != nullptr) deleter_(id_);
    id_ = 0;
  }

 private:
  GLuint id_ = 0;
  Deleter deleter_ = nullptr;
};

Object MakeBuffer();
Object MakeVertexArray();
Object MakeFramebuffer();
Object MakeRenderbuffer();
// Compiles and links a vertex + fragment program; RenderError with the info log on failure.
Object MakeProgram(const char* vertex_source, const char* fragment_source);

// Throws RenderError naming `where` and the GL error if glGetError reports one.
void CheckGlError(const std::string& where);

}  // namespace ppc::gl
