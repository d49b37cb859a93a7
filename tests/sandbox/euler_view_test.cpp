// The Euler pane's readout, gimbal rings and turns one by one (sandbox/euler_view.h).
#include "sandbox/euler_view.h"

#include "sandbox/pane_view.h"

#include <gtest/gtest.h>

#include <cmath>
#include <glm/geometric.hpp>
#include <numbers>

namespace rotlab::sandbox {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

Quat euler(double a1, double a2, double a3, EulerConvention c = {}) {
    return fromEuler(Vec3{a1, a2, a3} * kDeg, c);
}

double quatDistance(const Quat& a, const Quat& b) {
    return std::min(glm::length(glm::dvec4(a.w - b.w, a.x - b.x, a.y - b.y, a.z - b.z)),
                    glm::length(glm::dvec4(a.w + b.w, a.x + b.x, a.y + b.y, a.z + b.z)));
}

TEST(EulerReadout, LockFlagIsAboutTheAnglesShownNowNotTheKeys) {
    // Key B is locked (a2 = 90°), key A the identity: at α = 0 the shown angles are (0, 0, 0).
    AppState s;
    s.keys[0].r = Quat{1, 0, 0, 0};
    s.keys[1].r = euler(10, 90, 0);
    s.time = 0.0;
    const EulerReadout r = eulerReadout(s);
    EXPECT_FALSE(r.locked);
    EXPECT_FALSE(r.nearLock);
    s.time = 1.0;
    EXPECT_TRUE(eulerReadout(s).locked);
}

TEST(EulerReadout, SmallTurnWithLargeAngleSwingWarnsNearLockWithTheRatio) {
    // A 5° rotation whose Euler angles swing 78° must not read "gimbal lock: no" alone.
    AppState s;
    s.keys[0].r = euler(0, 89, 0);
    s.keys[1].r = euler(78.7186, 84.9012, -78.675);
    for (double alpha : {0.0, 0.5, 1.0}) {
        s.time = alpha;
        const EulerReadout r = eulerReadout(s);
        EXPECT_FALSE(r.locked) << alpha;
        EXPECT_TRUE(r.nearLock) << alpha;
        ASSERT_TRUE(r.ratio.has_value());
        // ‖Δe‖ ≈ 111° against a turn of about 5°: the angles move > 10× faster than the object.
        EXPECT_GT(*r.ratio, 10.0) << alpha;
        EXPECT_NEAR(r.angleRate, std::sqrt(78.7186 * 78.7186 + 4.0988 * 4.0988 + 78.675 * 78.675) * kDeg, 1e-3);
    }
}

TEST(EulerReadout, AwayFromTheLockTheRatioIsAboutOneForOneAxis) {
    AppState s;
    s.keys[0].r = Quat{1, 0, 0, 0};
    s.keys[1].r = euler(60, 0, 0);
    s.time = 0.3;
    const EulerReadout r = eulerReadout(s);
    EXPECT_FALSE(r.nearLock);
    ASSERT_TRUE(r.ratio.has_value());
    EXPECT_NEAR(*r.ratio, 1.0, 1e-6);
}

TEST(EulerReadout, ProperEulerIsNearLockNearZero) {
    AppState s;
    s.euler = intrinsic(EulerOrder::ZXZ);
    s.keys[0].r = euler(30, 5, 20, s.euler);
    s.keys[1].r = euler(30, 5, 20, s.euler);
    EXPECT_TRUE(eulerReadout(s).nearLock);
    EXPECT_NEAR(eulerReadout(s).singular, 0.0, 0.0);
}

TEST(GimbalRings, InnerRingCarriesTheObjectInEveryConvention) {
    for (EulerOrder o : kAllEulerOrders) {
        for (EulerConvention c : {intrinsic(o), extrinsic(o)}) {
            const Vec3 a = Vec3{25, 40, -70} * kDeg;
            const auto rings = gimbalRings(c, a, false);
            const Mat3 r = toMat3(fromEuler(a, c));
            for (int col = 0; col < 3; ++col)
                for (int row = 0; row < 3; ++row)
                    ASSERT_NEAR(rings[2].frame[col][row], r[col][row], 1e-14) << toString(c);
            // Outermost turns about a fixed coordinate axis: the first (intrinsic) or third.
            const int fixedTurn = c.frame == EulerFrame::Intrinsic ? 0 : 2;
            EXPECT_EQ(rings[0].turn, fixedTurn);
            Vec3 e{0.0};
            e[eulerAxis(o, fixedTurn)] = 1.0;
            EXPECT_LT(glm::length(ringAxis(rings[0]) - e), 1e-15);
        }
    }
}

TEST(GimbalRings, AtTheLockTheOuterAndInnerRingShareAPlaneAndAreHighlighted) {
    for (EulerOrder o : {EulerOrder::XYZ, EulerOrder::ZYX, EulerOrder::ZXZ}) {
        for (EulerConvention c : {intrinsic(o), extrinsic(o)}) {
            const double middle = isProperEuler(o) ? 0.0 : 90.0;
            const Vec3 a = Vec3{30, middle, 50} * kDeg;
            const auto rings = gimbalRings(c, a, true);
            EXPECT_NEAR(std::abs(glm::dot(ringAxis(rings[0]), ringAxis(rings[2]))), 1.0, 1e-12)
                << toString(c);
            EXPECT_TRUE(rings[0].highlighted);
            EXPECT_FALSE(rings[1].highlighted);
            EXPECT_TRUE(rings[2].highlighted);
            // The lost axis is perpendicular to every ring's axis.
            const Vec3 lost = lostAxis(c, a);
            EXPECT_NEAR(glm::length(lost), 1.0, 1e-12);
            for (const GimbalRing& ring : rings) EXPECT_NEAR(glm::dot(lost, ringAxis(ring)), 0.0, 1e-12);
        }
    }
    // Intrinsic XYZ at a2 = 90°, a1 = 0: the rings turn about x, y and x; z is lost.
    EXPECT_EQ(lostAxisText(intrinsic(EulerOrder::XYZ), {0, 90 * kDeg, 0}), "lost axis (0.00, 0.00, 1.00)");
}

TEST(TurnsOneByOne, AllThreeTurnsMakeTheRotationAndIntrinsicXyzIsExtrinsicZyxReversed) {
    const Vec3 a = Vec3{30, -50, 70} * kDeg;
    const TurnStep in = turnsOneByOne(intrinsic(EulerOrder::XYZ), a, 3.0);
    const TurnStep ex = turnsOneByOne(extrinsic(EulerOrder::ZYX), {a[2], a[1], a[0]}, 3.0);
    EXPECT_LT(quatDistance(in.rotation, fromEuler(a, intrinsic(EulerOrder::XYZ))), 1e-15);
    EXPECT_LT(quatDistance(in.rotation, ex.rotation), 1e-15);
    EXPECT_EQ(in.current, 3);
}

TEST(TurnsOneByOne, IntrinsicTurnsAboutTheMovedAxisExtrinsicAboutTheFixedOne) {
    const Vec3 a = Vec3{90, 40, 0} * kDeg;
    // Halfway through the second turn: intrinsic XYZ turns about y moved by Rx(90°) = z.
    const TurnStep in = turnsOneByOne(intrinsic(EulerOrder::XYZ), a, 1.5);
    EXPECT_EQ(in.current, 1);
    EXPECT_LT(glm::length(in.axis - Vec3{0, 0, 1}), 1e-15);
    EXPECT_LT(quatDistance(in.rotation, euler(90, 20, 0)), 1e-15);
    // Extrinsic XYZ turns about the fixed y.
    const TurnStep ex = turnsOneByOne(extrinsic(EulerOrder::XYZ), a, 1.5);
    EXPECT_LT(glm::length(ex.axis - Vec3{0, 1, 0}), 1e-15);
    EXPECT_LT(quatDistance(ex.rotation, euler(90, 20, 0, extrinsic(EulerOrder::XYZ))), 1e-15);
    // Step 0 is the identity.
    EXPECT_LT(quatDistance(turnsOneByOne(intrinsic(EulerOrder::XYZ), a, 0.0).rotation, Quat{1, 0, 0, 0}), 1e-15);
}

TEST(EulerReadout, WithTheKeysTimesOmegaAndTheAngleRateArePerSecondOnEverySegment) {
    // Keys at 0, 0.5 and 2.5 s. At T = 2.2 s (segment 1, past the first second) the object
    // turns; ‖de/dT‖ = ‖e_C − e_B‖ / 2 s, and ω is the turn's rate by a small difference.
    AppState s;
    s.keys = {Rbt::identity(), Rbt::fromRotation(euler(20, 10, 0)), Rbt::fromRotation(euler(60, 30, 40))};
    s.keyTimes = {0.0, 0.5, 2.5};
    s.scheme = SplineScheme::Slerp;
    s.time = 2.2;
    const EulerReadout r = eulerReadout(s);
    const Vec3 eB = toEuler(s.keys[1].r, s.euler).angles, eC = toEuler(s.keys[2].r, s.euler).angles;
    EXPECT_NEAR(r.angleRate, glm::length(eC - eB) / 2.0, 1e-12);
    constexpr double d = 1e-3;
    const double omega = angleBetween(normalize(paneEulerAt(s, 2.2 - d).q), normalize(paneEulerAt(s, 2.2 + d).q)) / (2 * d);
    EXPECT_GT(omega, 0.1);
    EXPECT_NEAR(r.omega, omega, 1e-5 * omega);
    ASSERT_TRUE(r.ratio.has_value());
    EXPECT_NEAR(*r.ratio, r.angleRate / r.omega, 1e-12);
}

}  // namespace
}  // namespace rotlab::sandbox
