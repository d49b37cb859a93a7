// One text file embedded in the binary at build time by src/embed_text.cmake.
#pragma once

#include <string_view>

namespace rotlab {

struct EmbeddedText {
    std::string_view name;  // a shader's file name; a demo's name without ".json"
    std::string_view text;  // the file, byte for byte (a shader as the build adapted it)
};

}  // namespace rotlab
