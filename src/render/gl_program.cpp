#include "gl_program.hpp"

#include <algorithm>
#include <vector>

namespace rigforge::render_detail {

namespace {

std::string shaderLog(GLuint shader) {
  GLint length = 0;
  glGetShaderiv(shader, GL_INFO_LOG_LENGTH, &length);
  std::vector<char> log(static_cast<size_t>(std::max(length, 1)), '\0');
  glGetShaderInfoLog(shader, length, nullptr, log.data());
  return log.data();
}

Result<GLuint> compile(const char* name, GLenum stage, const char* source) {
  const GLuint shader = glCreateShader(stage);
  glShaderSource(shader, 1, &source, nullptr);
  glCompileShader(shader);
  GLint compiled = GL_FALSE;
  glGetShaderiv(shader, GL_COMPILE_STATUS, &compiled);
  if (compiled == GL_TRUE) return shader;
  const std::string log = shaderLog(shader);
  glDeleteShader(shader);
  const char* stageName = stage == GL_VERTEX_SHADER     ? "vertex"
                          : stage == GL_GEOMETRY_SHADER ? "geometry"
                                                        : "fragment";
  return makeError(ErrorCode::kUnsupported, std::string("expected the ") + name + " " + stageName +
                                                " shader to compile, found: " + log);
}

}  // namespace

Result<GLuint> buildProgram(const char* name, const char* vertexSource, const char* geometrySource,
                            const char* fragmentSource) {
  std::vector<GLuint> shaders;
  const auto cleanUp = [&] {
    for (GLuint shader : shaders) glDeleteShader(shader);
  };
  for (auto [stage, source] :
       {std::pair{GL_VERTEX_SHADER, vertexSource}, std::pair{GL_GEOMETRY_SHADER, geometrySource},
        std::pair{GL_FRAGMENT_SHADER, fragmentSource}}) {
    if (source == nullptr) continue;
    Result<GLuint> shader = compile(name, stage, source);
    if (!shader) {
      cleanUp();
      return shader.error();
    }
    shaders.push_back(*shader);
  }
  const GLuint program = glCreateProgram();
  for (GLuint shader : shaders) glAttachShader(program, shader);
  glLinkProgram(program);
  cleanUp();
  GLint linked = GL_FALSE;
  glGetProgramiv(program, GL_LINK_STATUS, &linked);
  if (linked == GL_TRUE) return program;
  GLint length = 0;
  glGetProgramiv(program, GL_INFO_LOG_LENGTH, &length);
  std::vector<char> log(static_cast<size_t>(std::max(length, 1)), '\0');
  glGetProgramInfoLog(program, length, nullptr, log.data());
  glDeleteProgram(program);
  return makeError(ErrorCode::kUnsupported,
                   std::string("expected the ") + name + " shaders to link, found: " + log.data());
}

}  // namespace rigforge::render_detail
