// Keys from a CSV of samples (app/files/keys_csv.h): the two layouts, the header, and what such
// files hide (sign flips, jumps, non-unit rows), and bad rows named by line.
#include "app/files/keys_csv.h"

#include "support/error_message.h"
#include "support/tum_recording.h"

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

TEST(KeysCsv, FixSignFlipsNegatesTheRowsFromEachFlipAsGivenToTheNext) {
    KeysCsvOptions options;
    options.fixSignFlips = true;
    // Each row as given flips against the one before: three events (lines 2, 3, 4), and
    // negating from each to the next makes every row the identity.
    const KeysCsv csv = parseKeysCsv("1,0,0,0\n-1,0,0,0\n1,0,0,0\n-1,0,0,0\n", "imu.csv", options);
    for (const auto& s : csv.samples) EXPECT_EQ(s.q, Quat::identity()) << "line " << s.line;
    ASSERT_EQ(csv.warnings.size(), 1u);
    EXPECT_EQ(csv.warnings[0], "imu.csv:2: sign flip from line 1 (dot -1): fixed, rows from here negated; "
                               "2 more like it (lines 3, 4)");
}

TEST(KeysCsv, OneRealSignFlipIsOneWarningFixedOrNot) {
    // A recording whose sign flips once at line 3 and stays flipped: the rows after it are no
    // new events, whether they are negated or not.
    std::string text = "1,0,0,0\n0.99,0.141067,0,0\n";
    for (int i = 0; i < 50; ++i) text += "-0.99,-0.141067,0,0\n";
    for (bool fix : {false, true}) {
        KeysCsvOptions options;
        options.fixSignFlips = fix;
        const KeysCsv csv = parseKeysCsv(text, "imu.csv", options);
        ASSERT_EQ(csv.warnings.size(), 1u) << fix;
        EXPECT_NE(csv.warnings[0].find("imu.csv:3: sign flip from line 2"), std::string::npos) << csv.warnings[0];
        EXPECT_EQ(csv.warnings[0].find("more like it"), std::string::npos) << csv.warnings[0];
        EXPECT_EQ(csv.samples.back().q.w > 0.0, fix);
    }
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
        {"t,w,x,y,z\n1,1,0,0,0\n0,1,0,0,0\n", "k.csv:3: t = 0 is before the t of line 2 (1): times must increase"},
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
              "k.csv:100003: more than 100000 samples (a state holds 2 to 100000 keys; --every N keeps every "
              "N-th row)");
}

TEST(KeysCsv, AFourMillionRowFileIsRefusedAtItsFirstRowTooMany) {
    std::string text;
    text.reserve(4'000'000 * 8);
    for (int i = 0; i < 4'000'000; ++i) text += "1,0,0,0\n";
    EXPECT_EQ(usageErrorOf([&] { parseKeysCsv(text, "big.csv"); }),
              "big.csv:100001: more than 100000 samples (a state holds 2 to 100000 keys; --every N keeps "
              "every N-th row)");
}

TEST(KeysCsv, TheNonUnitWarningGivesTheTrueLengthOfHugeAndTinyRows) {
    const KeysCsv csv = parseKeysCsv("1e200,0,0,0\n1,0,0,0\n1e-170,0,0,1e-170\n", "k.csv");
    ASSERT_EQ(csv.samples.size(), 3u);
    EXPECT_EQ(csv.samples[0].q, Quat::identity());
    EXPECT_EQ(countWarnings(csv, "k.csv:1: not a unit quaternion (|q| = 1e+200), normalized"), 1);
    // The second is summarized with the first; alone it says its own length.
    const KeysCsv tiny = parseKeysCsv("1,0,0,0\n1e-170,0,0,1e-170\n", "k.csv");
    EXPECT_EQ(countWarnings(tiny, "k.csv:2: not a unit quaternion (|q| = 1.41421356e-170), normalized"), 1);
}

TEST(KeysCsv, AFileLargerThanTheLimitIsRefusedUnreadNamingTheLimit) {
    // A regular file says its size: refused before a byte is read.
    const std::filesystem::path path = std::filesystem::path(::testing::TempDir()) / "rotlab_keys_huge.csv";
    {
        std::ofstream out(path, std::ios::binary);
        out << "w,x,y,z\n";
    }
    std::filesystem::resize_file(path, rotlab::app::kMaxKeyFileBytes + 1);  // sparse: no disk
    EXPECT_EQ(usageErrorOf([&] { readKeysCsv(path.string()); }),
              "key file '" + path.string() + "': too large (a key file is at most 67108864 bytes)");
    std::filesystem::remove(path);
    // A stream read line by line stops at its first line too long (no newline in /dev/zero).
    EXPECT_EQ(usageErrorOf([] { readKeysCsv("/dev/zero"); }),
              "key file '/dev/zero': line 1 is longer than 65536 bytes");
}

}  // namespace

// ---- the layouts recorded data is published in ---------------------------------------------

namespace formats {

using rotlab::app::KeysFormat;
using rotlab::app::KeySample;

// The fixtures below are written as the datasets write them (rows cut from the published
// files' layouts; the numbers are made up but printed to the datasets' digits).
constexpr const char* kTum =
    "# ground truth trajectory\n"
    "# file: 'rgbd_dataset_freiburg1_xyz.bag'\n"
    "# timestamp tx ty tz qx qy qz qw\n"
    "1305031098.6659 1.3563 0.6305 1.6380 0.6132 0.5962 -0.3311 -0.3986\n"
    "1305031098.6758 1.3543 0.6306 1.6360 0.6129 0.5966 -0.3316 -0.3980\n"
    "1305031098.7757 1.3496 0.6316 1.6313 0.6129 0.5969 -0.3321 -0.3974\n";

TEST(KeysCsvFormats, ReadsTumRowsAsTimeTranslationAndXyzwQuaternion) {
    const KeysCsv csv = parseKeysCsv(kTum, "groundtruth.txt");
    EXPECT_EQ(csv.format, KeysFormat::Tum);
    EXPECT_TRUE(csv.hasTime);
    EXPECT_TRUE(csv.hasTranslation);
    ASSERT_EQ(csv.samples.size(), 3u);
    EXPECT_EQ(csv.samples[0].line, 4);
    EXPECT_DOUBLE_EQ(csv.samples[2].t - csv.samples[0].t, 1305031098.7757 - 1305031098.6659);
    EXPECT_EQ(csv.samples[1].translation, (rotlab::Vec3{1.3543, 0.6306, 1.6360}));
    // qw is the last column: w = −0.3980 / |q|, and the four-decimal rows are no "not unit".
    const Quat q = rotlab::normalize(Quat{-0.3980, 0.6129, 0.5966, -0.3316});
    EXPECT_NEAR(csv.samples[1].q.w, q.w, 1e-15);
    EXPECT_NEAR(csv.samples[1].q.x, q.x, 1e-15);
    EXPECT_TRUE(csv.warnings.empty()) << csv.warnings[0];
}

TEST(KeysCsvFormats, TumReadAsCsvSaysTheSeparatorIsTheProblem) {
    KeysCsvOptions csvOnly;
    csvOnly.format = KeysFormat::Csv;
    const std::string message = usageErrorOf([&] { parseKeysCsv(kTum, "groundtruth.txt", csvOnly); });
    EXPECT_EQ(message, "groundtruth.txt:4: expected 4 columns (w,x,y,z) or 5 (t,w,x,y,z), got 1: the line's 8 "
                       "numbers are separated by blanks, not commas (TUM's layout: --keys-format tum, or auto, "
                       "reads it)");
    KeysCsvOptions tumOnly;
    tumOnly.format = KeysFormat::Tum;
    EXPECT_NE(usageErrorOf([&] { parseKeysCsv("1,1,0,0,0\n", "k.csv", tumOnly); })
                  .find("k.csv:1: expected 8 blank-separated numbers (TUM: timestamp tx ty tz qx qy qz qw), got 1: "
                        "the line is separated by commas"),
              std::string::npos);
}

TEST(KeysCsvFormats, ReadsEurocWithItsHashHeaderUnitsNanosecondsAndExtraColumns) {
    const std::string text =
        "#timestamp [ns],p_RS_R_x [m],p_RS_R_y [m],p_RS_R_z [m],q_RS_w [],q_RS_x [],q_RS_y [],q_RS_z [],"
        "v_RS_R_x [m s^-1],v_RS_R_y [m s^-1],v_RS_R_z [m s^-1]\n"
        "1403636579758555392,4.688319,-1.786938,0.783338,0.534108,-0.153029,-0.827383,-0.082152,-0.027876,0.033207,0.800006\n"
        "1403636579763555584,4.688177,-1.786770,0.787350,0.534640,-0.152990,-0.826976,-0.082863,-0.029272,0.033992,0.804955\n";
    const KeysCsv csv = parseKeysCsv(text, "data.csv");
    EXPECT_EQ(csv.format, KeysFormat::Euroc);
    EXPECT_TRUE(csv.hasTime);
    ASSERT_EQ(csv.samples.size(), 2u);
    EXPECT_NEAR(csv.samples[1].t - csv.samples[0].t, 0.005, 1e-6) << "ns as seconds";
    EXPECT_EQ(csv.samples[0].translation, (rotlab::Vec3{4.688319, -1.786938, 0.783338}));
    EXPECT_NEAR(csv.samples[0].q.w, 0.534108, 1e-6);
    EXPECT_NEAR(csv.samples[0].q.z, -0.082152, 1e-6);
}

TEST(KeysCsvFormats, ReadsAHeaderNamingItsColumnsInAnyOrderQuotedOrNot) {
    for (const char* text : {"timestamp,qx,qy,qz,qw\n0,0,0,0,1\n0.5,0,0,0.6,0.8\n",
                             "\"time\",\"qx\",\"qy\",\"qz\",\"qw\",\"label\"\n0,0,0,0,1,\"a\"\n0.5,0,0,0.6,0.8,\"b\"\n",
                             "  QW , tz, qx , ty, qy, tx, qz, t [s]\n1,0,0,0,0,0,0,0\n0.8,0,0,0,0,0,0.6,0.5\n"}) {
        SCOPED_TRACE(text);
        const KeysCsv csv = parseKeysCsv(text, "k.csv");
        EXPECT_EQ(csv.format, KeysFormat::Csv);
        EXPECT_TRUE(csv.hasTime);
        ASSERT_EQ(csv.samples.size(), 2u);
        EXPECT_EQ(csv.samples[1].t, 0.5);
        EXPECT_EQ(csv.samples[1].q, (Quat{0.8, 0, 0, 0.6}));  // xyzw order read as named
    }
    // A headerless 4-column file stays w,x,y,z, as documented.
    EXPECT_EQ(parseKeysCsv("0,0,0,1\n0.8,0,0,0.6\n", "k.csv").samples[1].q, (Quat{0.8, 0, 0, 0.6}));
    EXPECT_NE(usageErrorOf([] { parseKeysCsv("qx,qy,qw\n0,0,1\n", "k.csv"); })
                  .find("k.csv:1: the header names only part of the quaternion (no z column)"),
              std::string::npos);
}

TEST(KeysCsvFormats, ReadsKittiPosesThroughTheRotationMatrixAndRefusesANonRotation) {
    // Rz(90°) with t = (1, 2, 3), then the identity at t = 0, printed as KITTI prints.
    const std::string text =
        "0.000000e+00 -1.000000e+00 0.000000e+00 1.000000e+00 1.000000e+00 0.000000e+00 0.000000e+00 "
        "2.000000e+00 0.000000e+00 0.000000e+00 1.000000e+00 3.000000e+00\n"
        "1.000000e+00 0.000000e+00 0.000000e+00 0.000000e+00 0.000000e+00 1.000000e+00 0.000000e+00 "
        "0.000000e+00 0.000000e+00 0.000000e+00 1.000000e+00 0.000000e+00\n";
    const KeysCsv csv = parseKeysCsv(text, "00.txt");
    EXPECT_EQ(csv.format, KeysFormat::Kitti);
    EXPECT_FALSE(csv.hasTime);
    ASSERT_EQ(csv.samples.size(), 2u);
    EXPECT_EQ(csv.samples[0].translation, (rotlab::Vec3{1, 2, 3}));
    EXPECT_NEAR(csv.samples[0].q.w, std::sqrt(0.5), 1e-15);
    EXPECT_NEAR(csv.samples[0].q.z, std::sqrt(0.5), 1e-15);
    EXPECT_EQ(csv.samples[1].t, 1.0);
    const std::string skewed = "1 0 0 0 0 1 0 0 0 0 1.00001 0\n";
    EXPECT_NE(usageErrorOf([&] { parseKeysCsv(skewed, "00.txt"); }).find("00.txt:1: R is not a rotation"),
              std::string::npos);
}

TEST(KeysCsvFormats, ARepeatedTimeDropsTheLaterRowWithOneWarningNamingTheCount) {
    const KeysCsv csv =
        parseKeysCsv("t,w,x,y,z\n0,1,0,0,0\n0,0.8,0.6,0,0\n1,1,0,0,0\n1,1,0,0,0\n1,1,0,0,0\n2,1,0,0,0\n", "desk.csv");
    ASSERT_EQ(csv.samples.size(), 3u);
    EXPECT_EQ(csv.samples[0].q, Quat::identity()) << "the first of two rows at t = 0 is kept";
    ASSERT_EQ(csv.warnings.size(), 1u);
    EXPECT_EQ(csv.warnings[0],
              "desk.csv:3: t = 0 repeats the t of line 2: row dropped; 2 more like it (lines 5, 6)");
}

TEST(KeysCsvFormats, WarningsAreOneLinePerKindWithTheirCountAndFirstLines) {
    // Eight rows not unit beyond their digits, two jumps: two lines.
    std::string text = "w,x,y,z\n";
    for (int i = 0; i < 4; ++i) text += "1.1,0,0,0\n0.55,0.55,0.55,0.55\n";
    const KeysCsv csv = parseKeysCsv(text, "k.csv");
    ASSERT_EQ(csv.warnings.size(), 2u);
    EXPECT_EQ(csv.warnings[0],
              "k.csv:2: not a unit quaternion (|q| = 1.1), normalized; 7 more like it (lines 3, 4, 5, 6, 7, ...)");
    EXPECT_EQ(csv.warnings[1].rfind("k.csv:3: jump of 120 deg from line 2 (more than 45 deg); 6 more like it "
                                    "(lines 4, 5, 6, 7, 8, ...)",
                                    0),
              0u)
        << csv.warnings[1];
}

TEST(KeysCsvFormats, RowsUnitToTheirPrintedDigitsAreNormalizedSilently) {
    // 0.5774² · 3 = 1.00014: |q| − 1 = 7e-5, within what 4 decimals allow (√3 · 5e-5 = 8.7e-5).
    const KeysCsv four = parseKeysCsv("0,0.5774,0.5774,0.5774\n0,0.5774,0.5774,0.5774\n", "k.csv");
    EXPECT_TRUE(four.warnings.empty()) << four.warnings[0];
    // The same excess with 7 decimals is a real one.
    const KeysCsv seven = parseKeysCsv("0,0.5774000,0.5774000,0.5774000\n1,0,0,0\n", "k.csv");
    EXPECT_EQ(countWarnings(seven, "k.csv:1: not a unit quaternion"), 1);
}

TEST(KeysCsvFormats, EveryNKeepsRowsZeroNTwoNAndTheLastAtTheirIndices) {
    std::string text;
    for (int i = 0; i < 10; ++i) text += "1,0,0,0\n";
    KeysCsvOptions options;
    options.every = 4;
    const KeysCsv csv = parseKeysCsv(text, "k.csv", options);
    ASSERT_EQ(csv.samples.size(), 4u);
    std::vector<double> times;
    for (const KeySample& s : csv.samples) times.push_back(s.t);
    EXPECT_EQ(times, (std::vector<double>{0, 4, 8, 9}));
    EXPECT_TRUE(csv.hasTime) << "thinned rows keep their indices as times";
    EXPECT_EQ(csv.samples.back().line, 10);
}

TEST(KeysCsvFormats, AHundredThousandRowsStreamWithinTheStatedBound) {
    const std::filesystem::path path = std::filesystem::path(::testing::TempDir()) / "rotlab_keys_100k.txt";
    rotlab::testing::writeTumRecording(path, 100'000, /*withHeader=*/true);
    const KeysCsv csv = readKeysCsv(path.string());
    std::filesystem::remove(path);
    ASSERT_EQ(csv.samples.size(), 100'000u);
    EXPECT_TRUE(csv.warnings.empty()) << csv.warnings[0];
    EXPECT_EQ(csv.samples.back().line, 100'001);
}

}  // namespace formats
