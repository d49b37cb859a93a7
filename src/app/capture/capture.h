// rotlab capture: the window's frames rendered headless with OSMesa, to PNG or an animation.
#pragma once

#include <string>
#include <vector>

namespace rotlab::app {

// Runs `rotlab capture ARGS...`; returns the exit code.
int runCapture(const std::vector<std::string>& args);

}  // namespace rotlab::app
