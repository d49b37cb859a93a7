// The command line of the window (`rotlab [options]`), parsed and checked against one table
// (app/cli/options.h) before any file is read or the window opens.
#pragma once

#include "app/files/run_options.h"

#include <optional>
#include <string>
#include <vector>

namespace rotlab::app {

// The run options (--state, --demo, --keys and how it is read, --state-out) as capture's.
struct WindowOptions : RunOptions {
    std::optional<std::string> screenshotPath;  // a .png (or a device or FIFO)
    std::optional<int> frames;  // render this many frames, then exit 0
};

// The window's ARGS → its options; UsageError naming the flag for a bad value, an unknown or
// repeated option, --state with --demo, --fix-flips without --keys, or a --screenshot
// whose extension is not .png (the window writes PNG only).
WindowOptions parseWindowOptions(const std::vector<std::string>& args);

}  // namespace rotlab::app
