// Euler angles: all six intrinsic orders, round trips, gimbal lock.
#include "math/euler.h"

#include "test_support.h"

#define GLM_ENABLE_EXPERIMENTAL
#include <glm/gtx/euler_angles.hpp>

#include <cmath>
#include <numbers>

namespace rotlab {
namespace {

using namespace rotlab::testing;
constexpr double kPi = std::numbers::pi;

// The textbook matrix about coordinate axis 0/1/2, independent of the quaternion code.
Mat3 axisMatrix(int axis, double angle) {
    const double c = std::cos(angle), s = std::sin(angle);
    Mat3 m(1.0);  // m[col][row]
    const int i = (axis + 1) % 3, j = (axis + 2) % 3;
    m[i][i] = c;
    m[j][i] = -s;
    m[i][j] = s;
    m[j][j] = c;
    return m;
}

int axisIndex(char letter) {
    return letter - 'X';
}

// R = R_first(a1) R_second(a2) R_third(a3) built from matrices.
Mat3 eulerMatrix(const Vec3& a, EulerOrder order) {
    const std::string_view name = toString(order);
    return axisMatrix(axisIndex(name[0]), a[0]) * axisMatrix(axisIndex(name[1]), a[1]) *
           axisMatrix(axisIndex(name[2]), a[2]);
}

Vec3 randomAngles(Random& rnd, double middleLimit) {
    return {rnd.uniform(-kPi, kPi), rnd.uniform(-middleLimit, middleLimit), rnd.uniform(-kPi, kPi)};
}

TEST(Euler, OrderMeansIntrinsicProductFirstLetterFirst) {
    Random rnd;
    for (EulerOrder order : kAllEulerOrders) {
        for (int n = 0; n < kSweep / 6; ++n) {
            const Vec3 a = randomAngles(rnd, kPi);
            ASSERT_LE(maxDiff(toMat3(fromEuler(a, order)), eulerMatrix(a, order)), kChain)
                << toString(order);
        }
    }
}

TEST(Euler, XyzMatchesGlmEulerAngleXyz) {
    // glm::eulerAngleXYZ(t1, t2, t3) = Rx(t1) Ry(t2) Rz(t3): an independent oracle.
    Random rnd;
    for (int n = 0; n < kSweep; ++n) {
        const Vec3 a = randomAngles(rnd, kPi);
        ASSERT_LE(maxDiff(toMat3(fromEuler(a, EulerOrder::XYZ)),
                          Mat3(glm::eulerAngleXYZ(a[0], a[1], a[2]))),
                  kChain);
        ASSERT_LE(maxDiff(toMat3(fromEuler(a, EulerOrder::ZYX)),
                          Mat3(glm::eulerAngleZYX(a[0], a[1], a[2]))),
                  kChain);
    }
}

TEST(Euler, HardCodedSingleAxisCases) {
    const double h = 0.70710678118654752440;
    EXPECT_LE(maxDiff(fromEuler({kPi / 2, 0, 0}, EulerOrder::XYZ), Quat{h, h, 0, 0}), kFewUlps);
    EXPECT_LE(maxDiff(fromEuler({0, kPi / 2, 0}, EulerOrder::XYZ), Quat{h, 0, h, 0}), kFewUlps);
    EXPECT_LE(maxDiff(fromEuler({kPi / 2, 0, 0}, EulerOrder::ZXY), Quat{h, 0, 0, h}), kFewUlps);
    // XYZ (90°, 90°, 0): Rx(90°) Ry(90°) sends z ↦ Rx(x) = x.
    EXPECT_LE(maxDiff(rotate(fromEuler({kPi / 2, kPi / 2, 0}), {0, 0, 1}), Vec3{1, 0, 0}),
              kFewUlps);
    // ... and y ↦ Rx(y) = z, while x ↦ Rx(−z) = y.
    EXPECT_LE(maxDiff(rotate(fromEuler({kPi / 2, kPi / 2, 0}), {0, 1, 0}), Vec3{0, 0, 1}),
              kFewUlps);
    EXPECT_LE(maxDiff(rotate(fromEuler({kPi / 2, kPi / 2, 0}), {1, 0, 0}), Vec3{0, 1, 0}),
              kFewUlps);
    const EulerAngles e = toEuler(fromAxisAngle({0, 1, 0}, 0.5), EulerOrder::XYZ);
    EXPECT_LE(maxDiff(e.angles, Vec3{0, 0.5, 0}), kFewUlps);
    EXPECT_FALSE(e.gimbalLock);
    EXPECT_EQ(e.order, EulerOrder::XYZ);
}

TEST(Euler, AllSixOrdersRoundTripFromQuaternions) {
    Random rnd;
    for (EulerOrder order : kAllEulerOrders) {
        for (int n = 0; n < kSweep / 6; ++n) {
            const Quat q = rnd.unitQuat();
            const EulerAngles e = toEuler(q, order);
            ASSERT_GE(e.angles[1], -kPi / 2);
            ASSERT_LE(e.angles[1], kPi / 2);
            for (int i : {0, 2}) {
                ASSERT_GT(e.angles[i], -kPi - kFewUlps);
                ASSERT_LE(e.angles[i], kPi);
            }
            // atan2 of matrix entries, then three factors: a chain.
            ASSERT_LE(maxDiffUpToSign(fromEuler(e.angles, order), q), kChain) << toString(order);
        }
    }
}

TEST(Euler, AllSixOrdersRoundTripFromAngles) {
    // Away from the lock (|a2| ≤ π/2 − 0.1) the angles come back themselves. The middle angle
    // is atan2(R_ik, cos a2) with cos a2 ≥ sin 0.1: a chain of roundings over cos a2.
    Random rnd;
    for (EulerOrder order : kAllEulerOrders) {
        for (int n = 0; n < kSweep / 6; ++n) {
            const Vec3 a = randomAngles(rnd, kPi / 2 - 0.1);
            const EulerAngles e = toEuler(fromEuler(a, order), order);
            ASSERT_FALSE(e.gimbalLock);
            ASSERT_LE(maxDiff(e.angles, a), 10 * kChain) << toString(order);
        }
    }
}

TEST(Euler, GimbalLockIsFlaggedWithFiniteAnglesThatRebuildTheRotation) {
    Random rnd;
    for (EulerOrder order : kAllEulerOrders) {
        for (double middle : {kPi / 2, -kPi / 2}) {
            for (int n = 0; n < 500; ++n) {
                const Vec3 a{rnd.uniform(-kPi, kPi), middle, rnd.uniform(-kPi, kPi)};
                const Quat q = fromEuler(a, order);
                const EulerAngles e = toEuler(q, order);
                ASSERT_TRUE(e.gimbalLock) << toString(order);
                ASSERT_TRUE(std::isfinite(e.angles[0]) && std::isfinite(e.angles[1]) &&
                            std::isfinite(e.angles[2]));
                ASSERT_EQ(e.angles[2], 0.0);  // all of a1 ± a3 put in a1
                ASSERT_NEAR(e.angles[1], middle, kChain);
                ASSERT_LE(maxDiffUpToSign(fromEuler(e.angles, order), q), kChain)
                    << toString(order);
            }
        }
    }
}

TEST(Euler, NearTheLockRebuildsAtRoundingLevel) {
    // cos a2 from 1e-3 down to 1e-8: not flagged. a1 is read from entries of size cos a2 and
    // loses ε/cos a2 (2e-10 at 1e-6), but a3 is read after undoing that a1, so the rebuilt
    // rotation stays a chain of roundings. (Regression: it was 1.1e-10 off at cos a2 = 1e-6.)
    Random rnd;
    for (EulerOrder order : kAllEulerOrders) {
        for (int n = 0; n < 1000; ++n) {
            const double gap = std::pow(10.0, rnd.uniform(-8, -3));
            const Vec3 a{rnd.uniform(-kPi, kPi), (n % 2 ? 1 : -1) * (kPi / 2 - gap),
                         rnd.uniform(-kPi, kPi)};
            const Quat q = fromEuler(a, order);
            const EulerAngles e = toEuler(q, order);
            ASSERT_FALSE(e.gimbalLock) << toString(order) << " gap " << gap;
            ASSERT_LE(maxDiffUpToSign(fromEuler(e.angles, order), q), kChain)
                << toString(order) << " gap " << gap;
        }
    }
}

TEST(Euler, InsideTheLockWidthRebuildsWithinIt) {
    // Within 1e-9 rad of ±90° the lock is flagged and a3 = 0: the rotation is rebuilt to
    // within the lock width (its a1 ± a3 coupling is exact only at ±90° itself).
    for (EulerOrder order : kAllEulerOrders) {
        const Vec3 a{0.3, kPi / 2 - 1e-10, -0.7};
        const Quat q = fromEuler(a, order);
        const EulerAngles e = toEuler(q, order);
        EXPECT_TRUE(e.gimbalLock) << toString(order);
        EXPECT_EQ(e.angles[2], 0.0);
        EXPECT_LE(maxDiffUpToSign(fromEuler(e.angles, order), q), 1e-9) << toString(order);
    }
}

TEST(Euler, ParseOrderIsCaseInsensitiveAndRejectsUnknown) {
    for (EulerOrder order : kAllEulerOrders) EXPECT_EQ(parseEulerOrder(toString(order)), order);
    EXPECT_EQ(parseEulerOrder("zyx"), EulerOrder::ZYX);
    EXPECT_EQ(parseEulerOrder("yXz"), EulerOrder::YXZ);
    EXPECT_FALSE(parseEulerOrder("XYX").has_value());
    EXPECT_FALSE(parseEulerOrder("XY").has_value());
    EXPECT_FALSE(parseEulerOrder("").has_value());
    EXPECT_EQ(kAllEulerOrders.size(), 6u);
}

}  // namespace
}  // namespace rotlab
