// Runs a program the way a shell would, capturing what it prints: for tests that check the
// built binary from the outside.
#pragma once

#include <string>
#include <vector>

namespace rotlab::testing {

struct ProcessResult {
    int exitCode = -1;  // the exit status; 128 + N when killed by signal N
    std::string out;    // everything written to stdout
    std::string err;    // everything written to stderr
};

// Spawns `program` with `args` (argv[1...]), waits for it, returns its exit code and output.
ProcessResult runProcess(const std::string& program, const std::vector<std::string>& args);

}  // namespace rotlab::testing
