// `rotlab calc arcball-path`, run from the outside: a whole pointer path composed the
// window's way. The arcball over any path is one arcball from its first to its last point;
// a trackball loop leaves the cap's area as a turn about the start; a constrained drag turns
// about its axis by twice the angle between the projections; bad input is one line, exit 2.
#include "calc_process.h"

#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>
#include <numbers>
#include <string>
#include <vector>

namespace {

using nlohmann::json;
using rotlab::testing::ProcessResult;
using rotlab::testing::calc;
using rotlab::testing::calcJson;

using rotlab::testing::kPi;

std::string pixel(double x, double y) {
    char buffer[64];
    std::snprintf(buffer, sizeof buffer, "%.17g,%.17g", x, y);
    return buffer;
}

// "arcball-path --center 400,300 --radius 250 --points P..." plus `extra`.
std::vector<std::string> pathArgs(const std::vector<std::string>& points, std::vector<std::string> extra = {}) {
    std::vector<std::string> args{"arcball-path", "--center", "400,300", "--radius", "250", "--points"};
    args.insert(args.end(), points.begin(), points.end());
    args.insert(args.end(), extra.begin(), extra.end());
    return args;
}

TEST(CalcArcballPath, ArcballOverAPathIsOneArcballFromFirstToLastPoint) {
    for (const bool eye : {false, true}) {
        std::vector<std::string> extra;
        if (eye) extra.push_back("--eye");
        const json path = calcJson(pathArgs({"420,310", "500,250", "-40,700", "333,222", "470,180"}, extra));
        std::vector<std::string> one{"arcball", "--center", "400,300", "--radius", "250",
                                     "--from", "420,310", "--to", "470,180"};
        one.insert(one.end(), extra.begin(), extra.end());
        const json single = calcJson(one);
        EXPECT_EQ(path["quat"], single["quat"]);  // the very same numbers
        EXPECT_EQ(path["angle"], single["angle"]);
        EXPECT_FALSE(path.contains("residual_angle"));  // not a closed path
    }
}

// A closed loop of n moves on the pixel circle of `radius` about (cx, cy), counter-clockwise on
// the screen, ending on the very pixel it started on.
std::vector<std::string> loop(double cx, double cy, double radius, int n) {
    std::vector<std::string> points;
    for (int i = 0; i <= n; ++i) {
        const double t = 2.0 * kPi * (i % n) / n;
        points.push_back(pixel(cx + radius * std::cos(t), cy - radius * std::sin(t)));
    }
    return points;
}

TEST(CalcArcballPath, ArcballClosedLoopLeavesExactlyZero) {
    const json j = calcJson(pathArgs(loop(430, 280, 100, 200)));
    EXPECT_EQ(j["residual_angle"].get<double>(), 0.0);
    EXPECT_EQ(j["quat"], json::parse("[1,0,0,0]"));
}

TEST(CalcArcballPath, TrackballClosedLoopLeavesTheCapAreaAboutTheStart) {
    // About the circle's centre, a pixel radius of 125 = R/2 lifts to the small circle at
    // ρ = 30°: the cap's area is 2π(1 − cos ρ) sr; the 720-gon falls short of it by less than
    // 2 sin²ρ (π − (n/2) sin(2π/n)).
    constexpr int n = 720;
    const double rho = kPi / 6;
    const double cap = 2 * kPi * (1 - std::cos(rho));
    const double shortfall = 2 * std::sin(rho) * std::sin(rho) * (kPi - 0.5 * n * std::sin(2 * kPi / n));
    const json j = calcJson(pathArgs(loop(400, 300, 125, n), {"--style", "trackball", "--rad"}));
    EXPECT_NEAR(j["residual_angle"].get<double>(), cap, shortfall);
    EXPECT_NEAR(j["angle"].get<double>(), cap, shortfall);
    // The turn is about the start point v0.
    const std::vector<double> q = j["quat"].get<std::vector<double>>();
    const std::vector<double> v0 = j["v0"].get<std::vector<double>>();
    const double s = std::sqrt(q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
    EXPECT_NEAR(q[1] * v0[0] + q[2] * v0[1] + q[3] * v0[2], s, 1e-12);
}

TEST(CalcArcballPath, ConstrainedTurnsAboutTheAxisByTwiceTheAngleBetweenProjections) {
    // Constrained to the eye's y: v projects to (x, 0, z)/|…|. From the centre (0, 0, 1) to
    // (0.6, 0.2) → (0.6, 0, √0.6): the projections are atan2(0.6, √0.6) apart; θ twice that.
    const json j = calcJson(pathArgs({"400,300", "480,290", "550,250"}, {"--constrain", "y", "--rad"}));
    const double between = std::atan2(0.6, std::sqrt(1 - 0.36 - 0.04));
    EXPECT_NEAR(j["angle"].get<double>(), 2 * between, 1e-14);
    const std::vector<double> q = j["quat"].get<std::vector<double>>();
    EXPECT_NEAR(q[0], std::cos(between), 1e-15);
    EXPECT_NEAR(q[1], 0.0, 1e-15);
    EXPECT_NEAR(q[2], std::sin(between), 1e-15);
    EXPECT_NEAR(q[3], 0.0, 1e-15);
    // An explicit axis AX,AY,AZ is normalized: 0,5,0 is y.
    const json k = calcJson(pathArgs({"400,300", "480,290", "550,250"}, {"--constrain", "0,5,0", "--rad"}));
    EXPECT_EQ(j["quat"], k["quat"]);
}

TEST(CalcArcballPath, AHugeOrTinyConstraintAxisIsTheSameDirection) {
    // |axis| would overflow (1e200) or underflow (1e-170) if squared as given: scaled first,
    // both are the eye's x, as x itself is.
    const json x = calcJson(pathArgs({"400,300", "480,290", "550,250"}, {"--constrain", "x", "--rad"}));
    for (const char* axis : {"1e200,0,0", "1e-170,0,0"}) {
        const json j = calcJson(pathArgs({"400,300", "480,290", "550,250"}, {"--constrain", axis, "--rad"}));
        EXPECT_EQ(j["quat"], x["quat"]) << axis;
    }
}

TEST(CalcArcballPath, TextSaysWhichStyleAndTheArea) {
    const ProcessResult r = calc(pathArgs(loop(400, 300, 125, 90), {"--style", "trackball"}));
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_NE(r.out.find("trackball: every move counts"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("enclosed spherical area"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("residual angle about v0 (deg):"), std::string::npos) << r.out;
}

struct ArcballBadInput {
    const char* property;
    std::vector<std::string> args;
    std::string named;
};
void PrintTo(const ArcballBadInput& c, std::ostream* os) { *os << c.property; }

class CalcArcballPathBadInput : public ::testing::TestWithParam<ArcballBadInput> {};

TEST_P(CalcArcballPathBadInput, ExitsTwoWithOneLineNamingTheArgument) {
    const ArcballBadInput& c = GetParam();
    const ProcessResult r = calc(c.args);
    EXPECT_EQ(r.exitCode, 2);
    EXPECT_EQ(r.out, "");
    ASSERT_FALSE(r.err.empty());
    EXPECT_EQ(r.err.find('\n'), r.err.size() - 1) << r.err;
    EXPECT_NE(r.err.find(c.named), std::string::npos) << r.err;
}

const ArcballBadInput kArcballBadInputs[] = {
    {"MissingPoints", {"arcball-path", "--center", "1,1", "--radius", "5"}, "--points: missing"},
    {"PointsWithoutValue", {"arcball-path", "--center", "1,1", "--radius", "5", "--points"}, "--points: missing value"},
    {"BadPointIsNumbered", {"arcball-path", "--center", "1,1", "--radius", "5", "--points", "1,1", "2,2,2"},
     "--points point 1: expected 2 comma-separated numbers, got 3"},
    {"NanPoint", {"arcball-path", "--center", "1,1", "--radius", "5", "--points", "1,nan"}, "--points point 0"},
    {"UnknownStyle", {"arcball-path", "--center", "1,1", "--radius", "5", "--points", "1,1", "--style", "spin"},
     "--style: unknown style 'spin'"},
    {"UnknownAxis", {"arcball-path", "--center", "1,1", "--radius", "5", "--points", "1,1", "--constrain", "w"},
     "--constrain: unknown axis 'w'"},
    {"ZeroAxis", {"arcball-path", "--center", "1,1", "--radius", "5", "--points", "1,1", "--constrain", "0,0,0"},
     "--constrain: "},
    {"ZeroRadius", {"arcball-path", "--center", "1,1", "--radius", "0", "--points", "1,1"}, "--radius"},
};

INSTANTIATE_TEST_SUITE_P(AllKinds, CalcArcballPathBadInput, ::testing::ValuesIn(kArcballBadInputs),
                         [](const ::testing::TestParamInfo<ArcballBadInput>& param) {
                             return std::string(param.param.property);
                         });

}  // namespace
