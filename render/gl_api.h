#pragma once
// The GL entry points: OSMesa exports every gl* function itself, so prototypes are enough and
// no loader is needed (rendering-stack.md 1). Never link libGL next to it (that is glvnd/GLX).

#ifndef GL_GLEXT_PROTOTYPES
#define GL_GLEXT_PROTOTYPES 1
#endif
#include <GL/gl.h>
#include <GL/glext.h>
