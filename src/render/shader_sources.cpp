#include "render/shader_sources.h"

#include <stdexcept>
#include <string>

namespace rotlab::render {

std::string_view shaderSource(std::string_view fileName) {
    for (const EmbeddedText& shader : embeddedShaders()) {
        if (shader.name == fileName) return shader.text;
    }
    throw std::runtime_error("no shader named " + std::string(fileName) + " in shaders/");
}

}  // namespace rotlab::render
