// The three interpolations the panes compare: matrix lerp (not a rotation), Euler lerp
// (leaves the slerp path) and slerp.
#include "math/interpolation.h"

#include "test_support.h"

#include <glm/matrix.hpp>

#include <cmath>
#include <numbers>

namespace rotlab {
namespace {

using namespace rotlab::testing;

TEST(MatrixLerp, EndpointsAreTheRotations) {
    Random rnd;
    for (int n = 0; n < kSweep; ++n) {
        const Quat a = rnd.unitQuat(), b = rnd.unitQuat();
        const MatrixLerp at0 = lerpMatrix(a, b, 0.0), at1 = lerpMatrix(a, b, 1.0);
        ASSERT_EQ(at0.m, toMat3(a));  // 1·M + 0·N is exact
        ASSERT_EQ(at1.m, toMat3(b));
        ASSERT_TRUE(at0.isRotation());
        ASSERT_NEAR(at0.det, 1.0, kChain);
        ASSERT_LE(at0.orthogonalityError, kChain);
    }
}

TEST(MatrixLerp, IsTheEntrywiseBlend) {
    const Quat a = normalize(Quat{1, 2, 3, 4}), b = normalize(Quat{-2, 1, 0, 5});
    const MatrixLerp l = lerpMatrix(a, b, 0.25);
    EXPECT_LE(maxDiff(l.m, 0.75 * toMat3(a) + 0.25 * toMat3(b)), 0.0);
    EXPECT_EQ(l.det, glm::determinant(l.m));
    EXPECT_EQ(l.orthogonalityError, orthogonalityError(l.m));
}

TEST(MatrixLerp, NearHalfTurnPairHasDetBelowOneAtHalf) {
    // A = I, B = θ about z: M(½) = (I + R)/2, whose xy block is cos(θ/2) times a rotation
    // by θ/2, so det M = cos²(θ/2) and MᵀM = diag(cos²(θ/2), cos²(θ/2), 1):
    // ‖MᵀM − I‖_F = √2 sin²(θ/2).
    for (double degrees : {179.0, 170.0, 90.0, 180.0}) {
        const double theta = degrees * kPi / 180;
        const MatrixLerp l = lerpMatrix(Quat::identity(), fromAxisAngle({0, 0, 1}, theta), 0.5);
        const double c = std::cos(theta / 2), s = std::sin(theta / 2);
        EXPECT_NEAR(l.det, c * c, kFewUlps) << degrees;
        EXPECT_NEAR(l.orthogonalityError, std::sqrt(2.0) * s * s, kFewUlps) << degrees;
        EXPECT_LT(l.det, 1.0);
        EXPECT_FALSE(l.isRotation());
    }
    // Hard-coded (mpmath, 30 digits): 179° → det = cos²(89.5°) = 7.61524218043804e-5, the
    // cube almost flattened. The entries carry ~ε absolute rounding and the cofactors here are
    // ≤ 0.01 in size, so det is good to ~1e-17 absolute.
    const MatrixLerp l179 =
        lerpMatrix(Quat::identity(), fromAxisAngle({0, 0, 1}, 179.0 * kPi / 180), 0.5);
    EXPECT_NEAR(l179.det, 7.6152421804380421e-05, 1e-17);
    // The same for random ~180° pairs: det < 1 well away from 1.
    Random rnd;
    for (int n = 0; n < 1000; ++n) {
        const Quat a = rnd.unitQuat();
        const Quat b = fromAxisAngle(rnd.unitVec(), kPi - rnd.uniform(0, 0.05)) * a;
        const MatrixLerp l = lerpMatrix(a, b, 0.5);
        ASSERT_LT(l.det, 1e-3);
        ASSERT_GT(l.orthogonalityError, 1.0);
    }
}

TEST(MatrixLerp, OrthogonalityErrorIsZeroForRotationsOnly) {
    EXPECT_EQ(orthogonalityError(Mat3(1.0)), 0.0);
    EXPECT_NEAR(orthogonalityError(2.0 * Mat3(1.0)), 3.0 * std::sqrt(3.0),
                kFewUlps);  // 3 on the diagonal
    Random rnd;
    for (int n = 0; n < 1000; ++n) ASSERT_LE(orthogonalityError(toMat3(rnd.unitQuat())), kChain);
}

TEST(EulerLerp, EndpointsAreTheRotations) {
    Random rnd;
    for (EulerOrder order : kAllEulerOrders) {
        for (int n = 0; n < 1000; ++n) {
            const Quat a = rnd.unitQuat(), b = rnd.unitQuat();
            const EulerLerp at0 = lerpEuler(a, b, 0.0, order), at1 = lerpEuler(a, b, 1.0, order);
            ASSERT_LE(maxDiffUpToSign(at0.q, a), kChain);
            ASSERT_LE(maxDiffUpToSign(at1.q, b), kChain);
            ASSERT_EQ(at0.a.order, order);
            ASSERT_EQ(at0.angles, at0.a.angles);
        }
    }
}

TEST(EulerLerp, LerpsTheAngles) {
    const Quat a = fromEuler({0.1, 0.2, 0.3}), b = fromEuler({-0.5, 0.4, 1.1});
    const EulerLerp l = lerpEuler(a, b, 0.25);
    EXPECT_LE(maxDiff(l.a.angles, Vec3{0.1, 0.2, 0.3}), kChain);
    EXPECT_LE(maxDiff(l.b.angles, Vec3{-0.5, 0.4, 1.1}), kChain);
    EXPECT_LE(maxDiff(l.angles, 0.75 * l.a.angles + 0.25 * l.b.angles), 0.0);
    EXPECT_LE(maxDiffUpToSign(l.q, fromEuler(l.angles)), 0.0);
}

TEST(EulerLerp, AgreesWithSlerpAboutOneAxis) {
    // Only one angle changes: the Euler lerp is a single-axis turn, the slerp path itself —
    // which shows the next test can tell the paths apart.
    const Quat a = fromEuler({0.3, 0, 0}), b = fromEuler({1.2, 0, 0});
    for (double alpha : {0.25, 0.5, 0.75})
        EXPECT_LE(maxDiffUpToSign(lerpEuler(a, b, alpha).q, slerp(a, b, alpha)), kChain);
}

TEST(EulerLerp, LeavesTheSlerpPath) {
    // Identity to XYZ (90°, 45°, 90°): the Euler midpoint is far from the slerp midpoint,
    // and off the great arc: the distances to the ends do not add up to the whole.
    const Quat a = Quat::identity(), b = fromEuler({kPi / 2, kPi / 4, kPi / 2});
    const Quat euler = lerpEuler(a, b, 0.5).q, sl = slerp(a, b, 0.5);
    EXPECT_GT(angleBetween(euler, sl), 0.3);
    const double whole = angleBetween(a, b);
    EXPECT_GT(angleBetween(a, euler) + angleBetween(euler, b), whole + 0.05);  // 0.092 here
    EXPECT_NEAR(angleBetween(a, sl) + angleBetween(sl, b), whole, kChain);
    // Random pairs: on average well off the arc.
    Random rnd;
    double sum = 0.0;
    constexpr int kPairs = 1000;
    for (int n = 0; n < kPairs; ++n) {
        const Quat p = rnd.unitQuat(), q = rnd.unitQuat();
        sum += angleBetween(lerpEuler(p, q, 0.5).q, slerp(p, q, 0.5));
    }
    EXPECT_GT(sum / kPairs, 0.1);
}

TEST(EulerLerp, OrderChangesTheMidpoint) {
    const Quat a = Quat::identity(), b = fromEuler({kPi / 2, kPi / 4, kPi / 2});
    EXPECT_GT(angleBetween(lerpEuler(a, b, 0.5, EulerOrder::XYZ).q,
                           lerpEuler(a, b, 0.5, EulerOrder::ZYX).q),
              0.1);
}

}  // namespace
}  // namespace rotlab
