// Runs the built `rotlab calc` (ROTLAB_BINARY) for the calculator's command-line tests.
#pragma once

#include "support/run_process.h"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <numbers>
#include <string>
#include <vector>

namespace rotlab::testing {

inline constexpr double kPi = std::numbers::pi;

// `rotlab calc ARGS`: its exit code, standard output and standard error.
inline ProcessResult calc(std::vector<std::string> args) {
    args.insert(args.begin(), "calc");
    return runProcess(ROTLAB_BINARY, args);
}

// `rotlab calc ARGS --json`: expects exit 0 and nothing on stderr, returns the parsed object.
inline nlohmann::json calcJson(std::vector<std::string> args) {
    args.push_back("--json");
    const ProcessResult r = calc(args);
    EXPECT_EQ(r.exitCode, 0) << r.err;
    EXPECT_EQ(r.err, "");
    return nlohmann::json::parse(r.out);
}

}  // namespace rotlab::testing
