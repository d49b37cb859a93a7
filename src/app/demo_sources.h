// The demo files, embedded at build time from demos/ by src/app/embed_demos.cmake, in the
// menu order of demos/demos.txt.
#pragma once

#include <span>
#include <string_view>

namespace rotlab::app {

struct EmbeddedDemo {
    std::string_view name;  // the file's name without ".json"
    std::string_view text;  // the file, byte for byte
};

std::span<const EmbeddedDemo> embeddedDemos();

}  // namespace rotlab::app
