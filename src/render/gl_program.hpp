#pragma once

#include <string>

#include "gl.hpp"
#include "rigforge/core/result.hpp"

namespace rigforge::render_detail {

// Compiles and links a program from a vertex, an optional geometry and a fragment shader. The error carries
// the driver's compile or link log and which stage failed.
Result<GLuint> buildProgram(const char* name, const char* vertexSource, const char* geometrySource,
                            const char* fragmentSource);

}  // namespace rigforge::render_detail
