// The demo files, embedded at build time from demos/ by src/embed_text.cmake, in the menu
// order of demos/demos.txt.
#pragma once

#include "embedded_text.h"

#include <span>

namespace rotlab::app {

std::span<const EmbeddedText> embeddedDemos();

}  // namespace rotlab::app
