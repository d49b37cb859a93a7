// The GLSL sources of shaders/, embedded in the binary at build time (embed_shaders.cmake).
#pragma once

#include <string_view>

namespace rotlab::render {

// The text of shaders/<fileName> (e.g. "lit.vert"). Throws std::runtime_error for an unknown
// name.
std::string_view shaderSource(std::string_view fileName);

}  // namespace rotlab::render
