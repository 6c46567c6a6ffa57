#pragma once
// The scene renderer's two GLSL programs (OpenGL 3.3 core): the lit main pass (Lambert with sky
// ambient, fog, the ground's grid) and the planar-shadow pass. Each returns the linked program,
// or 0 with the compiler's and linker's messages appended to `log`. Needs a current context.
#include <string>

#include "engine/render/gl_internal.h"

namespace ukemi {

GLuint BuildMainProgram(std::string* log);
GLuint BuildShadowProgram(std::string* log);

}  // namespace ukemi
