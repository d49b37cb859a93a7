// rotlab calc's printers (app/calc/calc_output.h): one field list, two formats.
#include "app/calc/calc_output.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>

namespace {

using namespace rotlab::app::calc;

TEST(CalcOutput, NumbersUseSeventeenSignificantDigitsAndReadBackExactly) {
    EXPECT_EQ(formatNumber(0.1), "0.10000000000000001");
    EXPECT_EQ(formatNumber(1.0), "1");
    EXPECT_EQ(std::stod(formatNumber(std::numbers::pi)), std::numbers::pi);
}

TEST(CalcOutput, JsonKeysFollowTheResultOrder) {
    CalcResult r;
    r.translation = rotlab::Vec3{1, 2, 3};
    r.quat = rotlab::Quat::identity();
    EXPECT_EQ(jsonKeys(r), (std::vector<std::string_view>{"quat", "translation"}));
    EXPECT_EQ(formatJson(r, AngleUnit::Degrees), "{\"quat\": [1,0,0,0], \"translation\": [1,2,3]}\n");
}

TEST(CalcOutput, MissingAxisIsJsonNullAndSaidInText) {
    CalcResult r;
    r.axis = std::optional<rotlab::Vec3>{};
    r.angle = 0.0;
    EXPECT_EQ(formatJson(r, AngleUnit::Radians), "{\"axis\": null, \"angle\": 0}\n");
    EXPECT_NE(formatText(r, AngleUnit::Degrees).find("has no axis"), std::string::npos);
}

TEST(CalcOutput, AnglesArePrintedInTheChosenUnit) {
    CalcResult r;
    r.angle = std::numbers::pi / 2;
    r.euler = rotlab::Vec3{std::numbers::pi, 0, 0};
    EXPECT_EQ(formatJson(r, AngleUnit::Degrees), "{\"angle\": 90, \"euler\": [180,0,0]}\n");
    EXPECT_NE(formatText(r, AngleUnit::Radians).find("angle (rad)"), std::string::npos);
}

TEST(CalcOutput, MatrixIsRowMajorInJsonAndThreeRowsInText) {
    CalcResult r;
    rotlab::Mat3 m(0.0);
    m[1][0] = 5.0;  // column 1, row 0
    r.matrix = m;
    EXPECT_EQ(formatJson(r, AngleUnit::Degrees), "{\"matrix\": [[0,5,0],[0,0,0],[0,0,0]]}\n");
    const std::string text = formatText(r, AngleUnit::Degrees);
    EXPECT_EQ(std::count(text.begin(), text.end(), '\n'), 3) << text;
    EXPECT_NE(text.find("[0, 5, 0]\n"), std::string::npos) << text;
}

TEST(CalcOutput, MatrixTextAlignsItsColumns) {
    CalcResult r;
    rotlab::Mat3 m(1.0);
    m[0][1] = -0.25;  // column 0, row 1
    r.matrix = m;
    EXPECT_EQ(formatText(r, AngleUnit::Degrees),
              "matrix (rows): [    1,     0,     0]\n"
              "               [-0.25,     1,     0]\n"
              "               [    0,     0,     1]\n");
}

TEST(CalcOutput, IsFiniteSeesEveryNumberIncludingMatrixEntries) {
    CalcResult r;
    r.axis = std::optional<rotlab::Vec3>{};  // null counts as finite
    r.matrix = rotlab::Mat3(1.0);
    EXPECT_TRUE(isFinite(r));
    (*r.matrix)[2][1] = std::numeric_limits<double>::infinity();
    EXPECT_FALSE(isFinite(r));
    CalcResult q;
    q.quat = rotlab::Quat{1, std::nan(""), 0, 0};
    EXPECT_FALSE(isFinite(q));
}

TEST(CalcOutput, NegativeZeroReadsAsZeroInTextButStaysInJson) {
    CalcResult r;
    r.translation = rotlab::Vec3{-0.0, 1.0, -0.0};
    EXPECT_EQ(formatText(r, AngleUnit::Degrees), "translation: [0, 1, 0]\n");
    EXPECT_EQ(formatJson(r, AngleUnit::Degrees), "{\"translation\": [-0,1,-0]}\n");
}

TEST(CalcOutput, NotesFollowTheNumbersInTextOnly) {
    CalcResult r;
    r.det = 1.0;
    r.notes.push_back("a rotation");
    EXPECT_EQ(formatText(r, AngleUnit::Degrees), "det: 1\na rotation\n");
    EXPECT_EQ(formatJson(r, AngleUnit::Degrees), "{\"det\": 1}\n");
}

TEST(CalcOutput, SamplesAreObjectsInJsonAndRowsInTextWithSpeedsInTheChosenUnit) {
    CalcResult r;
    r.samples = std::vector<MotionSample>{{0.0, rotlab::Quat::identity(), std::numbers::pi, 0.0, 0.0},
                                          {0.5, rotlab::Quat{0, 0, 0, 1}, std::numbers::pi / 2, -std::numbers::pi,
                                           2.0 * std::numbers::pi}};
    EXPECT_EQ(jsonKeys(r), (std::vector<std::string_view>{"samples"}));
    EXPECT_EQ(formatJson(r, AngleUnit::Degrees),
              "{\"samples\": [{\"t\": 0, \"quat\": [1,0,0,0], \"omega\": 180, \"omega_dot\": 0, "
              "\"angular_acceleration\": 0}, "
              "{\"t\": 0.5, \"quat\": [0,0,0,1], \"omega\": 90, \"omega_dot\": -180, "
              "\"angular_acceleration\": 360}]}\n");
    EXPECT_EQ(formatText(r, AngleUnit::Radians),
              "samples: t, quat [w, x, y, z], omega (rad/unit t), omega_dot (rad/unit t^2), "
              "angular_acceleration (rad/unit t^2)\n"
              "         0, [1, 0, 0, 0], 3.1415926535897931, 0, 0\n"
              "         0.5, [0, 0, 0, 1], 1.5707963267948966, -3.1415926535897931, 6.2831853071795862\n");
}

TEST(CalcOutput, IsFiniteSeesEverySampleNumber) {
    CalcResult r;
    r.samples = std::vector<MotionSample>{{0.0, rotlab::Quat::identity(), 1.0, 0.0}};
    EXPECT_TRUE(isFinite(r));
    (*r.samples)[0].omegaDot = std::numeric_limits<double>::infinity();
    EXPECT_FALSE(isFinite(r));
    (*r.samples)[0].omegaDot = 0.0;
    (*r.samples)[0].angularAcceleration = std::numeric_limits<double>::quiet_NaN();
    EXPECT_FALSE(isFinite(r));
}

}  // namespace
