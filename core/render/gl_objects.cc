#include "core/render/gl_objects.h"

#include <vector>

#include "core/util/errors.h"

namespace ppc::gl {

Object MakeBuffer() {
  GLuint id = 0;
  glGenBuffers(1, &id);
  return Object(id, [](GLuint i) { glDeleteBuffers(1, &i); });
}

Object MakeVertexArray() {
  GLuint id = 0;
  glGenVertexArrays(1, &id);
  return Object(id, [](GLuint i) { glDeleteVertexArrays(1, &i); });
}

Object MakeFramebuffer() {
  GLuint id = 0;
  glGenFramebuffers(1, &id);
  return Object(id, [](GLuint i) { glDeleteFramebuffers(1, &i); });
}

Object MakeRenderbuffer() {
  GLuint id = 0;
  glGenRenderbuffers(1, &id);
  return Object(id, [](GLuint i) { glDeleteRenderbuffers(1, &i); });
}

namespace {

Object CompileShader(GLenum type, const char* source) {
  Object shader(glCreateShader(type), [](GLuint i) { glDeleteShader(i); });
  glShaderSource(shader.id(), 1, &source, nullptr);
  glCompileShader(shader.id());
  GLint ok = 0;
  glGetShaderiv(shader.id(), GL_COMPILE_STATUS, &ok);
  if (!ok) {
    GLint length = 0;
    glGetShaderiv(shader.id(), GL_INFO_LOG_LENGTH, &length);
    std::vector<char> log(static_cast<size_t>(length) + 1, '\0');
    glGetShaderInfoLog(shader.id(), length, nullptr, log.data());
    throw RenderError(std::string(type == GL_VERTEX_SHADER ? "vertex" : "fragment") +
                      " shader does not compile: " + log.data());
  }
  return shader;
}

}  // namespace

Object MakeProgram(const char* vertex_source, const char* fragment_source) {
  const Object vs = CompileShader(GL_VERTEX_SHADER, vertex_source);
  const Object fs = CompileShader(GL_FRAGMENT_SHADER, fragment_source);
  Object program(glCreateProgram(), [](GLuint i) { glDeleteProgram(i); });
  glAttachShader(program.id(), vs.id());
  glAttachShader(program.id(), fs.id());
  glLinkProgram(program.id());
  GLint ok = 0;
  glGetProgramiv(program.id(), GL_LINK_STATUS, &ok);
  if (!ok) {
    GLint length = 0;
    glGetProgramiv(program.id(), GL_INFO_LOG_LENGTH, &length);
    std::vector<char> log(static_cast<size_t>(length) + 1, '\0');
    glGetProgramInfoLog(program.id(), length, nullptr, log.data());
    throw RenderError(std::string("shader program does not link: ") + log.data());
  }
  glDetachShader(program.id(), vs.id());
  glDetachShader(program.id(), fs.id());
  return program;
}

void CheckGlError(const std::string& where) {
  const GLenum error = glGetError();
  if (error != GL_NO_ERROR)
    throw RenderError("OpenGL error 0x" + [&] {
      char buf[16];
      std::snprintf(buf, sizeof(buf), "%04x", error);
      return std::string(buf);
    }() + " in " + where);
}

}  // namespace ppc::gl
