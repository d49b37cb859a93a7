// Runs the built `rotlab calc` binary and checks what it prints and how it exits.
#include "calc_process.h"

#include <gtest/gtest.h>

#include <algorithm>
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
const double kC45 = std::cos(kPi / 4), kS45 = std::sin(kPi / 4);
// A quarter turn about z, as the shell would type it.
const std::string kQuarterZ = "0.70710678118654757,0,0,0.70710678118654757";

void expectNumbers(const json& actual, const std::vector<double>& expected, double tolerance) {
    ASSERT_TRUE(actual.is_array()) << actual.dump();
    ASSERT_EQ(actual.size(), expected.size()) << actual.dump();
    for (std::size_t i = 0; i < expected.size(); ++i)
        EXPECT_NEAR(actual[i].get<double>(), expected[i], tolerance) << "item " << i << " of " << actual.dump();
}

// ---- good input ---------------------------------------------------------------------------

TEST(CalcMul, TwoQuarterTurnsAboutZMakeAHalfTurn) {
    const json j = calcJson({"mul", kQuarterZ, kQuarterZ});
    expectNumbers(j["quat"], {0, 0, 0, 1}, 1e-15);
}

TEST(CalcMul, ProductIsTheNotesFormulaOnNonUnitInput) {
    // [1,1,0,0][1,0,1,0] = [1 - 0, (0,1,0) + (1,0,0) + (1,0,0)x(0,1,0)] = [1, 1, 1, 1]
    const json j = calcJson({"mul", "1,1,0,0", "1,0,1,0"});
    expectNumbers(j["quat"], {1, 1, 1, 1}, 0.0);
}

TEST(CalcInv, IsConjugateOverNormSquared) {
    expectNumbers(calcJson({"inv", "2,0,0,0"})["quat"], {0.5, 0, 0, 0}, 0.0);
    expectNumbers(calcJson({"inv", "0,1,2,2"})["quat"], {0, -1.0 / 9, -2.0 / 9, -2.0 / 9}, 1e-17);
}

TEST(CalcArguments, NegativeNumbersAreValuesNotFlags) {
    expectNumbers(calcJson({"inv", "-1,0,0,0"})["quat"], {-1, 0, 0, 0}, 0.0);
    expectNumbers(calcJson({"rotate", "1,0,0,0", "-1,-2,-3"})["vector"], {-1, -2, -3}, 1e-15);
}

TEST(CalcNormalize, DividesByTheNorm) {
    expectNumbers(calcJson({"normalize", "0,3,0,4"})["quat"], {0, 0.6, 0, 0.8}, 2.3e-16);  // 2 ulp
}

TEST(CalcPow, DefaultPathIsDirectSoANegativeWGoesTheLongWay) {
    // Q = [cos 135°, 0, 0, sin 135°]: θ = 270° about z as given; Q^½ is 135° about z.
    const std::string q = "-0.70710678118654757,0,0,0.70710678118654757";
    expectNumbers(calcJson({"pow", q, "0.5"})["quat"],
                  {std::cos(3 * kPi / 8), 0, 0, std::sin(3 * kPi / 8)}, 1e-15);
    // Short: the antipode [cos 45°, 0, 0, −sin 45°] = −90° about z; half of it is −45°.
    expectNumbers(calcJson({"pow", q, "0.5", "--path", "short"})["quat"],
                  {std::cos(kPi / 8), 0, 0, -std::sin(kPi / 8)}, 1e-15);
}

TEST(CalcPow, NormalizesItsInputFirst) {
    expectNumbers(calcJson({"pow", "0,0,0,5", "0.5"})["quat"], {kC45, 0, 0, kS45}, 1e-15);
}

TEST(CalcSlerp, MidpointOfIdentityAndHalfTurnIsQuarterTurn) {
    expectNumbers(calcJson({"slerp", "1,0,0,0", "0,0,0,1", "0.5"})["quat"], {kC45, 0, 0, kS45}, 1e-15);
}

TEST(CalcSlerp, DefaultPathIsShortEvenWhenKeyBHasNegativeW) {
    // QB is the antipode of a quarter turn about z: the short way passes 45° about z.
    const std::string qb = "-0.70710678118654757,0,0,-0.70710678118654757";
    expectNumbers(calcJson({"slerp", "1,0,0,0", qb, "0.5"})["quat"],
                  {std::cos(kPi / 8), 0, 0, std::sin(kPi / 8)}, 1e-15);
    // Direct (= long here): the transition as given is 270° about −z (θ/2 = atan2(|v|, w) =
    // 135°, v̂ = −z); half of it is 135° about −z, the other way round.
    expectNumbers(calcJson({"slerp", "1,0,0,0", qb, "0.5", "--path=direct"})["quat"],
                  {std::cos(3 * kPi / 8), 0, 0, -std::sin(3 * kPi / 8)}, 1e-15);
    expectNumbers(calcJson({"slerp", "1,0,0,0", qb, "0.5", "--path", "long"})["quat"],
                  {std::cos(3 * kPi / 8), 0, 0, -std::sin(3 * kPi / 8)}, 1e-15);
}

TEST(CalcNlerp, SymmetricMidpointMatchesSlerp) {
    expectNumbers(calcJson({"nlerp", "1,0,0,0", "0,0,0,1", "0.5"})["quat"], {kC45, 0, 0, kS45}, 1e-15);
}

TEST(CalcLerpMatrix, HalfwayToAHalfTurnIsNotARotation) {
    const json j = calcJson({"lerp-matrix", "1,0,0,0", "0,0,1,0", "0.5"});
    // (I + diag(−1, 1, −1)) / 2 = diag(0, 1, 0)
    ASSERT_TRUE(j["matrix"].is_array());
    ASSERT_EQ(j["matrix"].size(), 3u);
    expectNumbers(j["matrix"][0], {0, 0, 0}, 1e-16);
    expectNumbers(j["matrix"][1], {0, 1, 0}, 1e-16);
    expectNumbers(j["matrix"][2], {0, 0, 0}, 1e-16);
    EXPECT_NEAR(j["det"].get<double>(), 0.0, 1e-16);
    EXPECT_NEAR(j["orthogonality_error"].get<double>(), std::sqrt(2.0), 1e-15);
    const ProcessResult text = calc({"lerp-matrix", "1,0,0,0", "0,0,1,0", "0.5"});
    EXPECT_NE(text.out.find("not a rotation"), std::string::npos) << text.out;
}

TEST(CalcLerpMatrix, EndpointIsARotationAndTheTextSaysSo) {
    const json j = calcJson({"lerp-matrix", "1,0,0,0", kQuarterZ, "1"});
    EXPECT_NEAR(j["det"].get<double>(), 1.0, 1e-15);
    EXPECT_NEAR(j["orthogonality_error"].get<double>(), 0.0, 1e-15);
    const ProcessResult text = calc({"lerp-matrix", "1,0,0,0", kQuarterZ, "1"});
    EXPECT_EQ(text.out.find("not a rotation"), std::string::npos) << text.out;
}

TEST(CalcLerpEuler, HalfwayToAQuarterTurnAboutXIsFortyFiveDegrees) {
    const json j = calcJson({"lerp-euler", "1,0,0,0", "0.70710678118654757,0.70710678118654757,0,0", "0.5"});
    expectNumbers(j["euler"], {45, 0, 0}, 1e-12);
    expectNumbers(j["quat"], {std::cos(kPi / 8), std::sin(kPi / 8), 0, 0}, 1e-15);
    EXPECT_EQ(j["order"], "XYZ");
}

TEST(CalcLerpEuler, OrderOptionIsUsedAndReported) {
    EXPECT_EQ(calcJson({"lerp-euler", "1,0,0,0", kQuarterZ, "0.5", "--order", "ZYX"})["order"], "ZYX");
}

TEST(CalcRotate, QuarterTurnAboutZTakesXToY) {
    expectNumbers(calcJson({"rotate", kQuarterZ, "1,0,0"})["vector"], {0, 1, 0}, 1e-15);
}

TEST(CalcToMatrix, QuarterTurnAboutZ) {
    const json m = calcJson({"to-matrix", kQuarterZ})["matrix"];
    expectNumbers(m[0], {0, -1, 0}, 1e-15);
    expectNumbers(m[1], {1, 0, 0}, 1e-15);
    expectNumbers(m[2], {0, 0, 1}, 1e-15);
}

TEST(CalcFromMatrix, KnownQuarterTurnAboutZReadRowMajor) {
    expectNumbers(calcJson({"from-matrix", "0,-1,0,1,0,0,0,0,1"})["quat"], {kC45, 0, 0, kS45}, 1e-15);
}

TEST(CalcFromMatrix, HalfTurnAboutXHasZeroW) {
    expectNumbers(calcJson({"from-matrix", "1,0,0,0,-1,0,0,0,-1"})["quat"], {0, 1, 0, 0}, 1e-15);
}

TEST(CalcAxisAngle, FromAxisAngleNormalizesTheAxis) {
    expectNumbers(calcJson({"from-axis-angle", "0,0,5,90"})["quat"], {kC45, 0, 0, kS45}, 1e-15);
}

TEST(CalcAxisAngle, ToAxisAngleOfAQuarterTurn) {
    const json j = calcJson({"to-axis-angle", kQuarterZ});
    expectNumbers(j["axis"], {0, 0, 1}, 1e-15);
    EXPECT_NEAR(j["angle"].get<double>(), 90.0, 1e-12);
}

TEST(CalcAxisAngle, IdentityHasNoAxis) {
    const json j = calcJson({"to-axis-angle", "1,0,0,0"});
    ASSERT_TRUE(j.contains("axis"));
    EXPECT_TRUE(j["axis"].is_null());
    EXPECT_EQ(j["angle"].get<double>(), 0.0);
    const ProcessResult text = calc({"to-axis-angle", "1,0,0,0"});
    EXPECT_NE(text.out.find("no axis"), std::string::npos) << text.out;
}

TEST(CalcAxisAngle, NegativeWFlipsTheAxisToKeepTheAngleInZeroToPi) {
    // [−cos 45°, 0, 0, −sin 45°] is the antipode of a quarter turn about +z.
    const json j = calcJson({"to-axis-angle", "-0.70710678118654757,0,0,-0.70710678118654757"});
    expectNumbers(j["axis"], {0, 0, 1}, 1e-15);
    EXPECT_NEAR(j["angle"].get<double>(), 90.0, 1e-12);
}

TEST(CalcUnits, RadFlagReadsAndWritesRadians) {
    const json deg = calcJson({"from-axis-angle", "0,0,1,90"});
    const json rad = calcJson({"from-axis-angle", "0,0,1,1.5707963267948966", "--rad"});
    EXPECT_EQ(deg["quat"], rad["quat"]);
    EXPECT_NEAR(calcJson({"to-axis-angle", kQuarterZ, "--rad"})["angle"].get<double>(), kPi / 2, 1e-15);
    expectNumbers(calcJson({"to-euler", kQuarterZ, "--rad"})["euler"], {0, 0, kPi / 2}, 1e-15);
    expectNumbers(calcJson({"to-euler", kQuarterZ})["euler"], {0, 0, 90}, 1e-12);
}

TEST(CalcEuler, FromEulerTurnsAboutTheOrdersFirstAxisFirst) {
    expectNumbers(calcJson({"from-euler", "90,0,0"})["quat"], {kC45, kS45, 0, 0}, 1e-15);
    expectNumbers(calcJson({"from-euler", "90,0,0", "--order", "ZYX"})["quat"], {kC45, 0, 0, kS45}, 1e-15);
    // XYZ: Rx(90) Ry(90) = [c, s, 0, 0][c, 0, s, 0] = [c², cs, cs, cs] = [½, ½, ½, ½]
    expectNumbers(calcJson({"from-euler", "90,90,0"})["quat"], {0.5, 0.5, 0.5, 0.5}, 1e-15);
}

TEST(CalcEuler, ToEulerRoundTripsInTheSameOrder) {
    const json q = calcJson({"from-euler", "10,20,30", "--order", "YZX"})["quat"];
    const std::string qText = q[0].dump() + "," + q[1].dump() + "," + q[2].dump() + "," + q[3].dump();
    const json e = calcJson({"to-euler", qText, "--order", "YZX"});
    expectNumbers(e["euler"], {10, 20, 30}, 1e-12);
    EXPECT_EQ(e["order"], "YZX");
    EXPECT_EQ(e["gimbal_lock"], false);
}

TEST(CalcEuler, MiddleAngleOfNinetyDegreesIsFlaggedAsGimbalLock) {
    // Rx(10) Ry(90): the half angles' sines and cosines, typed out.
    const json q = calcJson({"from-euler", "10,90,0"})["quat"];
    const std::string qText = q[0].dump() + "," + q[1].dump() + "," + q[2].dump() + "," + q[3].dump();
    const json e = calcJson({"to-euler", qText});
    EXPECT_EQ(e["gimbal_lock"], true);
    EXPECT_NEAR(e["euler"][1].get<double>(), 90.0, 1e-6);
    const ProcessResult text = calc({"to-euler", qText});
    const std::size_t line = text.out.find("gimbal lock:");
    ASSERT_NE(line, std::string::npos) << text.out;
    EXPECT_EQ(text.out.substr(text.out.find('\n', line) - 3, 3), "yes") << text.out;
}

TEST(CalcEuler, ExtrinsicXyzIsIntrinsicZyxWithTheAnglesReversed) {
    const json ex = calcJson({"from-euler", "10,20,30", "--extrinsic"});
    const json in = calcJson({"from-euler", "30,20,10", "--order", "ZYX"});
    EXPECT_EQ(ex["extrinsic"], true);
    EXPECT_EQ(in["extrinsic"], false);
    EXPECT_EQ(ex["order"], "XYZ");
    expectNumbers(ex["quat"], in["quat"].get<std::vector<double>>(), 1e-15);
    // SciPy's Rotation.from_euler('xyz', [10, 20, 30], degrees=True).as_quat(), scalar last.
    expectNumbers(ex["quat"], {0.95154852464378847, 0.038134576474850149, 0.18930785741200001,
                               0.23929833774473031}, 1e-15);
}

// SciPy's rule for a sequence's case: Rotation.from_euler('xyz', ...) is extrinsic, 'XYZ'
// intrinsic, 'xYz' an error. A lower-case order with --extrinsic is extrinsic as well.
TEST(CalcEuler, LowerCaseOrderIsExtrinsicAsInSciPyAndMixedCaseIsRefused) {
    const json flag = calcJson({"from-euler", "10,20,30", "--extrinsic"});
    for (const std::vector<std::string>& extra : std::vector<std::vector<std::string>>{
             {"--order", "xyz"}, {"--order", "xyz", "--extrinsic"}}) {
        std::vector<std::string> args{"from-euler", "10,20,30"};
        args.insert(args.end(), extra.begin(), extra.end());
        const json lower = calcJson(args);
        EXPECT_EQ(lower["extrinsic"], true);
        EXPECT_EQ(lower["order"], "XYZ");
        EXPECT_EQ(lower["quat"], flag["quat"]);
    }
    // to-euler and lerp-euler read the case the same way.
    const json e = calcJson({"to-euler", kQuarterZ, "--order", "zyz"});
    EXPECT_EQ(e["extrinsic"], true);
    EXPECT_EQ(calcJson({"lerp-euler", "1,0,0,0", kQuarterZ, "0.5", "--order", "zxz"})["extrinsic"], true);
    EXPECT_EQ(calcJson({"lerp-euler", "1,0,0,0", kQuarterZ, "0.5", "--order", "ZXZ"})["extrinsic"], false);
    const ProcessResult mixed = calc({"from-euler", "10,20,30", "--order", "xYz"});
    EXPECT_EQ(mixed.exitCode, 2);
    EXPECT_EQ(std::count(mixed.err.begin(), mixed.err.end(), '\n'), 1) << mixed.err;
    EXPECT_NE(mixed.err.find("--order: 'xYz' mixes upper and lower case"), std::string::npos) << mixed.err;
}

TEST(CalcEuler, ProperEulerOrderRoundTripsInItsRange) {
    // ZXZ (40, 120, -70): a2 in [0, 180].
    const json q = calcJson({"from-euler", "40,120,-70", "--order", "ZXZ"})["quat"];
    const std::string qText = q[0].dump() + "," + q[1].dump() + "," + q[2].dump() + "," + q[3].dump();
    expectNumbers(calcJson({"to-euler", qText, "--order", "ZXZ"})["euler"], {40, 120, -70}, 1e-12);
    const json ex = calcJson({"to-euler", qText, "--order", "ZXZ", "--extrinsic"});
    // Extrinsic ZXZ reads the reversed product: the same angles reversed.
    expectNumbers(ex["euler"], {-70, 120, 40}, 1e-12);
    EXPECT_EQ(ex["extrinsic"], true);
}

TEST(CalcEuler, ProperEulerLockAtZeroPutsTheTurnInA1) {
    const json e = calcJson({"to-euler", kQuarterZ, "--order", "ZYZ"});
    EXPECT_EQ(e["gimbal_lock"], true);
    expectNumbers(e["euler"], {90, 0, 0}, 1e-12);
    const json ex = calcJson({"to-euler", kQuarterZ, "--order", "ZYZ", "--extrinsic"});
    EXPECT_EQ(ex["gimbal_lock"], true);
    expectNumbers(ex["euler"], {90, 0, 0}, 1e-12);
}

TEST(CalcEuler, LerpEulerTakesTheConvention) {
    const json j = calcJson({"lerp-euler", "1,0,0,0", kQuarterZ, "0.5", "--order", "XZX", "--extrinsic"});
    EXPECT_EQ(j["order"], "XZX");
    EXPECT_EQ(j["extrinsic"], true);
}

TEST(CalcEuler, HelpStatesEveryConventionsFormula) {
    for (const char* sub : {"from-euler", "to-euler", "lerp-euler"}) {
        const ProcessResult r = calc({sub, "--help"});
        ASSERT_EQ(r.exitCode, 0);
        for (const char* line : {"XYZ    R = Rx(a1) Ry(a2) Rz(a3)   R = Rz(a3) Ry(a2) Rx(a1)",
                                 "ZYX    R = Rz(a1) Ry(a2) Rx(a3)   R = Rx(a3) Ry(a2) Rz(a1)",
                                 "ZXZ    R = Rz(a1) Rx(a2) Rz(a3)   R = Rz(a3) Rx(a2) Rz(a1)",
                                 "XYX    R = Rx(a1) Ry(a2) Rx(a3)   R = Rx(a3) Ry(a2) Rx(a1)"})
            EXPECT_NE(r.out.find(line), std::string::npos) << sub << ": " << line;
        EXPECT_NE(r.out.find("--extrinsic"), std::string::npos) << sub;
    }
}

TEST(CalcEuler, UnknownOrderIsOneLineAndExitTwo) {
    const ProcessResult r = calc({"to-euler", "1,0,0,0", "--order", "XXY"});
    EXPECT_EQ(r.exitCode, 2);
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    EXPECT_NE(r.err.find("ZYZ"), std::string::npos) << r.err;
}

TEST(CalcFromTwoVectors, XToYIsAQuarterTurnAboutZ) {
    expectNumbers(calcJson({"from-two-vectors", "2,0,0", "0,3,0"})["quat"], {kC45, 0, 0, kS45}, 1e-15);
}

TEST(CalcFromTwoVectors, OppositeVectorsGiveAHalfTurnAboutAPerpendicularAxis) {
    const json q = calcJson({"from-two-vectors", "1,0,0", "-1,0,0"})["quat"];
    EXPECT_NEAR(q[0].get<double>(), 0.0, 1e-15);
    EXPECT_NEAR(q[1].get<double>(), 0.0, 1e-15);  // axis ⟂ x
    EXPECT_NEAR(std::hypot(q[2].get<double>(), q[3].get<double>()), 1.0, 1e-15);
}

TEST(CalcAngleBetween, IdentityAndQuarterTurnAreNinetyDegreesApart) {
    EXPECT_NEAR(calcJson({"angle-between", "1,0,0,0", kQuarterZ})["angle"].get<double>(), 90.0, 1e-12);
    // Antipodes are the same rotation: zero apart.
    EXPECT_NEAR(calcJson({"angle-between", kQuarterZ, "-0.70710678118654757,0,0,-0.70710678118654757"})["angle"]
                    .get<double>(),
                0.0, 1e-12);
}

TEST(CalcRbt, ComposeIsT1PlusR1T2AndR1R2) {
    const json j = calcJson({"rbt-compose", "1,0,0", kQuarterZ, "1,0,0", "1,0,0,0"});
    expectNumbers(j["translation"], {1, 1, 0}, 1e-15);
    expectNumbers(j["quat"], {kC45, 0, 0, kS45}, 1e-15);
}

TEST(CalcRbt, InverseIsMinusRInverseTAndRInverse) {
    const json j = calcJson({"rbt-inv", "1,0,0", kQuarterZ});
    expectNumbers(j["translation"], {0, 1, 0}, 1e-15);  // −R(−90° z)(1,0,0) = −(0,−1,0)
    expectNumbers(j["quat"], {kC45, 0, 0, -kS45}, 1e-15);
}

TEST(CalcArcball, DragFromCentreToRimIsAHalfTurn) {
    const json j = calcJson({"arcball", "--center", "100,100", "--radius", "100", "--from", "100,100",
                             "--to", "200,100"});
    expectNumbers(j["v0"], {0, 0, 1}, 0.0);
    expectNumbers(j["v1"], {1, 0, 0}, 0.0);
    expectNumbers(j["quat"], {0, 0, 1, 0}, 1e-15);  // [v0·v1, v0×v1] = [0, (0,1,0)]
    EXPECT_NEAR(j["angle"].get<double>(), 180.0, 1e-12);  // φ = 90°, θ = 2φ
}

TEST(CalcArcball, DragUpTiltsAboutMinusXAndThetaIsTwicePhi) {
    // Half the radius up (pixels grow down): v1 = (0, ½, √¾), φ = 30°, θ = 60°.
    const json j = calcJson({"arcball", "--center", "100,100", "--radius", "100", "--from", "100,100",
                             "--to", "100,50"});
    expectNumbers(j["v1"], {0, 0.5, std::sqrt(0.75)}, 1e-15);
    expectNumbers(j["quat"], {std::sqrt(0.75), -0.5, 0, 0}, 1e-15);
    EXPECT_NEAR(j["angle"].get<double>(), 60.0, 1e-12);
}

TEST(CalcArcball, EyeModeSwapsTheOrder) {
    const json j = calcJson({"arcball", "--center", "100,100", "--radius", "100", "--from", "100,100",
                             "--to", "100,50", "--eye"});
    expectNumbers(j["quat"], {std::sqrt(0.75), 0.5, 0, 0}, 1e-15);  // [v0·v1, v1×v0]
}

TEST(CalcArcball, TextShowsThatTheNotesPureProductIsTheAntipode) {
    const ProcessResult r = calc({"arcball", "--center", "100,100", "--radius", "100", "--from",
                                  "100,100", "--to", "200,100"});
    EXPECT_EQ(r.exitCode, 0);
    EXPECT_NE(r.out.find("[0,v1][0,v0] = [0, 0, -1, 0] is the antipode"), std::string::npos) << r.out;
}

TEST(CalcJson, NumbersHaveSeventeenSignificantDigits) {
    const ProcessResult r = calc({"from-axis-angle", "0,0,1,90", "--json"});
    EXPECT_NE(r.out.find("0.70710678118654757"), std::string::npos) << r.out;
}

TEST(CalcJson, IsOneObjectOnOneLine) {
    const ProcessResult r = calc({"to-matrix", kQuarterZ, "--json"});
    ASSERT_FALSE(r.out.empty());
    EXPECT_EQ(r.out.find('\n'), r.out.size() - 1);
    EXPECT_TRUE(json::parse(r.out).is_object());
}

TEST(CalcArguments, GlobalSwitchesMayPrecedeTheSubcommand) {
    const ProcessResult r = calc({"--json", "--rad", "to-axis-angle", kQuarterZ});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_NEAR(json::parse(r.out)["angle"].get<double>(), kPi / 2, 1e-15);
}

TEST(CalcArguments, DoubleDashEndsTheFlags) {
    const ProcessResult r = calc({"inv", "--json", "--", "-1,0,0,0"});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    expectNumbers(json::parse(r.out)["quat"], {-1, 0, 0, 0}, 0.0);
    EXPECT_EQ(calc({"inv", "--", "--json"}).exitCode, 2);  // after "--", "--json" is a value
}

// ---- every subcommand: its documented keys, exactly -----------------------------------------

struct SubcommandCase {
    std::vector<std::string> args;
    std::vector<std::string> keys;  // the --json keys, in order
};

const std::vector<SubcommandCase> kEverySubcommand = {
    {{"mul", "1,0,0,0", "0,1,0,0"}, {"quat"}},
    {{"inv", "1,2,3,4"}, {"quat"}},
    {{"normalize", "1,2,3,4"}, {"quat"}},
    {{"pow", "1,2,3,4", "0.3"}, {"quat"}},
    {{"slerp", "1,0,0,0", "0,1,0,0", "0.3"}, {"quat"}},
    {{"nlerp", "1,0,0,0", "0,1,0,0", "0.3"}, {"quat"}},
    {{"lerp-matrix", "1,0,0,0", "0,1,0,0", "0.3"}, {"matrix", "det", "orthogonality_error"}},
    {{"lerp-euler", "1,0,0,0", "0,1,0,0", "0.3"}, {"quat", "euler", "order", "extrinsic"}},
    {{"rotate", "1,2,3,4", "1,0,0"}, {"vector"}},
    {{"to-matrix", "1,2,3,4"}, {"matrix"}},
    {{"from-matrix", "1,0,0,0,1,0,0,0,1"}, {"quat"}},
    {{"to-axis-angle", "1,2,3,4"}, {"axis", "angle"}},
    {{"from-axis-angle", "1,1,0,30"}, {"quat"}},
    {{"to-euler", "1,2,3,4"}, {"euler", "order", "extrinsic", "gimbal_lock"}},
    {{"from-euler", "10,20,30"}, {"quat", "order", "extrinsic"}},
    {{"snippet", "1,2,3,4", "--lang", "eigen"}, {"snippet"}},
    {{"from-two-vectors", "1,0,0", "0,0,1"}, {"quat"}},
    {{"angle-between", "1,0,0,0", "1,2,3,4"}, {"angle"}},
    {{"rbt-compose", "1,2,3", "1,0,0,0", "4,5,6", "0,1,0,0"}, {"quat", "translation"}},
    {{"rbt-inv", "1,2,3", "1,2,3,4"}, {"quat", "translation"}},
    {{"arcball", "--center", "5,5", "--radius", "4", "--from", "4,4", "--to", "7,6"},
     {"quat", "angle", "v0", "v1"}},
    {{"arcball-path", "--center", "5,5", "--radius", "4", "--points", "4,4", "7,6", "4,4"},
     {"quat", "angle", "v0", "v1", "residual_angle"}},
};

TEST(CalcEverySubcommand, JsonHasExactlyTheKeysItsHelpDocumentsInThatOrder) {
    for (const SubcommandCase& c : kEverySubcommand) {
        SCOPED_TRACE(c.args[0]);
        std::vector<std::string> args = c.args;
        args.push_back("--json");
        const ProcessResult r = calc(args);
        ASSERT_EQ(r.exitCode, 0) << r.err;
        std::vector<std::string> keys;
        const nlohmann::ordered_json parsed = nlohmann::ordered_json::parse(r.out);
        for (const auto& [key, value] : parsed.items()) keys.push_back(key);
        EXPECT_EQ(keys, c.keys) << r.out;

        const ProcessResult help = calc({c.args[0], "--help"});
        ASSERT_EQ(help.exitCode, 0);
        std::string documented = "(--json keys:";
        for (const std::string& key : c.keys) documented += " " + key;
        EXPECT_NE(help.out.find(documented + ")"), std::string::npos) << help.out;
    }
}

TEST(CalcEverySubcommand, TextOutputSucceedsWithNothingOnStderr) {
    for (const SubcommandCase& c : kEverySubcommand) {
        SCOPED_TRACE(c.args[0]);
        const ProcessResult r = calc(c.args);
        EXPECT_EQ(r.exitCode, 0);
        EXPECT_EQ(r.err, "");
        EXPECT_FALSE(r.out.empty());
    }
}

TEST(CalcEverySubcommand, HelpStartsWithItsUsageLine) {
    for (const SubcommandCase& c : kEverySubcommand) {
        SCOPED_TRACE(c.args[0]);
        const ProcessResult r = calc({c.args[0], "--help"});
        EXPECT_EQ(r.exitCode, 0);
        EXPECT_EQ(r.out.rfind("usage: rotlab calc " + c.args[0] + " ", 0), 0u) << r.out;
        EXPECT_EQ(r.err, "");
    }
}

TEST(CalcHelp, OverviewListsEverySubcommand) {
    const ProcessResult r = calc({"--help"});
    ASSERT_EQ(r.exitCode, 0);
    for (const SubcommandCase& c : kEverySubcommand)
        EXPECT_NE(r.out.find("\n  " + c.args[0] + " "), std::string::npos) << c.args[0];
}

TEST(CalcHelp, HelpWinsOverOtherwiseBadArguments) {
    const ProcessResult r = calc({"slerp", "garbage", "--help"});
    EXPECT_EQ(r.exitCode, 0);
    EXPECT_EQ(r.out.rfind("usage: rotlab calc slerp", 0), 0u);
}

// ---- bad input: exit 2, one line on stderr naming the argument, nothing on stdout ----------

struct BadInput {
    const char* property;             // the test's name
    std::vector<std::string> args;    // after "calc"
    std::string named;                // what the one line must mention
};

void PrintTo(const BadInput& c, std::ostream* os) { *os << c.property; }

class CalcBadInput : public ::testing::TestWithParam<BadInput> {};

TEST_P(CalcBadInput, ExitsTwoWithOneLineNamingTheArgumentAndNoOutput) {
    const BadInput& c = GetParam();
    const ProcessResult r = calc(c.args);
    EXPECT_EQ(r.exitCode, 2);
    EXPECT_EQ(r.out, "");
    ASSERT_FALSE(r.err.empty());
    EXPECT_EQ(r.err.find('\n'), r.err.size() - 1) << r.err;  // exactly one line
    EXPECT_EQ(r.err.rfind("rotlab: ", 0), 0u) << r.err;
    EXPECT_NE(r.err.find(c.named), std::string::npos) << r.err;
}

const BadInput kBadInputs[] = {
    {"WrongCountNamesQ1", {"mul", "1,0,0", "1,0,0,0"}, "Q1: expected 4 comma-separated numbers, got 3"},
    {"NotANumberNamesAlpha", {"pow", "1,0,0,0", "half"}, "ALPHA: 'half' is not a number"},
    {"TrailingGarbageIsNotANumber", {"pow", "1,0,0,0", "0.5x"}, "ALPHA"},
    {"NanNamesQBAndItem", {"slerp", "1,0,0,0", "nan,0,0,0", "0.5"}, "QB (item 1 of 4): 'nan' is not finite"},
    {"InfinityNamesV", {"rotate", "1,0,0,0", "1,inf,0"}, "V (item 2 of 3)"},
    {"OverflowNamesAlpha", {"slerp", "1,0,0,0", "0,1,0,0", "1e999"}, "ALPHA"},
    {"EmptyItemNamesQ1", {"mul", "1,,0,0", "1,0,0,0"}, "Q1 (item 2 of 4): empty"},
    {"ZeroQuaternionNamesQ", {"normalize", "0,0,0,0"}, "Q: the zero quaternion"},
    {"ZeroQuaternionToBeNormalizedNamesQB", {"slerp", "1,0,0,0", "0,-0,0,0", "0.5"}, "QB: the zero quaternion"},
    {"ZeroAxisNamesTheAxisAngle", {"from-axis-angle", "0,0,0,90"}, "AX,AY,AZ,ANGLE: the axis is the zero vector"},
    {"ZeroVectorNamesU", {"from-two-vectors", "0,0,0", "1,0,0"}, "U: the zero vector"},
    {"UnknownOrderNamesOrder", {"to-euler", "1,0,0,0", "--order", "XXY"}, "--order: unknown order 'XXY'"},
    {"UnknownPathNamesPath", {"pow", "1,0,0,0", "0.5", "--path", "sideways"}, "--path: unknown path 'sideways'"},
    {"NonRotationMatrixNamesM", {"from-matrix", "1,2,3,4,5,6,7,8,9"}, "M: matrix is not a rotation"},
    {"ReflectionIsNotARotation", {"from-matrix", "-1,0,0,0,1,0,0,0,1"}, "M: matrix is not a rotation"},
    {"MatrixWrongCountNamesM", {"from-matrix", "1,0,0,0,1,0,0,0"}, "M: expected 9 comma-separated numbers, got 8"},
    {"EulerWrongCountNamesAngles", {"from-euler", "10,20"}, "A1,A2,A3: expected 3"},
    {"MissingArgumentNamesAlpha", {"slerp", "1,0,0,0", "0,1,0,0"}, "missing argument ALPHA"},
    {"MissingRequiredOptionNamesTo", {"arcball", "--center", "1,1", "--radius", "5", "--from", "1,1"}, "--to: missing"},
    {"OptionWithoutValueNamesPath", {"pow", "1,0,0,0", "0.5", "--path"}, "--path: missing value"},
    {"OptionFollowedByFlagNamesCenter", {"arcball", "--center", "--radius", "5"}, "--center: missing value"},
    {"BadPixelNamesCenter", {"arcball", "--center", "1", "--radius", "5", "--from", "1,1", "--to", "2,2"}, "--center: expected 2"},
    {"NonPositiveRadiusNamesRadius", {"arcball", "--center", "1,1", "--radius", "0", "--from", "1,1", "--to", "2,2"}, "--radius: '0' is not positive"},
    {"UnknownSubcommandIsNamed", {"spin", "1,0,0,0"}, "unknown subcommand 'spin'"},
    {"MissingSubcommand", {}, "missing subcommand"},
    {"UnknownFlagIsNamed", {"mul", "1,0,0,0", "1,0,0,0", "--fast"}, "unknown flag '--fast'"},
    {"OtherSubcommandsOptionIsUnknown", {"mul", "1,0,0,0", "1,0,0,0", "--order", "XYZ"}, "unknown flag '--order'"},
    {"ExtraArgumentIsNamed", {"inv", "1,0,0,0", "2"}, "unexpected extra argument '2'"},
    {"RepeatedOptionIsNamed", {"pow", "1,0,0,0", "0.5", "--path", "short", "--path", "long"}, "--path: given more than once"},
    {"SwitchWithValueIsNamed", {"inv", "1,0,0,0", "--json=yes"}, "--json: takes no value"},
    {"NewlineInInputStaysOneLine", {"inv", "1,0,0,\n0"}, "Q (item 4 of 4)"},
    {"OverflowingResultIsRefusedNotPrinted", {"rbt-compose", "1e308,0,0", "1,0,0,0", "1e308,0,0", "1,0,0,0"}, "calc rbt-compose: the result is not finite"},
    {"ZeroBlendOfNlerpNamesTheSubcommand", {"nlerp", "1,0,0,0", "1,0,0,0", "0.5", "--path", "long"}, "calc nlerp: "},
};

INSTANTIATE_TEST_SUITE_P(AllKinds, CalcBadInput, ::testing::ValuesIn(kBadInputs),
                         [](const ::testing::TestParamInfo<BadInput>& param) {
                             return std::string(param.param.property);
                         });

}  // namespace
