#pragma once

// The OpenGL 3.3 core declarations of the render layer: glcorearb.h with prototypes, resolved by GLVND's
// libOpenGL at link time (no loader).
#define GL_GLEXT_PROTOTYPES 1
#include <GL/glcorearb.h>
