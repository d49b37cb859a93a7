// rotlab (no subcommand): the window, on the GLFW host.
#pragma once

#include <string>
#include <vector>

namespace rotlab::app {

// Runs the window with ARGS (--state, --state-out, --frames, --screenshot, ...); returns the
// exit code. No display: one line suggesting `rotlab capture`, exit 1.
int runWindow(const std::vector<std::string>& args);

}  // namespace rotlab::app
