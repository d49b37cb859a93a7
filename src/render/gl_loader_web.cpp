// render::loadGl for the web build: WebGL 2's functions are linked by emscripten, so there is
// nothing to load; it checks that a WebGL context is current.
#include "render/gl.h"
#include "render/gl_context.h"

#include <emscripten/html5_webgl.h>

namespace rotlab::render {

bool loadGl(GetProcAddress) { return emscripten_webgl_get_current_context() != 0; }

}  // namespace rotlab::render
