// The seam between the render layer and whatever owns the GL context.
//
// A host (the GLFW window, the OSMesa buffer, the page's canvas) creates a context and gives
// the render layer one thing: a way to look GL functions up in *that* context. Every GL call
// rotlab makes — ours and Dear ImGui's OpenGL3 backend — goes through the one loader this
// fills (glad, generated at build time), so one binary serves both native hosts and
// libOSMesa's own exported gl* symbols never shadow libGL's.
#pragma once

namespace rotlab::render {

using GlProc = void (*)();
using GetProcAddress = GlProc (*)(const char* name);

// Loads the GL 3.3 core entry points of the current context through `getProcAddress`.
// Returns false (and leaves GL unusable) when the context is missing or too old.
bool loadGl(GetProcAddress getProcAddress);

}  // namespace rotlab::render
