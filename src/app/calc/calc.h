// rotlab calc: the calculator over the math core.
#pragma once

#include <span>
#include <string>
#include <vector>

namespace rotlab::app {

namespace calc {
struct Subcommand;
}
// Every subcommand's row (app/calc/calc_cli.h), in --help order: for tests that sweep the whole
// calculator surface.
std::span<const calc::Subcommand> calcSubcommands();

// Runs `rotlab calc ARGS...`; returns the exit code (0 ok, 2 bad input). Throws UsageError for
// bad input (main prints it) or prints and returns itself; --help on every subcommand.
int runCalc(const std::vector<std::string>& args);

}  // namespace rotlab::app
