// The shared command-line value parsers (app/cli/cli_args.h).
#include "app/cli/cli_args.h"

#include "support/error_message.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string>

namespace {

using rotlab::Quat;
using rotlab::Vec3;
using rotlab::app::parseNumber;
using rotlab::app::parseNumbers;
using rotlab::app::parseQuat;
using rotlab::app::parseRotation;
using rotlab::app::parseVec3;
using rotlab::app::quotedForMessage;
using rotlab::app::UsageError;

using rotlab::testing::usageErrorOf;

TEST(ParseNumbers, ReadsSignedDecimalAndExponentForms) {
    const std::vector<double> v = parseNumbers("V", "1.5,-2,+3e-3,.25, 7 ", 5);
    EXPECT_EQ(v, (std::vector<double>{1.5, -2.0, 3e-3, 0.25, 7.0}));
}

TEST(ParseNumbers, ReadsTheNearestDoubleOfSeventeenDigits) {
    EXPECT_EQ(parseNumber("X", "0.70710678118654757"), std::sqrt(0.5));
    EXPECT_EQ(parseNumber("X", "3.1415926535897931"), std::numbers::pi);
}

TEST(ParseNumbers, WrongCountNamesTheArgumentAndBothCounts) {
    EXPECT_EQ(usageErrorOf([] { parseNumbers("Q1", "1,2,3", 4); }),
              "Q1: expected 4 comma-separated numbers, got 3 in '1,2,3'");
    EXPECT_EQ(usageErrorOf([] { parseNumbers("Q1", "1,2,3,4,5", 4); }),
              "Q1: expected 4 comma-separated numbers, got 5 in '1,2,3,4,5'");
    EXPECT_EQ(usageErrorOf([] { parseNumbers("Q1", "", 4); }),
              "Q1: expected 4 comma-separated numbers, got 0 in ''");
}

TEST(ParseNumbers, NotANumberNamesTheArgumentAndItem) {
    EXPECT_EQ(usageErrorOf([] { parseNumbers("V", "1,x,3", 3); }), "V (item 2 of 3): 'x' is not a number");
}

TEST(ParseNumbers, RejectsTrailingGarbageHexAndDoubleSigns) {
    for (const char* bad : {"1.5x", "0x10", "+-1", "--1", "1e", "1 2", "+"}) {
        SCOPED_TRACE(bad);
        EXPECT_NE(usageErrorOf([&] { parseNumber("A", bad); }).find("A: "), std::string::npos);
    }
}

TEST(ParseNumbers, RejectsNanAndInfinityAsNotFinite) {
    for (const char* bad : {"nan", "NaN", "inf", "-inf", "infinity"}) {
        SCOPED_TRACE(bad);
        EXPECT_NE(usageErrorOf([&] { parseNumber("A", bad); }).find("is not finite"), std::string::npos);
    }
}

TEST(ParseNumbers, RejectsOverflowAsOutOfRange) {
    EXPECT_EQ(usageErrorOf([] { parseNumber("A", "1e999"); }), "A: '1e999' is out of the range of a double");
}

TEST(ParseNumbers, EmptyItemIsNamed) {
    EXPECT_EQ(usageErrorOf([] { parseNumbers("Q", "1,,2,3", 4); }), "Q (item 2 of 4): empty, expected a number");
}

TEST(ParseNumbers, MessageStaysOnOneLineWhateverTheInput) {
    const std::string message = usageErrorOf([] { parseNumbers("Q", "1,\n2", 3); });
    EXPECT_FALSE(message.empty());
    EXPECT_EQ(message.find('\n'), std::string::npos) << message;
    EXPECT_EQ(quotedForMessage("a\tb\nc"), "'a\\x09b\\x0ac'");
}

TEST(ParseQuat, KeepsTheQuaternionAsGiven) {
    EXPECT_EQ(parseQuat("Q", "2,0,-1,0.5"), (Quat{2.0, 0.0, -1.0, 0.5}));
}

TEST(ParseQuat, ZeroQuaternionIsAnErrorNamingTheArgument) {
    EXPECT_EQ(usageErrorOf([] { parseQuat("QA", "0,-0,0,0"); }), "QA: the zero quaternion is not a rotation");
}

TEST(ParseVec3, ReadsThreeNumbers) {
    EXPECT_EQ(parseVec3("V", "1,-2,3"), (Vec3{1.0, -2.0, 3.0}));
    EXPECT_NE(usageErrorOf([] { parseVec3("V", "1,2"); }).find("V: expected 3"), std::string::npos);
}

TEST(ParseRotation, QuaternionFormIsNormalized) {
    const Quat q = parseRotation("R", "0,0,0,2");
    EXPECT_EQ(q, (Quat{0.0, 0.0, 0.0, 1.0}));
}

TEST(ParseRotation, AxisAngleFormIsInDegrees) {
    const Quat q = parseRotation("R", "aa:0,0,3,90");
    EXPECT_NEAR(q.w, std::sqrt(0.5), 2.3e-16);  // 2 ulp
    EXPECT_NEAR(q.z, std::sqrt(0.5), 2.3e-16);  // 2 ulp
    EXPECT_EQ(q.x, 0.0);
    EXPECT_EQ(q.y, 0.0);
}

TEST(ParseRotation, EulerFormIsXYZInDegrees) {
    const Quat q = parseRotation("R", "euler:0,90,0");
    EXPECT_NEAR(q.w, std::sqrt(0.5), 2.3e-16);  // 2 ulp
    EXPECT_NEAR(q.y, std::sqrt(0.5), 2.3e-16);  // 2 ulp
}

TEST(ParseRotation, EulerFormNamesItsConvention) {
    // euler:ZYX:a,b,c is intrinsic ZYX = Rz(a) Ry(b) Rx(c); euler-ext:XYZ:c,b,a = Rz(a) Ry(b) Rx(c).
    const Quat zyx = parseRotation("R", "euler:ZYX:30,20,10");
    const Quat ext = parseRotation("R", "euler-ext:XYZ:10,20,30");
    const Quat extDefault = parseRotation("R", "euler-ext:10,20,30");
    EXPECT_NEAR(zyx.w, ext.w, 1e-15);
    EXPECT_NEAR(zyx.x, ext.x, 1e-15);
    EXPECT_NEAR(zyx.y, ext.y, 1e-15);
    EXPECT_NEAR(zyx.z, ext.z, 1e-15);
    EXPECT_EQ(ext.w, extDefault.w);
    EXPECT_EQ(ext.z, extDefault.z);
    // ... and differs from intrinsic XYZ with the same numbers.
    EXPECT_GT(std::abs(parseRotation("R", "euler:10,20,30").x - ext.x), 1e-3);
    // Proper Euler: ZXZ (90, 0, 0) is a quarter turn about z.
    const Quat zxz = parseRotation("R", "euler:ZXZ:90,0,0");
    EXPECT_NEAR(zxz.z, std::sqrt(0.5), 2.3e-16);
    EXPECT_NE(usageErrorOf([] { parseRotation("--from", "euler:XQZ:1,2,3"); })
                  .find("--from: unknown Euler order 'XQZ'"),
              std::string::npos);
}

// As SciPy: euler:xyz: (lower case) is extrinsic, euler:XYZ: intrinsic; euler-ext: is
// extrinsic in either case; mixed case is refused naming the argument.
TEST(ParseRotation, EulerOrderCaseFollowsSciPy) {
    const Quat ext = parseRotation("R", "euler-ext:XYZ:10,20,30");
    for (const char* text : {"euler:xyz:10,20,30", "euler-ext:xyz:10,20,30"}) {
        const Quat q = parseRotation("R", text);
        EXPECT_EQ(q.w, ext.w) << text;
        EXPECT_EQ(q.x, ext.x) << text;
        EXPECT_EQ(q.y, ext.y) << text;
        EXPECT_EQ(q.z, ext.z) << text;
    }
    EXPECT_GT(std::abs(parseRotation("R", "euler:XYZ:10,20,30").x - ext.x), 1e-3);
    EXPECT_NE(usageErrorOf([] { parseRotation("--to", "euler:xYz:1,2,3"); })
                  .find("--to: 'xYz' mixes upper and lower case"),
              std::string::npos);
    EXPECT_NE(usageErrorOf([] { parseRotation("--to", "euler-ext:Zyz:1,2,3"); })
                  .find("--to: 'Zyz' mixes upper and lower case"),
              std::string::npos);
}

TEST(ParseRotation, ErrorsNameTheArgument) {
    EXPECT_EQ(usageErrorOf([] { parseRotation("--key-a", "aa:0,0,0,90"); }),
              "--key-a: the axis is the zero vector");
    EXPECT_NE(usageErrorOf([] { parseRotation("--key-a", "euler:1,2"); }).find("--key-a: expected 3"),
              std::string::npos);
    EXPECT_NE(usageErrorOf([] { parseRotation("--key-a", "0,0,0,0"); }).find("--key-a: the zero quaternion"),
              std::string::npos);
    EXPECT_NE(usageErrorOf([] { parseRotation("--key-a", "aa:1,0,0,nan"); }).find("--key-a (item 4 of 4)"),
              std::string::npos);
}

}  // namespace
