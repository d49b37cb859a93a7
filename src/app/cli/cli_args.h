// Parsing of the command-line values every subcommand shares (CONTRACT: their messages are
// tested). Each parser names the argument in its error so the one-line message says what was
// wrong and why.
#pragma once

#include "math/euler.h"
#include "math/quat.h"

#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace rotlab::app {

// `text` with every byte a terminal would act on or could not show written as \xNN: ASCII
// control bytes (newline, ESC, form feed, DEL, ...), C1 controls (U+0080..U+009F, e.g. the
// one-byte CSI) and bytes that are not well-formed UTF-8. Printable UTF-8 (α, θ) is kept.
// Idempotent (a backslash is kept as is), so a message escaped twice reads the same.
std::string escapedForTerminal(std::string_view text);

// Bad input on the command line or in a file: main() prints "rotlab: <what>" on stderr,
// one line, and exits 2. The message is escaped (escapedForTerminal) when built, so input
// echoed into it can neither break the line nor drive the terminal, wherever it is shown.
class UsageError : public std::runtime_error {
public:
    explicit UsageError(std::string_view what) : std::runtime_error(escapedForTerminal(what)) {}
};

// The offset of the first byte of `text` that is not part of well-formed UTF-8 (RFC 3629: no
// overlongs, no surrogates, at most U+10FFFF), or text.size() when it all is.
std::size_t firstMalformedUtf8(std::string_view text);
bool isWellFormedUtf8(std::string_view text);  // firstMalformedUtf8(text) == text.size()
// UsageError("<name>: not valid UTF-8 (byte 0xNN at offset K)") unless `text` is well-formed
// UTF-8: text that is drawn (a caption) must be, or the font shows '?' for it.
void requireUtf8(std::string_view name, std::string_view text);

// 'text' in single quotes, escaped as escapedForTerminal does: user input inside a one-line
// error message stays one line.
std::string quotedForMessage(std::string_view text);

// "1.5,-2,3e-3" → exactly `count` finite numbers. `name` is the argument's name for errors,
// e.g. parseNumbers("Q1", text, 4) → UsageError("Q1: expected 4 comma-separated numbers, got 3").
std::vector<double> parseNumbers(std::string_view name, std::string_view text, std::size_t count);
double parseNumber(std::string_view name, std::string_view text);
// One number: the whole of `item` (blanks around it trimmed) must be a decimal floating-point
// literal (a leading '+' allowed), and finite. `what` says where it sits in the message,
// e.g. "Q1 (item 2 of 4): 'zero' is not a number".
double parseFinite(const std::string& what, std::string_view item);
// "W,X,Y,Z" → a quaternion (not normalized; a zero quaternion is an error).
Quat parseQuat(std::string_view name, std::string_view text);
// "X,Y,Z"
Vec3 parseVec3(std::string_view name, std::string_view text);
// An Euler order named as SciPy names it: "ZYX" (upper case) intrinsic, "zyx" (lower case)
// extrinsic (math/euler.h parseEulerSequence). nullopt for an unknown order; mixed case
// ("zYx") is a UsageError naming `name`.
std::optional<EulerConvention> parseEulerOrderName(std::string_view name, std::string_view text);
// A rotation in any of the forms the capture command accepts:
//   "W,X,Y,Z" | "aa:AX,AY,AZ,DEG" | "euler:A1,A2,A3" (intrinsic XYZ, degrees) |
//   "euler:ORDER:A1,A2,A3" (any of the 12 orders; upper case intrinsic, lower case extrinsic,
//   as SciPy) | "euler-ext:[ORDER:]A1,A2,A3" (extrinsic whatever the case: XYZ means
//   R = Rz(a3) Ry(a2) Rx(a1)). Returned normalized.
Quat parseRotation(std::string_view name, std::string_view text);

}  // namespace rotlab::app
