// The one way rotlab includes OpenGL: glad's generated GL 3.3 core header. Every gl* name it
// declares is a macro for a function pointer (glad_glClear, ...) that render::loadGl fills
// from the current context, so no code links against libGL's or libOSMesa's exported gl*.
// The web build (emscripten, app/hosts/host_web.cpp) compiles the same code against WebGL 2's
// OpenGL ES 3.0 header instead: there the gl* functions are linked and loadGl only checks.
#pragma once

#ifdef __EMSCRIPTEN__
#include <GLES3/gl3.h>
#else
#include <glad/gl.h>
#endif

namespace rotlab::render {

// The version line of the GLSL the context takes (Dear ImGui's backend is told the same);
// shaders/ are written for the first and the web build's embedding swaps it for the second.
#ifdef __EMSCRIPTEN__
inline constexpr const char* kGlslVersion = "#version 300 es";
#else
inline constexpr const char* kGlslVersion = "#version 330 core";
#endif

}  // namespace rotlab::render
