// For tests of bad input: the one-line message a UsageError carries.
#pragma once

#include "app/cli/cli_args.h"

#include <string>

namespace rotlab::testing {

// The message of the UsageError `f` throws, or "" when it throws none.
template <class F>
std::string usageErrorOf(F f) {
    try {
        f();
    } catch (const app::UsageError& e) {
        return e.what();
    }
    return "";
}

}  // namespace rotlab::testing
