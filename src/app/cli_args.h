// Parsing of the command-line values every subcommand shares (CONTRACT; the calc work owns
// the implementation). Each parser names the argument in its error so the one-line message
// says what was wrong and why.
#pragma once

#include "math/quat.h"

#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace rotlab::app {

// Bad input on the command line or in a file: main() prints "rotlab: <what>" on stderr,
// one line, and exits 2.
class UsageError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

// 'text' in single quotes, control characters shown as '?': user input inside a one-line
// error message stays one line.
std::string quotedForMessage(std::string_view text);

// "1.5,-2,3e-3" → exactly `count` finite numbers. `name` is the argument's name for errors,
// e.g. parseNumbers("Q1", text, 4) → UsageError("Q1: expected 4 comma-separated numbers, got 3").
std::vector<double> parseNumbers(std::string_view name, std::string_view text, std::size_t count);
double parseNumber(std::string_view name, std::string_view text);
// "W,X,Y,Z" → a quaternion (not normalized; a zero quaternion is an error).
Quat parseQuat(std::string_view name, std::string_view text);
// "X,Y,Z"
Vec3 parseVec3(std::string_view name, std::string_view text);
// A rotation in any of the forms the capture command accepts:
//   "W,X,Y,Z" | "aa:AX,AY,AZ,DEG" | "euler:A1,A2,A3" (intrinsic XYZ, degrees) |
//   "euler:ORDER:A1,A2,A3" (intrinsic, any of the 12 orders) | "euler-ext:[ORDER:]A1,A2,A3"
//   (extrinsic: XYZ means R = Rz(a3) Ry(a2) Rx(a1)). Returned normalized.
Quat parseRotation(std::string_view name, std::string_view text);

}  // namespace rotlab::app
