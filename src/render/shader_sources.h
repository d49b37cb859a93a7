// The shaders of shaders/, embedded at build time by src/embed_text.cmake (the web build's as
// GLSL ES 3.00).
#pragma once

#include "embedded_text.h"

#include <span>
#include <string_view>

namespace rotlab::render {

std::span<const EmbeddedText> embeddedShaders();

// The embedded text of shaders/`fileName`; std::runtime_error naming it when there is none.
std::string_view shaderSource(std::string_view fileName);

}  // namespace rotlab::render
