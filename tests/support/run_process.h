// Runs a program the way a shell would and captures what it prints: for the tests that check
// the built binaries from the outside. The one process runner of the tests.
#pragma once

#include <sys/types.h>

#include <csignal>
#include <functional>
#include <string>
#include <vector>

namespace rotlab::testing {

struct ProcessResult {
    int exitCode = -1;  // the exit status; 128 + N when killed by signal N; -1: stopped at the limit
    int signal = 0;     // the signal that ended it; 0 when it exited
    std::string out;    // everything written to stdout
    std::string err;    // everything written to stderr
};

// What a run gets besides its arguments. The process always gets stdin from /dev/null and the
// test's environment without DISPLAY: nothing run from here may need a display (the window
// tests get theirs from xvfb-run, which they run).
struct RunOptions {
    std::vector<std::string> environment = {};  // "NAME=value" entries added to the environment
    int limitSeconds = 0;                       // > 0: stopped with stopSignal after that long
    std::function<bool(pid_t)> stopWhen = {};   // checked every 2 ms while it runs: true stops it
    int stopSignal = SIGKILL;                   // the signal that stops it
};

// Spawns `program` (a path) with `args` (argv[1...]), waits for it to end or be stopped, and
// returns how it ended and its output. Throws std::runtime_error when it cannot be spawned.
ProcessResult runProcess(const std::string& program, const std::vector<std::string>& args,
                         const RunOptions& options = {});

#ifdef ROTLAB_BINARY
// runProcess on the built `rotlab` (ROTLAB_BINARY, a test target's compile definition).
inline ProcessResult runRotlab(const std::vector<std::string>& args, const RunOptions& options = {}) {
    return runProcess(ROTLAB_BINARY, args, options);
}
#endif

}  // namespace rotlab::testing
