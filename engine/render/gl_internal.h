#pragma once
// The OpenGL 3.3 core API, for .cc files only: prototypes from the Khronos core header, resolved
// by glvnd's libOpenGL (which dispatches to the EGL context current on the thread).
#ifndef GL_GLEXT_PROTOTYPES
#define GL_GLEXT_PROTOTYPES 1
#endif
#include <GL/glcorearb.h>
