// rotlab capture: the window's frames rendered headless with OSMesa, to PNG (the capture work
// owns the implementation).
#pragma once

#include <string>
#include <vector>

namespace rotlab::app {

// Runs `rotlab capture ARGS...`; returns the exit code.
int runCapture(const std::vector<std::string>& args);

}  // namespace rotlab::app
