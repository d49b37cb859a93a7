// The one way rotlab includes OpenGL: glad's generated GL 3.3 core header. Every gl* name it
// declares is a macro for a function pointer (glad_glClear, ...) that render::loadGl fills
// from the current context, so no code links against libGL's or libOSMesa's exported gl*.
#pragma once

#include <glad/gl.h>
