#include "ui/layout.h"
#include "ui/pane_view.h"

#include "math/interpolation.h"
#include "math/power.h"
#include "ui/keyframes.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <glm/geometric.hpp>
#include <numbers>

namespace rotlab::ui {
namespace {

AppState halfTurnPair() {
    AppState s;
    s.keys[0] = Rbt::identity();
    s.keys[1] = Rbt::fromRotation(fromAxisAngle({0.0, 1.0, 0.0}, std::numbers::pi * 0.95));
    return s;
}

TEST(PaneView, EveryPaneShowsKeyAAtZeroAndKeyBAtOne) {
    const AppState s = halfTurnPair();
    for (const PaneKind pane : kAllPanes) {
        const Mat3 at0 = paneRotationPart(s, pane, 0.0);
        const Mat3 at1 = paneRotationPart(s, pane, 1.0);
        const Mat3 a = toMat3(s.keys[0].r), b = toMat3(s.keys[1].r);
        for (int c = 0; c < 3; ++c)
            for (int r = 0; r < 3; ++r) {
                EXPECT_NEAR(at0[c][r], a[c][r], 1e-12) << paneTitle(pane);
                EXPECT_NEAR(at1[c][r], b[c][r], 1e-12) << paneTitle(pane);
            }
    }
}

TEST(PaneView, MatrixLerpOfANearHalfTurnIsNotARotationButSlerpIs) {
    const AppState s = halfTurnPair();
    const Mat3 m = paneRotationPart(s, PaneKind::MatrixLerp, 0.5);
    EXPECT_GT(orthogonalityError(m), 0.5);
    const Mat3 q = paneRotationPart(s, PaneKind::QuatPower, 0.5);
    EXPECT_LT(orthogonalityError(q), 1e-12);
}

TEST(PaneView, SlerpAngularSpeedIsConstantAndEqualsTheTransitionAngle) {
    const AppState s = halfTurnPair();
    const SpeedCurve speed = angularSpeedCurve(s, PaneKind::QuatPower);
    ASSERT_EQ(speed.omega.size(), static_cast<std::size_t>(kSpeedSamples));
    for (const std::optional<double>& w : speed.omega) {
        ASSERT_TRUE(w);
        EXPECT_NEAR(*w, std::numbers::pi * 0.95, 1e-9);
    }
    EXPECT_FALSE(speed.undefinedAlpha);
}

TEST(PaneView, LongWayCoversTheComplementaryAngle) {
    AppState s = halfTurnPair();
    s.path = PowerPath::Long;
    for (const std::optional<double>& w : angularSpeedCurve(s, PaneKind::QuatPower).omega) {
        ASSERT_TRUE(w);
        EXPECT_NEAR(*w, std::numbers::pi * 1.05, 1e-9);
    }
}

TEST(PaneView, MatrixLerpSpeedIsNotConstant) {
    const AppState s = halfTurnPair();
    std::vector<double> speed;
    for (const std::optional<double>& w : angularSpeedCurve(s, PaneKind::MatrixLerp).omega) {
        ASSERT_TRUE(w);  // 0.95 of a half turn: det M > 0 everywhere
        speed.push_back(*w);
    }
    const auto [lo, hi] = std::minmax_element(speed.begin(), speed.end());
    EXPECT_GT(*hi, 3.0 * *lo);  // the polar rotation rushes through the middle
}

TEST(PaneView, MatrixLerpSpeedOfAnExactFlipIsUndefinedAtHalfNotZero) {
    // R_b = a half turn about y from R_a: det M(½) = 0, M(½) has no nearest rotation, so the
    // two intervals around ½ have no speed (a gap), and the curve says where and why.
    AppState s;
    s.keys[0].r = Quat::identity();
    s.keys[1].r = Quat{0.0, 0.0, 1.0, 0.0};
    const SpeedCurve curve = angularSpeedCurve(s, PaneKind::MatrixLerp);
    ASSERT_TRUE(curve.undefinedAlpha);
    EXPECT_EQ(*curve.undefinedAlpha, 0.5);
    EXPECT_LT(std::abs(curve.undefinedDet), 1e-12);
    const std::size_t half = curve.omega.size() / 2;
    EXPECT_FALSE(curve.omega[half - 1]);
    EXPECT_FALSE(curve.omega[half]);
    int defined = 0;
    for (const std::optional<double>& w : curve.omega) defined += w ? 1 : 0;
    EXPECT_EQ(defined, static_cast<int>(curve.omega.size()) - 2);
}

TEST(PaneView, QuatPaneAxisStaysContinuousOverAlphaInLongMode) {
    // A 170° pair the long way turns 190°: past 180° the folded axis-angle would flip â and
    // show 170° again; the pane's reading keeps â and lets θ grow to 190°.
    AppState s;
    s.keys[0].r = Quat::identity();
    s.keys[1].r = fromAxisAngle({0.0, 1.0, 0.0}, 170.0 * std::numbers::pi / 180.0);
    s.path = PowerPath::Long;
    AxisAngle previous = quatPaneAxisAngle(s, 0.01);
    for (int i = 2; i <= 100; ++i) {
        const AxisAngle now = quatPaneAxisAngle(s, i / 100.0);
        ASSERT_TRUE(now.hasAxis);
        EXPECT_GT(glm::dot(now.axis, previous.axis), 0.999) << "α = " << i / 100.0;
        EXPECT_GT(now.angle, previous.angle);
        previous = now;
    }
    EXPECT_NEAR(previous.angle, 190.0 * std::numbers::pi / 180.0, 1e-12);
    EXPECT_NEAR(previous.axis.y, -1.0, 1e-12);
    // The short way reads 170° about +y at α = 1.
    s.path = PowerPath::Short;
    const AxisAngle shortWay = quatPaneAxisAngle(s, 1.0);
    EXPECT_NEAR(shortWay.angle, 170.0 * std::numbers::pi / 180.0, 1e-12);
    EXPECT_NEAR(shortWay.axis.y, 1.0, 1e-12);
}

TEST(PaneView, LongAtAnExactFlipTurnsTheOtherWayInThePane) {
    // R_b R_a⁻¹ a flip (w = 0): the toggle changes the motion, 180° about +v̂ or −v̂.
    AppState s;
    s.keys[0].r = Quat::identity();
    s.keys[1].r = Quat{0.0, 0.0, 0.0, 1.0};
    const Quat shortHalf = slerp(s.keys[0].r, s.keys[1].r, 0.5, PowerPath::Short);
    s.path = PowerPath::Long;
    const AxisAngle longHalf = quatPaneAxisAngle(s, 0.5);
    EXPECT_GT(shortHalf.z, 0.7);
    EXPECT_NEAR(longHalf.axis.z, -1.0, 1e-12);
    EXPECT_NEAR(longHalf.angle, std::numbers::pi / 2.0, 1e-12);
}

TEST(PaneView, SlerpTrailStaysOnTheSphereAndMatrixTrailCutsInside) {
    const AppState s = halfTurnPair();
    const std::vector<Vec3> slerpTrail = paneTrail(s, PaneKind::QuatPower);
    const std::vector<Vec3> matrixTrail = paneTrail(s, PaneKind::MatrixLerp);
    ASSERT_EQ(slerpTrail.size(), static_cast<std::size_t>(kTrailSamples));
    for (const Vec3& p : slerpTrail) EXPECT_NEAR(glm::length(p), kTrailAxisLength, 1e-12);
    const Vec3 middle = matrixTrail[matrixTrail.size() / 2];
    EXPECT_LT(glm::length(middle), 0.2 * kTrailAxisLength);  // a chord through (near) the centre
}

TEST(PaneView, TrailAxisAvoidsTheRotationAxis) {
    AppState s = halfTurnPair();  // about y: the y tip would not move
    EXPECT_NE(trailAxis(s), 1);
    s.keys[1] = Rbt::fromRotation(fromAxisAngle({1.0, 0.0, 0.0}, 1.0));
    EXPECT_NE(trailAxis(s), 0);
}

TEST(PaneView, CameraViewIsTheEyesInverse) {
    AppState s;
    s.eye = Rbt{{1.0, 2.0, 5.0}, fromAxisAngle({0.0, 1.0, 0.0}, 0.3)};
    const PaneCamera camera = paneCamera(s.eye, {0.0, 0.0, 400.0, 600.0});
    const Mat4 product = camera.view * s.eye.matrix();
    for (int c = 0; c < 4; ++c)
        for (int r = 0; r < 4; ++r) EXPECT_NEAR(product[c][r], c == r ? 1.0 : 0.0, 1e-12);
}

TEST(PaneView, ArcballCircleIsCentredOnTheTargetKeyInObjectEyeFrame) {
    AppState s;
    s.keys[1].t = {0.0, 0.0, 0.0};
    s.eye = Rbt{{0.0, 0.0, 6.0}, Quat::identity()};  // looking straight at the origin
    const Viewport vp{100.0, 50.0, 400.0, 600.0};
    const auto circle = arcballCircle(s, vp);
    ASSERT_TRUE(circle);
    EXPECT_NEAR(circle->center.x, 300.0, 1e-9);
    EXPECT_NEAR(circle->center.y, 350.0, 1e-9);
    // The field of view across the 400 px width: the unit sphere at distance 6 spans
    // 200 px / (6 tan(fov/2)).
    EXPECT_NEAR(circle->radius, 200.0 / (6.0 * std::tan(kFieldOfViewRadians / 2.0)), 1e-9);
}

TEST(PaneView, NearestRotationRecoversTheRotationOfAScaledRotation) {
    const Quat q = normalize(Quat{0.3, -0.5, 0.2, 0.7});
    const Mat3 scaled = toMat3(q) * Mat3(glm::dvec3(1.0, 0.0, 0.0), glm::dvec3(0.0, 2.0, 0.0),
                                         glm::dvec3(0.0, 0.0, 0.5));
    // A = R S with S symmetric positive: the polar rotation is R.
    const Mat3 symmetric = toMat3(q) * Mat3(2.0) ;
    const auto r = nearestRotation(symmetric);
    ASSERT_TRUE(r);
    EXPECT_NEAR(angleBetween(*r, q), 0.0, 1e-9);
    EXPECT_TRUE(nearestRotation(scaled));
    EXPECT_FALSE(nearestRotation(Mat3(0.0)));
}

// The quaternion pane's |ω⃗′| trace, as its plot scales it: each value over the trace's height.
std::vector<double> accelerationTraceHeights(const AppState& s) {
    const SpeedCurve curve = angularSpeedCurve(s, PaneKind::QuatPower);
    const double step = endTime(s) / static_cast<double>(curve.omega.size());
    double speedPeak = 0.0, accelPeak = 0.0;
    for (const std::optional<double>& w : curve.omega) speedPeak = std::max(speedPeak, w.value_or(0.0));
    const std::vector<std::optional<double>> accel = angularAcceleration(curve, step);
    for (const std::optional<double>& a : accel) accelPeak = std::max(accelPeak, a.value_or(0.0));
    const double scale = accelerationPlotScale(accelPeak, speedPeak, step);
    std::vector<double> heights;
    for (const std::optional<double>& a : accel) {
        if (a) heights.push_back(*a / scale);
    }
    return heights;
}

TEST(PaneView, PiecewiseSlerpThroughAKeyOnTheSameArcDrawsAFlatAccelerationTraceNotNoise) {
    // Key B added on the arc from A to C (K at α = ½ in the window): one great arc at one
    // speed, ω⃗′ = 0 everywhere but for rounding, which the trace must not blow up to its height.
    AppState s;
    const Quat a = Quat::identity();
    const Quat c = fromAxisAngle(glm::normalize(Vec3{-0.3, 1.0, 0.4}), 2.8);
    s.keys = {Rbt::fromRotation(a), Rbt::fromRotation(slerp(a, c, 0.5)), Rbt::fromRotation(c)};
    s.scheme = SplineScheme::Slerp;
    const std::vector<double> heights = accelerationTraceHeights(s);
    ASSERT_FALSE(heights.empty());
    for (const double h : heights) EXPECT_LT(h, 1e-3);
}

TEST(PaneView, PiecewiseSlerpTurningAtAKeyDrawsItsSpikeToTheTraceTop) {
    // The axis turns at key B: ω⃗ jumps there, the trace's one spike fills it.
    AppState s;
    const Quat b = fromAxisAngle({1.0, 0.0, 0.0}, 1.2);
    s.keys = {Rbt::fromRotation(Quat::identity()), Rbt::fromRotation(b),
              Rbt::fromRotation(fromAxisAngle({0.0, 1.0, 0.0}, 1.2) * b)};
    s.scheme = SplineScheme::Slerp;
    const std::vector<double> heights = accelerationTraceHeights(s);
    ASSERT_FALSE(heights.empty());
    EXPECT_GT(*std::max_element(heights.begin(), heights.end()), 0.8);
    EXPECT_EQ(std::count_if(heights.begin(), heights.end(), [](double h) { return h > 1e-3; }), 1);
}

}  // namespace
TEST(PaneView, TitlesNameTheSplineSchemeEachPaneInterpolatesWithWhenThereAreMoreThanTwoKeys) {
    AppState s;
    // Two keys: the scheme changes nothing, the titles are the notes' names.
    s.scheme = SplineScheme::Squad;
    EXPECT_EQ(paneTitle(PaneKind::MatrixLerp, s), "Matrix lerp");
    EXPECT_EQ(paneTitle(PaneKind::QuatPower, s), "Quaternion power");
    s.keys.push_back(Rbt::fromRotation(fromAxisAngle({1.0, 0.0, 0.0}, 0.5)));
    EXPECT_EQ(paneTitle(PaneKind::MatrixLerp, s), "Matrix entries, Catmull-Rom");
    EXPECT_EQ(paneTitle(PaneKind::EulerLerp, s), "Euler angles, Catmull-Rom (intrinsic XYZ)");
    EXPECT_EQ(paneTitle(PaneKind::QuatPower, s), "Quaternion squad");
    s.scheme = SplineScheme::CatmullRom;
    EXPECT_EQ(paneTitle(PaneKind::QuatPower, s), "Quaternion catmull-rom");
    // Piecewise slerp over three keys keeps the two-key names: each segment is one.
    s.scheme = SplineScheme::Slerp;
    EXPECT_EQ(paneTitle(PaneKind::MatrixLerp, s), "Matrix lerp");
    EXPECT_EQ(paneTitle(PaneKind::EulerLerp, s), "Euler lerp (intrinsic XYZ)");
    EXPECT_EQ(paneTitle(PaneKind::QuatPower, s), "Quaternion power");
}

}  // namespace rotlab::ui

namespace rotlab::ui {
namespace {

// The quaternion pane writes the power out: T = R_b R_a⁻¹ named with T, θ read as
// 2·atan2(|v|, w) with its numbers, and T^α = [cos(αθ/2), â sin(αθ/2)] with αθ.
TEST(QuatPowerReadout, NamesTTheAtan2ReadingAndThePowerWithTheDefaultStatesNumbers) {
    const AppState s;  // α = 0.5, key A the identity, key B 140° about (−0.3, 1, 0.4)
    const QuatPowerReadout r = quatPowerReadout(s);
    EXPECT_EQ(r.formula, "q(α) = (R_b R_a⁻¹)^α R_a");
    EXPECT_EQ(r.transitionName, "T = R_b R_a⁻¹");
    EXPECT_EQ(r.thetaFormula, "θ = 2·atan2(|v|, w)");
    EXPECT_EQ(r.thetaValues, "= 2·atan2(0.940, 0.342) = 140.0°");
    EXPECT_EQ(r.powerFormula, "T^α = [cos(αθ/2), â sin(αθ/2)]");
    EXPECT_EQ(r.powerValues, "αθ 70.0°: [cos 35.0°, â sin 35.0°]");
    EXPECT_FALSE(r.negated);
    EXPECT_TRUE(r.antipode.empty());
    // The numbers behind the text: T, θ, the power and q = T^α R_a.
    const Quat t = normalize(s.keys[1].r * inverse(s.keys[0].r));
    EXPECT_EQ(r.transition, t);
    EXPECT_NEAR(r.theta, 140.0 * std::numbers::pi / 180.0, 1e-12);
    const Vec3 axis = t.vec() / glm::length(t.vec());
    const double half = 0.5 * 0.5 * r.theta;
    EXPECT_NEAR(r.power.w, std::cos(half), 1e-15);
    for (int i = 0; i < 3; ++i) EXPECT_NEAR(r.power.vec()[i], axis[i] * std::sin(half), 1e-15);
    const Quat q = r.power * s.keys[0].r;
    const Quat pane = paneQuatAt(s, 0.5);
    EXPECT_NEAR(q.w, pane.w, 1e-15);
    for (int i = 0; i < 3; ++i) EXPECT_NEAR(q.vec()[i], pane.vec()[i], 1e-15);
    EXPECT_EQ(r.q, pane);
}

TEST(QuatPowerReadout, TheLongWayReadsThetaOfMinusTOver180) {
    AppState s;
    s.path = PowerPath::Long;
    s.time = 0.25;
    const QuatPowerReadout r = quatPowerReadout(s);
    EXPECT_TRUE(r.negated);
    EXPECT_EQ(r.thetaFormula, "θ of −T = 2·atan2(|v|, w)");
    EXPECT_EQ(r.thetaValues, "= 2·atan2(0.940, -0.342) = 220.0°");
    EXPECT_EQ(r.powerFormula, "(−T)^α = [cos(αθ/2), â sin(αθ/2)]");
    EXPECT_EQ(r.powerValues, "αθ 55.0°: [cos 27.5°, â sin 27.5°]");
}

TEST(QuatPowerReadout, MoreKeysNameTheSegmentsKeysAndU) {
    AppState s;
    s.keys = {Rbt::identity(), Rbt::fromRotation(fromAxisAngle({0.0, 1.0, 0.0}, 1.0)),
              Rbt::fromRotation(fromAxisAngle({1.0, 0.0, 0.0}, 1.0))};
    s.time = 1.25;
    const QuatPowerReadout r = quatPowerReadout(s);
    EXPECT_EQ(r.segment, 1u);
    EXPECT_NEAR(r.u, 0.25, 1e-15);
    EXPECT_EQ(r.transitionName, "T = c_2 c_1⁻¹");
    EXPECT_EQ(r.powerFormula, "T^u = [cos(uθ/2), â sin(uθ/2)]");
    EXPECT_EQ(r.q, paneQuatAt(s, 1.25));
}

// The euler-odd-path demo's keys (demos/euler-odd-path.json): the short way from A ends at −B.
AppState eulerOddPath() {
    AppState s;
    s.keys[0] = Rbt::fromRotation({0.12092238132398768, 0.9446039478901318, -0.22188846840275747, 0.20944370822536448});
    s.keys[1] = Rbt::fromRotation({0.25973604843989434, -0.8431324835125489, 0.44274875033211364, -0.16011978162032953});
    return s;
}

TEST(QuatPowerReadout, AtAlphaOneOfTheOddPathDemoSaysQIsMinusBTheSameRotationAsB) {
    AppState s = eulerOddPath();
    s.time = 1.0;
    const QuatPowerReadout r = quatPowerReadout(s);
    ASSERT_TRUE(r.antipodeOfKey);
    EXPECT_EQ(*r.antipodeOfKey, 1u);
    EXPECT_EQ(r.q, -s.keys[1].r);
    EXPECT_EQ(r.antipode, "q(1) = −B: the same rotation as B");
    // The pane's 210.1° about â and the inspector's 149.9° for B, said to be the same turn.
    EXPECT_EQ(r.antipodeAngle, "θ 210.1° about â = B's 149.9° about −â");
    EXPECT_NEAR(quatPaneAxisAngle(s, 1.0).angle * 180.0 / std::numbers::pi, 210.1, 0.05);
    EXPECT_NEAR(toAxisAngle(s.keys[1].r).angle * 180.0 / std::numbers::pi, 149.9, 0.05);
    // The short way's θ (of T) stays 52.5°, and nothing is said away from the key.
    EXPECT_NE(r.thetaValues.find("= 52.5°"), std::string::npos) << r.thetaValues;
    s.time = 0.999;
    EXPECT_TRUE(quatPowerReadout(s).antipode.empty());
    s.time = 0.0;
    EXPECT_TRUE(quatPowerReadout(s).antipode.empty());
}

TEST(MatrixReadout, NotARotationForKeys06DegreesApartPrintsTheDeviationsDigits) {
    const Quat a = Quat::identity();
    const Quat b = fromAxisAngle({0.0, 1.0, 0.0}, 0.6 * std::numbers::pi / 180.0);
    const MatrixLerp m = lerpMatrix(a, b, 0.5);
    ASSERT_FALSE(m.isRotation());
    EXPECT_NE(deviationText(m.orthogonalityError), "0.0000");
    char expected[32];
    std::snprintf(expected, sizeof expected, "%.1e", m.orthogonalityError);
    EXPECT_EQ(deviationText(m.orthogonalityError), expected);
    EXPECT_EQ(deviationText(2.7e-5), "2.7e-05");
    // det M = 1 − 1.4e-05 (not "1.0000" beside NOT A ROTATION).
    EXPECT_EQ(determinantText(m.det).rfind("1 − ", 0), 0u) << determinantText(m.det);
    EXPECT_EQ(determinantText(1.0 - 1.4e-5), "1 − 1.4e-05");
    // Far from the tolerance, four decimals as before; a rotation's rounding noise reads 0.0000.
    EXPECT_EQ(deviationText(0.3), "0.3000");
    EXPECT_EQ(deviationText(1e-16), "0.0000");
    EXPECT_EQ(determinantText(0.5), " 0.5000");
    EXPECT_EQ(determinantText(1.0), " 1.0000");
}

}  // namespace
}  // namespace rotlab::ui
