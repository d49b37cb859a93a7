// rotlab calc: the calculator over the math core (the calc work owns the implementation).
#pragma once

#include <string>
#include <vector>

namespace rotlab::app {

// Runs `rotlab calc ARGS...`; returns the exit code (0 ok, 2 bad input). Throws UsageError for
// bad input (main prints it) or prints and returns itself; --help on every subcommand.
int runCalc(const std::vector<std::string>& args);

}  // namespace rotlab::app
