// Error messages never echo bytes a terminal would act on.
#include "app/cli/cli_args.h"
#include "support/error_message.h"

#include <gtest/gtest.h>

namespace {

using rotlab::app::escapedForTerminal;
using rotlab::app::UsageError;

TEST(EscapedForTerminal, ControlBytesAreShownAsHex) {
    EXPECT_EQ(escapedForTerminal("a\x1b[2Jb\x0c\n\r\t\x7f"), "a\\x1b[2Jb\\x0c\\x0a\\x0d\\x09\\x7f");
    EXPECT_EQ(escapedForTerminal(std::string_view("nul\0here", 8)), "nul\\x00here");
}

TEST(EscapedForTerminal, PrintableUtf8IsKept) {
    EXPECT_EQ(escapedForTerminal("α ∈ [0, 1], θ/2 → 𝛑"), "α ∈ [0, 1], θ/2 → 𝛑");
}

TEST(EscapedForTerminal, C1ControlsAndMalformedUtf8AreEscaped) {
    EXPECT_EQ(escapedForTerminal("\xc2\x9b" "31m"), "\\xc2\\x9b31m");  // the one-byte CSI, as UTF-8
    EXPECT_EQ(escapedForTerminal("\x9b" "31m"), "\\x9b31m");             // a bare C1 byte
    EXPECT_EQ(escapedForTerminal("\xc0\xaf"), "\\xc0\\xaf");             // an overlong '/'
    EXPECT_EQ(escapedForTerminal("\xed\xa0\x80"), "\\xed\\xa0\\x80");     // a surrogate
    EXPECT_EQ(escapedForTerminal("\xe2\x88"), "\\xe2\\x88");             // truncated
}

TEST(EscapedForTerminal, IsIdempotent) {
    const std::string once = escapedForTerminal("x\x1b\\y\xff");
    EXPECT_EQ(escapedForTerminal(once), once);
}

TEST(UsageError, TheMessageIsEscapedWhenBuilt) {
    EXPECT_STREQ(UsageError("bad \x1b]0;title\x07 input").what(), "bad \\x1b]0;title\\x07 input");
}

}  // namespace
