#include "sandbox/layout.h"
#include "sandbox/pane_view.h"

#include "math/interpolation.h"
#include "math/power.h"
#include "sandbox/keyframes.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <glm/geometric.hpp>
#include <numbers>

namespace rotlab::sandbox {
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

TEST(PaneView, PiecewiseSlerpThroughAKeyOnTheSameArcHasNoJumpAndAFlatAccelerationTrace) {
    // Key B added on the arc from A to C (K at α = ½ in the window): one great arc at one
    // speed, ω⃗′ = 0 everywhere but for rounding.
    AppState s;
    const Quat a = Quat::identity();
    const Quat c = fromAxisAngle(glm::normalize(Vec3{-0.3, 1.0, 0.4}), 2.8);
    s.keys = {Rbt::fromRotation(a), Rbt::fromRotation(slerp(a, c, 0.5)), Rbt::fromRotation(c)};
    s.scheme = SplineScheme::Slerp;
    const AccelerationPlot plot = accelerationPlot(s);
    ASSERT_EQ(plot.magnitude.size(), accelerationSampleCount(3));
    for (const double m : plot.magnitude) EXPECT_LT(m, 1e-6 * plot.axis);
    ASSERT_EQ(plot.jumps.size(), 1u);
    EXPECT_EQ(plot.jumps[0].key, 1u);
    EXPECT_LT(plot.jumps[0].jump, 1e-12);
}

TEST(PaneView, PiecewiseSlerpTurningAtAKeyIsAJumpOfOmegaNotASpikeOfSamplingHeight) {
    // 1.2 rad about x, then 1.2 rad about y: ω⃗ = 1.2 x̂, then 1.2 ŷ; at key B it jumps by
    // 1.2 √2 rad per unit T, whatever the sampling (not a spike of height Δω/ΔT).
    AppState s;
    const Quat b = fromAxisAngle({1.0, 0.0, 0.0}, 1.2);
    s.keys = {Rbt::fromRotation(Quat::identity()), Rbt::fromRotation(b),
              Rbt::fromRotation(fromAxisAngle({0.0, 1.0, 0.0}, 1.2) * b)};
    s.scheme = SplineScheme::Slerp;
    const AccelerationPlot plot = accelerationPlot(s);
    ASSERT_EQ(plot.jumps.size(), 1u);
    EXPECT_NEAR(plot.jumps[0].jump, 1.2 * std::sqrt(2.0), 1e-12);
    for (const double m : plot.magnitude) EXPECT_LT(m, 1e-6 * plot.axis) << "no spike: 0 within segments";
    // The long way: the segments' ω⃗ are 2π − 1.2 about −x̂ and −ŷ.
    s.path = PowerPath::Long;
    EXPECT_NEAR(accelerationPlot(s).jumps[0].jump, (2.0 * std::numbers::pi - 1.2) * std::sqrt(2.0), 1e-12);
}

TEST(PaneView, EverySchemesAccelerationPlotSharesOneAxisAboveTheFiniteSchemesPeaks) {
    AppState s;
    s.keys = {Rbt::fromRotation(Quat::identity()), Rbt::fromRotation(fromAxisAngle({1.0, 0.0, 0.0}, 1.2)),
              Rbt::fromRotation(fromAxisAngle(glm::normalize(Vec3{0.2, 1.0, 0.3}), 2.0)),
              Rbt::fromRotation(fromAxisAngle({0.0, 0.0, 1.0}, 0.4))};
    double axis = 0.0, peakCatmullRom = 0.0, peakSquad = 0.0;
    for (const SplineScheme scheme : {SplineScheme::Slerp, SplineScheme::CatmullRom, SplineScheme::Squad}) {
        s.scheme = scheme;
        const AccelerationPlot plot = accelerationPlot(s);
        if (scheme == SplineScheme::Slerp) axis = plot.axis;
        EXPECT_EQ(plot.axis, axis) << toString(scheme) << ": one axis for all three";
        if (scheme == SplineScheme::CatmullRom) peakCatmullRom = plot.peak;
        if (scheme == SplineScheme::Squad) peakSquad = plot.peak;
        EXPECT_EQ(plot.jumps.empty(), scheme != SplineScheme::Slerp);
    }
    EXPECT_GE(axis, std::max(peakCatmullRom, peakSquad));
    EXPECT_EQ(axis, niceAxisTop(std::max(peakCatmullRom, peakSquad)));
    // The two finite peaks differ, and so do their heights on the shared axis.
    EXPECT_GT(std::abs(peakCatmullRom - peakSquad), 0.05 * axis);
}

// Three keys at a recording's uneven times: 1.2 rad about x in 0.5 s, then 1.2 rad about y
// in 2 s.
AppState unevenlyTimedTurns() {
    AppState s;
    const Quat b = fromAxisAngle({1.0, 0.0, 0.0}, 1.2);
    s.keys = {Rbt::fromRotation(Quat::identity()), Rbt::fromRotation(b),
              Rbt::fromRotation(fromAxisAngle({0.0, 1.0, 0.0}, 1.2) * b)};
    s.keyTimes = {0.0, 0.5, 2.5};
    return s;
}

TEST(PaneView, WithTheKeysTimesSlerpsJumpIsInRadiansPerSecond) {
    // ω⃗_0 = 1.2 x̂ / 0.5 s = 2.4 x̂, ω⃗_1 = 1.2 ŷ / 2 s = 0.6 ŷ: Δω = √(2.4² + 0.6²) rad/s.
    AppState s = unevenlyTimedTurns();
    s.scheme = SplineScheme::Slerp;
    const AccelerationPlot plot = accelerationPlot(s);
    ASSERT_EQ(plot.jumps.size(), 1u);
    EXPECT_NEAR(plot.jumps[0].jump, std::hypot(2.4, 0.6), 1e-12);
    EXPECT_EQ(plot.shortestSegment, 0.5);
    EXPECT_EQ(rateUnit(s), "rad/s");
    EXPECT_EQ(rateRateUnit(s), "rad/s²");
}

TEST(PaneView, WithTheKeysTimesTheSharedAccelerationAxisIsTheSchemesAtThoseTimes) {
    AppState s = unevenlyTimedTurns();
    s.keys.push_back(Rbt::fromRotation(fromAxisAngle({0.0, 0.0, 1.0}, 0.4)));
    s.keyTimes.push_back(2.6);
    std::vector<Quat> rotations;
    for (const Rbt& key : s.keys) rotations.push_back(key.r);
    const std::size_t count = accelerationSampleCount(s.keys.size());
    double peak = 0.0;
    for (const SplineScheme scheme : {SplineScheme::CatmullRom, SplineScheme::Squad})
        for (const SplineSample& sample : sampleEvenly(makeQuatSpline(rotations, scheme, s.keyTimes), count))
            peak = std::max(peak, glm::length(sample.angularAcceleration));
    for (const SplineScheme scheme : {SplineScheme::Slerp, SplineScheme::CatmullRom, SplineScheme::Squad}) {
        s.scheme = scheme;
        const AccelerationPlot plot = accelerationPlot(s);
        EXPECT_EQ(plot.axis, niceAxisTop(peak)) << toString(scheme);
        EXPECT_EQ(plot.times.front(), 0.0);
        EXPECT_EQ(plot.times.back(), 2.6) << "sampled over the keys' seconds";
    }
}

TEST(PaneView, TheAccelerationSamplesOfAThousandsOfKeysRecordingAreBounded) {
    EXPECT_EQ(accelerationSampleCount(kMaxAccelerationSamples + 1), kMaxAccelerationSamples + 1);  // each key a sample
    EXPECT_EQ(accelerationSampleCount(5000), kMaxAccelerationSamples + 1);
    EXPECT_EQ(accelerationSampleCount(100000), kMaxAccelerationSamples + 1);
}

TEST(PaneView, WhileAKeyOfARecordingIsDraggedEveryPaneShowsItAtItsOwnTime) {
    AppState s = unevenlyTimedTurns();
    s.drag = ActiveDrag{};
    s.drag->target = DragTarget::Key;
    s.drag->key = 1;
    EXPECT_EQ(shownTime(s), 0.5);
    const Quat q = paneQuatAt(s, shownTime(s));
    EXPECT_NEAR(angleBetween(normalize(q), s.keys[1].r), 0.0, 1e-12);
}

TEST(QuatPowerReadout, WithTheKeysTimesUIsTheFractionOfTheSegmentsSeconds) {
    AppState s = unevenlyTimedTurns();
    s.time = 1.0;  // segment 1, (1 − 0.5)/2 = 0.25 of the way
    const QuatPowerReadout r = quatPowerReadout(s);
    EXPECT_EQ(r.segment, 1u);
    EXPECT_DOUBLE_EQ(r.u, 0.25);
    EXPECT_NE(r.formula.find("u = (T − t_i)/(t_{i+1} − t_i)"), std::string::npos) << r.formula;
}

TEST(QuatPowerReadout, AtARecordedKeysTimeItsAntipodeIsNamedWithTheTime) {
    // The last key on the far hemisphere: the short way from B ends at −C, at C's 2.5 s.
    AppState s = unevenlyTimedTurns();
    s.keys[2].r = -s.keys[2].r;
    s.time = 2.5;
    const QuatPowerReadout r = quatPowerReadout(s);
    ASSERT_TRUE(r.antipodeOfKey.has_value());
    EXPECT_EQ(*r.antipodeOfKey, 2u);
    EXPECT_EQ(r.antipode, "q(2.5 s) = −C: the same rotation as C");
}

// `count` keys on one small loop of radius 0.3 about the origin, `selected` selected.
AppState keysOnALoop(int count, std::size_t selected) {
    AppState s;
    s.keys.clear();
    for (int k = 0; k < count; ++k) {
        const double a = 2.0 * std::numbers::pi * k / count;
        s.keys.push_back(Rbt{{0.3 * std::cos(a), 0.0, 0.3 * std::sin(a)}, Quat::identity()});
    }
    s.selectedKey = selected;
    return s;
}

TEST(PaneView, KeyDotsAreOneAKeyApartAndOneACellWhereAThousandKeysCrowd) {
    const Viewport pane{0.0, 0.0, 600.0, 500.0};
    EXPECT_EQ(keyDots(unevenlyTimedTurns(), pane, 10.0).size(), 3u);  // apart: every key
    // 5,000 keys on one small loop: one dot a 10-pixel cell, the selected key's among them.
    const AppState s = keysOnALoop(5000, 1234);
    const std::vector<KeyDot> dots = keyDots(s, pane, 10.0);
    EXPECT_LT(dots.size(), 200u);
    EXPECT_GT(dots.size(), 20u);
    EXPECT_EQ(std::count_if(dots.begin(), dots.end(), [](const KeyDot& d) { return d.selected && d.key == 1234; }), 1);
    // 100,000 keys on the same loop: every m-th projected, the same cells filled, the selected
    // key (off the stride) among them.
    const AppState many = keysOnALoop(100000, 77777);
    const std::vector<KeyDot> manyDots = keyDots(many, pane, 10.0);
    EXPECT_NEAR(static_cast<double>(manyDots.size()), static_cast<double>(dots.size()), 0.1 * static_cast<double>(dots.size()));
    EXPECT_EQ(std::count_if(manyDots.begin(), manyDots.end(), [](const KeyDot& d) { return d.selected && d.key == 77777; }), 1);
    for (std::size_t i = 0; i < dots.size(); ++i)
        for (std::size_t j = i + 1; j < dots.size(); ++j) {
            if (dots[i].selected || dots[j].selected) continue;
            const bool sameCell = std::floor(dots[i].pixel.x / 10.0) == std::floor(dots[j].pixel.x / 10.0) &&
                                  std::floor(dots[i].pixel.y / 10.0) == std::floor(dots[j].pixel.y / 10.0);
            EXPECT_FALSE(sameCell) << dots[i].key << " and " << dots[j].key;
        }
}

TEST(PaneView, TheFramingEyeShowsEveryKeysObjectInsideThePaneAndKeepsItsTurn) {
    // A recorded path 40 units long, off to one side: from the default eye most of it is out of
    // view; from the framing eye every key's position and trail tip projects inside the pane.
    AppState s;
    s.keys.clear();
    for (int k = 0; k < 200; ++k) {
        const double a = 0.05 * k;
        s.keys.push_back(Rbt{{30.0 + 20.0 * std::cos(a), 2.0 * std::sin(3.0 * a), -10.0 + 15.0 * std::sin(a)},
                             fromAxisAngle({0.0, 1.0, 0.0}, a)});
    }
    const Viewport pane{0.0, 0.0, 500.0, 400.0};
    const auto inside = [&](const Rbt& eye) {
        const PaneCamera camera = paneCamera(eye, pane);
        int count = 0;
        for (const Rbt& key : s.keys)
            for (const Vec3& offset : {Vec3{0.0}, Vec3{kTrailAxisLength, 0.0, 0.0}, Vec3{0.0, 0.0, -kTrailAxisLength}}) {
                const glm::dvec4 clip = camera.projection * camera.view * glm::dvec4(key.t + offset, 1.0);
                if (clip.w > 0.0 && std::abs(clip.x / clip.w) < 1.0 && std::abs(clip.y / clip.w) < 1.0) ++count;
            }
        return count;
    };
    EXPECT_LT(inside(s.eye), 300);
    const Rbt framed = framingEye(s);
    EXPECT_EQ(inside(framed), 600);
    EXPECT_TRUE(framed.r == s.eye.r) << "the eye keeps its turn";
}

TEST(PaneView, WhileAKeyIsDraggedTheAccelerationPlotWaitsForTheRelease) {
    AppState s;
    s.keys.push_back(Rbt::fromRotation(fromAxisAngle({0.0, 0.0, 1.0}, 0.7)));
    s.scheme = SplineScheme::CatmullRom;
    EXPECT_FALSE(accelerationPlot(s).pending);
    EXPECT_FALSE(accelerationPlot(s).magnitude.empty());
    s.drag = ActiveDrag{};  // a key's drag
    EXPECT_TRUE(accelerationPlot(s).pending);
    EXPECT_TRUE(accelerationPlot(s).magnitude.empty());
    s.drag->target = DragTarget::Eye;  // the eye's leaves the keys: the plot stays
    EXPECT_FALSE(accelerationPlot(s).pending);
}

TEST(PaneView, NiceAxisTopIsTheNextOneTwoOrFiveStep) {
    EXPECT_EQ(niceAxisTop(6.5), 10.0);
    EXPECT_EQ(niceAxisTop(41.3), 50.0);
    EXPECT_EQ(niceAxisTop(1.7), 2.0);
    EXPECT_EQ(niceAxisTop(2.0), 2.0);
    EXPECT_DOUBLE_EQ(niceAxisTop(0.03), 0.05);
    EXPECT_EQ(niceAxisTop(0.0), 1e-12);
}

TEST(PaneView, TheAccelerationSamplesIncludeEveryKey) {
    for (std::size_t n : {3u, 4u, 5u, 64u}) {
        const std::size_t k = accelerationSampleCount(n);
        EXPECT_GE(k, 65u);
        EXPECT_EQ((k - 1) % (n - 1), 0u) << n << " keys";
    }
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

namespace {

TEST(PaneView, FormulaLinesBraceTheirSubscriptsAndCatmullRomsPointsAreNotNamedE) {
    AppState s;
    s.keys.push_back(Rbt::fromRotation(fromAxisAngle({1.0, 0.0, 0.0}, 0.5)));
    s.scheme = SplineScheme::Slerp;
    EXPECT_EQ(matrixFormulaText(s), "M = (1−u) R_i + u R_{i+1}");
    EXPECT_EQ(eulerFormulaText(s), "e = (1−u) e_i + u e_{i+1}  (deg)");
    s.scheme = SplineScheme::CatmullRom;
    const std::string bezier(splineFormulaText(s));
    EXPECT_EQ(bezier, "Bézier c_i, c_i⁺, c_{i+1}⁻, c_{i+1} (slerps)");
    EXPECT_EQ(bezier.find("e_"), std::string::npos) << "e names the Euler angles";
    EXPECT_EQ(bezier.find("i+1 "), std::string::npos);
    for (const std::string_view name : {kBezierAfterName, kBezierBeforeName}) {
        EXPECT_EQ(name.find('e'), std::string::npos);
        EXPECT_EQ(name.find('d'), std::string::npos);
    }
}

}  // namespace
}  // namespace rotlab::sandbox

namespace rotlab::sandbox {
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

// At the exact flip (T = [0, â]) both ways turn 180°, about +â and −â: the toggles and the
// line under them say so in â, the unit axis the notes write the flip with, never v.
TEST(QuatPowerReadout, AtTheExactFlipTheWaysAndThePoweredLineReadPlusOrMinusAHat) {
    AppState s;
    s.keys[0].r = Quat::identity();
    s.keys[1].r = Quat{0.0, 0.0, 0.6, 0.8};  // 180° about (0, 0.6, 0.8)
    s.path = PowerPath::Short;
    QuatPowerReadout r = quatPowerReadout(s);
    EXPECT_TRUE(r.flip);
    EXPECT_EQ(r.shortWay, "short 180.0° +â");
    EXPECT_EQ(r.longWay, "long 180.0° −â (P)");
    EXPECT_EQ(r.poweredLine, "powers T (flip: about +â), short:");
    s.path = PowerPath::Long;
    r = quatPowerReadout(s);
    EXPECT_EQ(r.longWay, "long 180.0° −â (P)");
    EXPECT_EQ(r.poweredLine, "powers −T (flip: about −â), long:");
    for (const std::string& text : {r.shortWay, r.longWay, r.poweredLine}) {
        for (const char* v : {"+v", "−v", "±v", " v)", " v "}) EXPECT_EQ(text.find(v), std::string::npos) << text;
    }
    EXPECT_EQ(r.shortWayCompact, "short 180.0°");
    EXPECT_EQ(r.longWayCompact, "long 180.0°");
}

// Off the flip the ways carry no axis, and the line says which sign of w is powered.
TEST(QuatPowerReadout, OffTheFlipTheWaysCarryTheirAnglesAndThePoweredLineTheSignOfW) {
    AppState s;
    s.keys[0].r = Quat::identity();
    s.keys[1].r = fromAxisAngle(glm::normalize(Vec3{0.3, 1.0, 0.6}), 120.0 * std::numbers::pi / 180.0);
    s.path = PowerPath::Short;
    QuatPowerReadout r = quatPowerReadout(s);
    EXPECT_FALSE(r.flip);
    EXPECT_EQ(r.shortWay, "short 120.0°");
    EXPECT_EQ(r.longWay, "long 240.0° (P)");
    EXPECT_EQ(r.poweredLine, "powers T (w ≥ 0), short:");
    s.path = PowerPath::Long;
    EXPECT_EQ(quatPowerReadout(s).poweredLine, "powers −T (w ≤ 0), long:");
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
}  // namespace rotlab::sandbox
