// Keys from a CSV of samples (app/keys_csv.h): the two layouts, the header, and what such
// files hide (sign flips, jumps, non-unit rows), and bad rows named by line.
#include "app/keys_csv.h"

#include "error_message.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <string>

namespace {

using rotlab::Quat;
using rotlab::app::KeysCsv;
using rotlab::app::KeysCsvOptions;
using rotlab::app::parseKeysCsv;
using rotlab::app::readKeysCsv;
using rotlab::testing::usageErrorOf;

constexpr double kPi = std::numbers::pi;

// The warnings that mention `text`.
int countWarnings(const KeysCsv& csv, const std::string& text) {
    int n = 0;
    for (const std::string& w : csv.warnings) n += w.find(text) != std::string::npos ? 1 : 0;
    return n;
}

TEST(KeysCsv, ReadsFourColumnsWithAHeaderAndNumbersTheRowsAsTimes) {
    KeysCsvOptions quiet;
    quiet.maxJumpRadians = kPi;  // the half turn below is no jump here
    const KeysCsv csv = parseKeysCsv("w,x,y,z\n1,0,0,0\n0,0,0,1\n", "k.csv", quiet);
    EXPECT_FALSE(csv.hasTime);
    ASSERT_EQ(csv.samples.size(), 2u);
    EXPECT_EQ(csv.samples[0].q, Quat::identity());
    EXPECT_EQ(csv.samples[1].q, (Quat{0, 0, 0, 1}));
    EXPECT_EQ(csv.samples[1].t, 1.0);
    EXPECT_EQ(csv.samples[1].line, 3);
    EXPECT_TRUE(csv.warnings.empty());
}

TEST(KeysCsv, ReadsATimeColumnWithOrWithoutAHeader) {
    for (const char* text : {"t,w,x,y,z\n0.5,1,0,0,0\n0.75,0,1,0,0\n", " Time , W, X, Y, Z\r\n0.5,1,0,0,0\r\n0.75,0,1,0,0\r\n",
                             "0.5,1,0,0,0\n0.75,0,1,0,0\n"}) {
        SCOPED_TRACE(text);
        const KeysCsv csv = parseKeysCsv(text, "k.csv");
        EXPECT_TRUE(csv.hasTime);
        ASSERT_EQ(csv.samples.size(), 2u);
        EXPECT_EQ(csv.samples[0].t, 0.5);
        EXPECT_EQ(csv.samples[1].t, 0.75);
        EXPECT_EQ(csv.samples[1].q, (Quat{0, 1, 0, 0}));
    }
}

TEST(KeysCsv, SkipsBlankAndCommentLinesButCountsThemInLineNumbers) {
    const KeysCsv csv = parseKeysCsv("# exported\n\nw,x,y,z\n\n1,0,0,0\n# gap\n1,0,0,0\n", "k.csv");
    ASSERT_EQ(csv.samples.size(), 2u);
    EXPECT_EQ(csv.samples[0].line, 5);
    EXPECT_EQ(csv.samples[1].line, 7);
}

TEST(KeysCsv, FlagsASignFlipBetweenConsecutiveSamplesAndKeepsTheRowAsGiven) {
    const KeysCsv csv = parseKeysCsv("1,0,0,0\n0.96,0.28,0,0\n-0.96,-0.28,0,0\n", "imu.csv");  // 32.5°, then −q
    ASSERT_EQ(csv.warnings.size(), 1u);
    EXPECT_NE(csv.warnings[0].find("imu.csv:3: sign flip from line 2"), std::string::npos) << csv.warnings[0];
    EXPECT_LT(csv.samples[2].q.w, 0.0);  // not fixed unless asked
}

TEST(KeysCsv, FixSignFlipsNegatesTheRowAgainstTheAlreadyFixedOneBefore) {
    KeysCsvOptions options;
    options.fixSignFlips = true;
    // Rows 2 and 4 flipped: after fixing row 2, row 3 (as given) is then the flip.
    const KeysCsv csv = parseKeysCsv("1,0,0,0\n-1,0,0,0\n1,0,0,0\n-1,0,0,0\n", "imu.csv", options);
    for (const auto& s : csv.samples) EXPECT_EQ(s.q, Quat::identity()) << "line " << s.line;
    EXPECT_EQ(countWarnings(csv, "fixed, row negated"), 2);
    EXPECT_EQ(countWarnings(csv, "imu.csv:2:"), 1);
    EXPECT_EQ(countWarnings(csv, "imu.csv:4:"), 1);
}

TEST(KeysCsv, FlagsAJumpLargerThanTheStatedAngleButNotAPureSignFlip) {
    const double c = std::cos(kPi / 6), s = std::sin(kPi / 6);  // 60° about z
    char row[80];
    std::snprintf(row, sizeof row, "%.17g,0,0,%.17g\n", c, s);
    const std::string text = std::string("1,0,0,0\n-1,0,0,0\n") + row;
    const KeysCsv csv = parseKeysCsv(text, "k.csv");  // default: 45°
    EXPECT_EQ(countWarnings(csv, "jump"), 1);
    EXPECT_EQ(countWarnings(csv, "k.csv:3: jump of 60 deg from line 2 (more than 45 deg)"), 1);
    KeysCsvOptions wide;
    wide.maxJumpRadians = kPi / 2;
    EXPECT_EQ(countWarnings(parseKeysCsv(text, "k.csv", wide), "jump"), 0);
}

TEST(KeysCsv, NormalizesANonUnitRowAndNamesIt) {
    const KeysCsv csv = parseKeysCsv("w,x,y,z\n1,0,0,0\n0,0,2,0\n", "k.csv");
    EXPECT_EQ(csv.samples[1].q, (Quat{0, 0, 1, 0}));
    EXPECT_EQ(countWarnings(csv, "k.csv:3: not a unit quaternion (|q| = 2), normalized"), 1);
    // Within 1e-6 of unit: no warning.
    EXPECT_TRUE(parseKeysCsv("1.0000001,0,0,0\n", "k.csv").warnings.empty());
}

TEST(KeysCsv, BadRowsNameTheLineAndTheReason) {
    struct Case {
        const char* text;
        const char* expected;
    };
    const Case cases[] = {
        {"w,x,y,z\n1,0,0,0\n1,0,0\n", "k.csv:3: expected 4 comma-separated numbers, got 3"},
        {"1,0,0,0\n1,0,0,0,0\n", "k.csv:2: expected 4 comma-separated numbers, got 5"},
        {"1,0,0,0\n1,0,zero,0\n", "k.csv:2 (item 3 of 4): 'zero' is not a number"},
        {"1,0,0,0\n\n0,0,0,0\n", "k.csv:3: the zero quaternion is not a rotation"},
        {"t,w,x,y,z\n0,1,0,0,0\n0,1,0,0,0\n", "k.csv:3: t = 0 is not after the t of line 2"},
        {"1,0,0,inf\n", "k.csv:1 (item 4 of 4): 'inf' is not finite"},
        {"1,0,0\n", "k.csv:1: expected 4 columns (w,x,y,z) or 5 (t,w,x,y,z), got 3"},
        {"q0,q1,q2,q3\n1,0,0,0\n", "k.csv:1: unknown header 'q0,q1,q2,q3'"},
        {"w,x,y,z\n", "k.csv: no samples"},
        {"", "k.csv: no samples"},
    };
    for (const Case& c : cases) {
        const std::string message = usageErrorOf([&] { parseKeysCsv(c.text, "k.csv"); });
        EXPECT_NE(message.find(c.expected), std::string::npos) << c.text << " → " << message;
        EXPECT_EQ(message.find('\n'), std::string::npos) << message;
    }
}

TEST(KeysCsv, ReadsAFileAndSaysWhenItCannot) {
    const std::filesystem::path path = std::filesystem::path(::testing::TempDir()) / "rotlab_keys_csv_test.csv";
    {
        std::ofstream out(path);
        out << "w,x,y,z\n1,0,0,0\n0,1,0,0\n";
    }
    const KeysCsv csv = readKeysCsv(path.string());
    EXPECT_EQ(csv.samples.size(), 2u);
    std::filesystem::remove(path);
    const std::string missing = usageErrorOf([&] { readKeysCsv(path.string()); });
    EXPECT_EQ(missing, "cannot read key file '" + path.string() + "': No such file or directory");
    const std::string directory = usageErrorOf([&] { readKeysCsv(::testing::TempDir()); });
    EXPECT_NE(directory.find("cannot read"), std::string::npos) << directory;
}

TEST(KeysCsv, SkipsALeadingUtf8Bom) {
    // Excel's "CSV UTF-8" starts the file with EF BB BF; the header after it is read as one.
    const KeysCsv csv = parseKeysCsv("\xEF\xBB\xBFw,x,y,z\r\n1,0,0,0\r\n0,1,0,0\r\n", "k.csv");
    ASSERT_EQ(csv.samples.size(), 2u);
    EXPECT_EQ(csv.samples[1].q, (Quat{0, 1, 0, 0}));
    EXPECT_EQ(csv.samples[1].line, 3);
    const std::filesystem::path path = std::filesystem::path(::testing::TempDir()) / "rotlab_keys_bom.csv";
    {
        std::ofstream out(path, std::ios::binary);
        out << "\xEF\xBB\xBFt,w,x,y,z\n0,1,0,0,0\n1,0,0,1,0\n";
    }
    const KeysCsv fromFile = readKeysCsv(path.string());
    std::filesystem::remove(path);
    EXPECT_TRUE(fromFile.hasTime);
    EXPECT_EQ(fromFile.samples.size(), 2u);
}

TEST(KeysCsv, StopsAtTheFirstRowPastTheRowLimitNamingItsLine) {
    // A file that can never be accepted is not parsed to its end: a bad row after the limit is
    // never reached, and the error names the first row too many.
    std::string text = "w,x,y,z\n";
    for (std::size_t i = 0; i < rotlab::app::kMaxKeyFileRows; ++i) text += "1,0,0,0\n";
    EXPECT_EQ(parseKeysCsv(text, "k.csv").samples.size(), rotlab::app::kMaxKeyFileRows);
    text += "# a comment\n1,0,0,0\nnot a row at all\n";
    EXPECT_EQ(usageErrorOf([&] { parseKeysCsv(text, "k.csv"); }),
              "k.csv:67: more than 64 samples (a spline or a state takes at most 64 keys)");
}

TEST(KeysCsv, AFourMillionRowFileIsRefusedAtItsFirstRowTooMany) {
    std::string text;
    text.reserve(4'000'000 * 8);
    for (int i = 0; i < 4'000'000; ++i) text += "1,0,0,0\n";
    EXPECT_EQ(usageErrorOf([&] { parseKeysCsv(text, "big.csv"); }),
              "big.csv:65: more than 64 samples (a spline or a state takes at most 64 keys)");
}

TEST(KeysCsv, TheNonUnitWarningGivesTheTrueLengthOfHugeAndTinyRows) {
    const KeysCsv csv = parseKeysCsv("1e200,0,0,0\n1e-170,0,0,1e-170\n", "k.csv");
    ASSERT_EQ(csv.samples.size(), 2u);
    EXPECT_EQ(csv.samples[0].q, Quat::identity());
    EXPECT_EQ(countWarnings(csv, "k.csv:1: not a unit quaternion (|q| = 1e+200), normalized"), 1);
    EXPECT_EQ(countWarnings(csv, "k.csv:2: not a unit quaternion (|q| = 1.41421356e-170), normalized"), 1);
}

TEST(KeysCsv, AFileLargerThanTheLimitIsRefusedUnreadNamingTheLimit) {
    const std::string message = usageErrorOf([] { readKeysCsv("/dev/zero"); });
    EXPECT_EQ(message, "key file '/dev/zero': too large (a key file is at most 67108864 bytes)");
}

}  // namespace
