#include "sandbox/text_wrap.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

namespace rotlab::sandbox {
namespace {

// A monospaced width: one unit a character.
double chars(std::string_view s) { return static_cast<double>(s.size()); }

std::vector<std::string> lines(std::string_view text, double room) {
    std::vector<std::string> out;
    for (const std::string_view line : spacedLines(text, room, chars)) out.emplace_back(line);
    return out;
}

TEST(SpacedLines, ANumberNeverBreaksAtItsDecimalPoint) {
    // Dear ImGui's wrap gave "ω max 0." and "99" here; the break is at the space.
    EXPECT_EQ(lines("omega max 0.99", 12.0), (std::vector<std::string>{"omega max", "0.99"}));
}

TEST(SpacedLines, ALineThatFitsIsItselfIndentKept) {
    EXPECT_EQ(lines("  [ 0.342 -0.252]", 40.0), (std::vector<std::string>{"  [ 0.342 -0.252]"}));
}

TEST(SpacedLines, BreaksWhereARunOfSpacesStartsAndDropsTheRun) {
    EXPECT_EQ(lines("e_A   160.0    20.0    30.0", 20.0),
              (std::vector<std::string>{"e_A   160.0    20.0", "30.0"}));
}

TEST(SpacedLines, AWordWiderThanTheRoomStaysWhole) {
    EXPECT_EQ(lines("‖MᵀM−I‖=1.2488e-05 ok", 4.0),
              (std::vector<std::string>{"‖MᵀM−I‖=1.2488e-05", "ok"}));
}

TEST(SpacedLines, EveryLineFitsWhenEveryWordDoes) {
    const std::string text = "q [ 0.819 -0.154  0.513  0.205] θ 70.0° about â (-0.268  0.894  0.358)";
    for (double room = 8.0; room <= 80.0; room += 1.0) {
        for (const std::string& line : lines(text, room)) EXPECT_LE(chars(line), room) << room << ": " << line;
    }
}

}  // namespace
}  // namespace rotlab::sandbox
