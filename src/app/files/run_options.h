// The options the window (`rotlab`) and `rotlab capture` share, with one meaning and one
// wording: where the state comes from (--state, --demo), the key file and how it is read
// (--keys, --fix-flips, --keys-format, --every) and where the state goes at the end
// (--state-out). Each command puts these rows in its own table (app/cli/options.h).
#pragma once

#include "app/cli/options.h"
#include "app/files/keys_csv.h"

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace rotlab::app {

struct RunOptions {
    std::optional<std::string> statePath;      // --state FILE (app/files/state_file.h)
    std::optional<std::string> demo;           // --demo NAME|FILE.json (app/files/demo.h)
    std::optional<std::string> stateOutPath;   // --state-out FILE
    std::optional<std::string> keysPath;       // --keys FILE (app/files/keys_csv.h)
    bool fixFlips = false;                     // --fix-flips, with --keys
    KeysFormat keysFormat = KeysFormat::Auto;  // --keys-format F, with --keys
    std::size_t every = 1;                     // --every N, with --keys
};

// The rows storing into `run`; a bad value is refused as "<command> --every: ...".
std::vector<OptionRow> runOptionRows(std::string_view command, RunOptions& run);
// --state with --demo: "<command>: --state and --demo exclude each other (a demo is a whole
// state)" ("--state and ..." for a table without a command).
std::vector<OptionConflict> runOptionConflicts(std::string_view command);
// After the table has run: --fix-flips, --keys-format or --every without --keys is refused
// ("<command> --fix-flips: only with --keys FILE.csv", "... --every: only with --keys FILE").
void checkRunOptions(std::string_view command, const GivenOptions& given, const RunOptions& run);

// The state a run starts from: the --state file, else the --demo, else the defaults; then the
// --keys file's rows as its keys (loadKeysIntoState). UsageError (exit 2) for a bad file.
sandbox::AppState loadRunState(const RunOptions& run);

}  // namespace rotlab::app
