// The command line of the window (`rotlab [options]`), parsed and checked against one table
// (app/cli/options.h) before any file is read or the window opens.
#pragma once

#include "app/files/keys_csv.h"

#include <optional>
#include <string>
#include <vector>

namespace rotlab::app {

struct WindowOptions {
    std::optional<std::string> statePath;
    std::optional<std::string> demo;  // a built-in demo's name or a demo file (app/files/demo.h)
    std::optional<std::string> stateOutPath;
    std::optional<std::string> screenshotPath;  // a .png (or a device or FIFO)
    std::optional<int> frames;  // render this many frames, then exit 0
    std::optional<std::string> keysPath;  // --keys FILE.csv (app/files/keys_csv.h)
    bool fixFlips = false;                // --fix-flips, with --keys
    KeysFormat keysFormat = KeysFormat::Auto;  // --keys-format, with --keys
    std::size_t every = 1;                     // --every N, with --keys
};

// The window's ARGS → its options; UsageError naming the flag for a bad value, an unknown or
// repeated option, --state with --demo, --fix-flips without --keys, or a --screenshot
// whose extension is not .png (the window writes PNG only).
WindowOptions parseWindowOptions(const std::vector<std::string>& args);

}  // namespace rotlab::app
