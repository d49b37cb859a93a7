#include "app/files/run_options.h"

#include "app/cli/cli_args.h"
#include "app/files/demo.h"
#include "app/files/state_file.h"

namespace rotlab::app {

std::vector<OptionRow> runOptionRows(std::string_view command, RunOptions& run) {
    using V = const std::string&;
    const auto path = [](std::optional<std::string>& field) {
        return [&field](V, V text) { field = text; };
    };
    return {
        {"--state", {}, true, path(run.statePath)},
        {"--demo", {}, true, path(run.demo)},
        {"--state-out", {}, true, path(run.stateOutPath)},
        {"--keys", {}, true, path(run.keysPath)},
        {"--fix-flips", {}, false, [&run](V, V) { run.fixFlips = true; }},
        {"--keys-format", {}, true,
         [&run, command](V flag, V text) { run.keysFormat = parseKeysFormatOption(flagInMessage(command, flag), text); }},
        {"--every", {}, true,
         [&run, command](V flag, V text) { run.every = parseEveryOption(flagInMessage(command, flag), text); }},
    };
}

std::vector<OptionConflict> runOptionConflicts(std::string_view command) {
    const std::string prefix = command.empty() ? "" : std::string(command) + ": ";
    return {{"--state", "--demo", prefix + "--state and --demo exclude each other (a demo is a whole state)"}};
}

void checkRunOptions(std::string_view command, const GivenOptions& given, const RunOptions& run) {
    if (run.keysPath) return;
    if (run.fixFlips) throw UsageError(flagInMessage(command, "--fix-flips") + ": only with --keys FILE.csv");
    for (std::string_view flag : {"--keys-format", "--every"})
        if (given.contains(flag)) throw UsageError(flagInMessage(command, flag) + ": only with --keys FILE");
}

sandbox::AppState loadRunState(const RunOptions& run) {
    sandbox::AppState state = run.statePath ? loadStateFile(*run.statePath)
                              : run.demo    ? loadDemo(*run.demo).state
                                            : sandbox::AppState{};
    if (run.keysPath) {  // a bad row: FILE:LINE: reason
        KeysCsvOptions csv;
        csv.fixSignFlips = run.fixFlips;
        csv.format = run.keysFormat;
        csv.every = run.every;
        loadKeysIntoState(*run.keysPath, csv, state);
    }
    return state;
}

}  // namespace rotlab::app
