// Euler angles: all 24 conventions (12 orders × intrinsic/extrinsic), round trips, each
// kind of gimbal lock, branch-cut noise.
#include "math/euler.h"

#include "test_support.h"

#define GLM_ENABLE_EXPERIMENTAL
#include <glm/gtx/euler_angles.hpp>

#include <cmath>
#include <numbers>
#include <vector>

namespace rotlab {
namespace {

using namespace rotlab::testing;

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

// Every convention: its orders and both frames.
std::vector<EulerConvention> allConventions() {
    std::vector<EulerConvention> out;
    for (EulerOrder order : kAllEulerOrders) {
        out.push_back(intrinsic(order));
        out.push_back(extrinsic(order));
    }
    return out;
}

// The matrix a convention means, from elementary matrices: intrinsic R_1(a1) R_2(a2) R_3(a3),
// extrinsic R_3(a3) R_2(a2) R_1(a1) (letters of the order's name; nothing of euler.cpp used).
Mat3 conventionMatrix(const Vec3& a, EulerConvention c) {
    const std::string_view name = toString(c.order);
    const Mat3 m1 = axisMatrix(axisIndex(name[0]), a[0]);
    const Mat3 m2 = axisMatrix(axisIndex(name[1]), a[1]);
    const Mat3 m3 = axisMatrix(axisIndex(name[2]), a[2]);
    return c.frame == EulerFrame::Intrinsic ? m1 * m2 * m3 : m3 * m2 * m1;
}

bool proper(EulerOrder order) {
    const std::string_view name = toString(order);
    return name[0] == name[2];
}

// Angles inside a convention's range, the middle at least `margin` from its singular values.
Vec3 randomAnglesIn(Random& rnd, EulerOrder order, double margin) {
    const double a2 = proper(order) ? rnd.uniform(margin, kPi - margin)
                                    : rnd.uniform(-kPi / 2 + margin, kPi / 2 - margin);
    return {rnd.uniform(-kPi, kPi), a2, rnd.uniform(-kPi, kPi)};
}

TEST(Euler, EveryConventionIsItsProductOfElementaryMatrices) {
    Random rnd;
    for (EulerConvention c : allConventions()) {
        for (int n = 0; n < kSweep / 24; ++n) {
            const Vec3 a = randomAngles(rnd, kPi);
            ASSERT_LE(maxDiff(toMat3(fromEuler(a, c)), conventionMatrix(a, c)), kChain)
                << toString(c);
        }
    }
}

TEST(Euler, ExtrinsicXyzIsIntrinsicZyxWithTheAnglesReversed) {
    Random rnd;
    for (int n = 0; n < 1000; ++n) {
        const Vec3 a = randomAngles(rnd, kPi);
        ASSERT_LE(maxDiff(fromEuler(a, extrinsic(EulerOrder::XYZ)),
                          fromEuler({a[2], a[1], a[0]}, intrinsic(EulerOrder::ZYX))),
                  kFewUlps);
    }
    // Hard-coded: extrinsic XYZ (90°, 90°, 0) = Ry(90°) Rx(90°) sends y ↦ Ry(z) = x.
    EXPECT_LE(maxDiff(rotate(fromEuler({kPi / 2, kPi / 2, 0}, extrinsic(EulerOrder::XYZ)),
                             {0, 1, 0}),
                      Vec3{1, 0, 0}),
              kFewUlps);
    // ... while intrinsic XYZ (90°, 90°, 0) = Rx(90°) Ry(90°) sends y ↦ Rx(y) = z.
    EXPECT_LE(maxDiff(rotate(fromEuler({kPi / 2, kPi / 2, 0}, intrinsic(EulerOrder::XYZ)),
                             {0, 1, 0}),
                      Vec3{0, 0, 1}),
              kFewUlps);
}

TEST(Euler, ProperZyzMatchesGlmEulerAngleZyz) {
    // glm::eulerAngleZYZ(t1, t2, t3) = Rz(t1) Ry(t2) Rz(t3): an independent oracle.
    Random rnd;
    for (int n = 0; n < 1000; ++n) {
        const Vec3 a = randomAngles(rnd, kPi);
        ASSERT_LE(maxDiff(toMat3(fromEuler(a, EulerOrder::ZYZ)),
                          Mat3(glm::eulerAngleZYZ(a[0], a[1], a[2]))),
                  kChain);
    }
}

TEST(Euler, EveryConventionRoundTripsFromQuaternionsInsideItsRanges) {
    Random rnd;
    for (EulerConvention c : allConventions()) {
        for (int n = 0; n < kSweep / 12; ++n) {
            const Quat q = rnd.unitQuat();
            const EulerAngles e = toEuler(q, c);
            ASSERT_EQ(e.convention(), c);
            if (proper(c.order)) {
                ASSERT_GE(e.angles[1], 0.0);
                ASSERT_LE(e.angles[1], kPi);
            } else {
                ASSERT_GE(e.angles[1], -kPi / 2);
                ASSERT_LE(e.angles[1], kPi / 2);
            }
            for (int i : {0, 2}) {
                ASSERT_GT(e.angles[i], -kPi);
                ASSERT_LE(e.angles[i], kPi);
            }
            // atan2 of matrix entries, then three factors: a chain.
            ASSERT_LE(maxDiffUpToSign(fromEuler(e.angles, c), q), kChain) << toString(c);
        }
    }
}

TEST(Euler, EveryConventionRoundTripsFromAngles) {
    // Away from the lock (middle angle ≥ 0.1 from singular) the angles come back themselves:
    // a chain of roundings over cos a2 (sin a2) ≥ sin 0.1.
    Random rnd;
    for (EulerConvention c : allConventions()) {
        for (int n = 0; n < kSweep / 12; ++n) {
            const Vec3 a = randomAnglesIn(rnd, c.order, 0.1);
            const EulerAngles e = toEuler(fromEuler(a, c), c);
            ASSERT_FALSE(e.gimbalLock);
            ASSERT_LE(maxDiff(e.angles, a), 10 * kChain) << toString(c);
        }
    }
}

TEST(Euler, EachKindOfLockIsFlaggedWithAThreeOfZeroAndRebuildsTheRotation) {
    // Tait–Bryan ±90°, proper 0° and 180°; intrinsic and extrinsic.
    Random rnd;
    for (EulerConvention c : allConventions()) {
        const std::vector<double> singular =
            proper(c.order) ? std::vector<double>{0.0, kPi} : std::vector<double>{kPi / 2, -kPi / 2};
        for (double middle : singular) {
            for (int n = 0; n < 200; ++n) {
                const Vec3 a{rnd.uniform(-kPi, kPi), middle, rnd.uniform(-kPi, kPi)};
                const Quat q = fromEuler(a, c);
                const EulerAngles e = toEuler(q, c);
                ASSERT_TRUE(e.gimbalLock) << toString(c) << " a2 " << middle;
                ASSERT_TRUE(std::isfinite(e.angles[0]) && std::isfinite(e.angles[1]) &&
                            std::isfinite(e.angles[2]));
                ASSERT_EQ(e.angles[2], 0.0);  // all of a1 ± a3 put in a1
                ASSERT_NEAR(e.angles[1], middle, kChain);
                ASSERT_GT(e.angles[0], -kPi);
                ASSERT_LE(e.angles[0], kPi);
                ASSERT_LE(maxDiffUpToSign(fromEuler(e.angles, c), q), kChain)
                    << toString(c) << " a2 " << middle;
            }
        }
    }
}

TEST(Euler, LockHardCodedIntrinsicAndExtrinsicPutTheTurnInA1) {
    // Intrinsic XYZ (30°, 90°, 20°) = Rx(30°) Ry(90°) Rz(20°) = Rx(50°) Ry(90°).
    const double d = kPi / 180;
    const EulerAngles in = toEuler(fromEuler({30 * d, 90 * d, 20 * d}, intrinsic(EulerOrder::XYZ)),
                                   intrinsic(EulerOrder::XYZ));
    EXPECT_TRUE(in.gimbalLock);
    EXPECT_LE(maxDiff(in.angles, Vec3{50 * d, 90 * d, 0}), kChain);
    // Extrinsic XYZ (30°, 90°, 20°) = Rz(20°) Ry(90°) Rx(30°) = Ry(90°) Rx(30° − 20°):
    // Rz(t) Ry(90°) = Ry(90°) Rx(−t).
    const EulerAngles ex = toEuler(fromEuler({30 * d, 90 * d, 20 * d}, extrinsic(EulerOrder::XYZ)),
                                   extrinsic(EulerOrder::XYZ));
    EXPECT_TRUE(ex.gimbalLock);
    EXPECT_LE(maxDiff(ex.angles, Vec3{10 * d, 90 * d, 0}), kChain);
    // Proper ZYZ (40°, 0, 25°) = Rz(65°).
    const EulerAngles pz = toEuler(fromEuler({40 * d, 0, 25 * d}, EulerOrder::ZYZ), EulerOrder::ZYZ);
    EXPECT_TRUE(pz.gimbalLock);
    EXPECT_LE(maxDiff(pz.angles, Vec3{65 * d, 0, 0}), kChain);
}

TEST(Euler, NearTheLockRebuildsAtRoundingLevel) {
    // Middle angle 1e-3 down to 1e-8 from singular: not flagged. a1 is read from entries of
    // that size and loses ε/gap (2e-10 at 1e-6), but a3 is read after undoing that a1, so the
    // rebuilt rotation stays a chain of roundings.
    Random rnd;
    for (EulerConvention c : allConventions()) {
        for (int n = 0; n < 400; ++n) {
            const double gap = std::pow(10.0, rnd.uniform(-8, -3));
            const double a2 = proper(c.order) ? (n % 2 ? gap : kPi - gap)
                                              : (n % 2 ? 1 : -1) * (kPi / 2 - gap);
            const Vec3 a{rnd.uniform(-kPi, kPi), a2, rnd.uniform(-kPi, kPi)};
            const Quat q = fromEuler(a, c);
            const EulerAngles e = toEuler(q, c);
            ASSERT_FALSE(e.gimbalLock) << toString(c) << " gap " << gap;
            ASSERT_LE(maxDiffUpToSign(fromEuler(e.angles, c), q), kChain)
                << toString(c) << " gap " << gap;
        }
    }
}

TEST(Euler, InsideTheLockWidthRebuildsWithinIt) {
    // Within 1e-9 rad of the singular value the lock is flagged and a3 = 0: the rotation is
    // rebuilt to within the lock width (its a1 ± a3 coupling is exact only at the value).
    for (EulerConvention c : allConventions()) {
        const double a2 = proper(c.order) ? 1e-10 : kPi / 2 - 1e-10;
        const Vec3 a{0.3, a2, -0.7};
        const Quat q = fromEuler(a, c);
        const EulerAngles e = toEuler(q, c);
        EXPECT_TRUE(e.gimbalLock) << toString(c);
        EXPECT_EQ(e.angles[2], 0.0);
        EXPECT_LE(maxDiffUpToSign(fromEuler(e.angles, c), q), 1e-9) << toString(c);
    }
}

// q with one component moved by `delta` (rounding noise: up to an ulp of 1), renormalized.
Quat nudged(Quat q, int component, double delta) {
    double* c[4] = {&q.w, &q.x, &q.y, &q.z};
    *c[component] += delta;
    return normalize(q);
}

TEST(Euler, RoundingNoiseAtABranchCutReadsTheSameAngles) {
    // Rotations whose a1 and/or a3 is exactly ±180° or 0°, and the identity: every quaternion
    // component moved by rounding noise (±1e-17, ±½ ulp(1), ±1 ulp(1); a zero component gets
    // either sign) reads the angles of the unmoved one —
    // no 2π jump, no sign flip of a zero (q.x = −8.75e-18 must not turn (−180, 36.8, 180) into
    // (180, 36.8, −180)).
    const double d = kPi / 180;
    const std::vector<Vec3> onCuts = {
        {0, 0, 0}, {180 * d, 36.8 * d, 180 * d}, {180 * d, 0, 0}, {0, 0, 180 * d},
        {180 * d, -20 * d, 0}, {0, 50 * d, 180 * d}, {180 * d, 120 * d, 180 * d}};
    for (EulerConvention c : allConventions()) {
        for (Vec3 a : onCuts) {
            if (!proper(c.order) && a[1] > kPi / 2) continue;
            if (proper(c.order) && a[1] < 0) a[1] = -a[1];
            const Quat q = fromEuler(a, c);
            const EulerAngles base = toEuler(q, c);
            for (int comp = 0; comp < 4; ++comp) {
                for (double delta : {1e-17, -1e-17, kEps / 2, -kEps / 2, kEps, -kEps}) {
                    const EulerAngles e = toEuler(nudged(q, comp, delta), c);
                    ASSERT_EQ(e.gimbalLock, base.gimbalLock);
                    // Same branch: the angles agree to rounding, not up to 2π.
                    ASSERT_LE(maxDiff(e.angles, base.angles), 1e-9)
                        << toString(c) << " comp " << comp << " delta " << delta << " base ("
                        << base.angles[0] << ", " << base.angles[1] << ", " << base.angles[2]
                        << ") got (" << e.angles[0] << ", " << e.angles[1] << ", "
                        << e.angles[2] << ")";
                    for (int i : {0, 2})
                        ASSERT_FALSE(e.angles[i] == 0.0 && std::signbit(e.angles[i]))
                            << toString(c) << ": −0 shown";
                }
            }
        }
    }
}

TEST(Euler, FormulasNameTheProduct) {
    EXPECT_EQ(eulerFormula(intrinsic(EulerOrder::XYZ)), "R = Rx(a1) Ry(a2) Rz(a3)");
    EXPECT_EQ(eulerFormula(extrinsic(EulerOrder::XYZ)), "R = Rz(a3) Ry(a2) Rx(a1)");
    EXPECT_EQ(eulerFormula(extrinsic(EulerOrder::ZYZ)), "R = Rz(a3) Ry(a2) Rz(a1)");
    EXPECT_EQ(toString(extrinsic(EulerOrder::ZXZ)), "extrinsic ZXZ");
    EXPECT_EQ(toString(intrinsic(EulerOrder::YXZ)), "intrinsic YXZ");
}

TEST(Euler, ParseSequenceFollowsSciPyUpperIntrinsicLowerExtrinsicMixedRefused) {
    for (EulerOrder order : kAllEulerOrders) {
        const std::string upper(toString(order));
        std::string lower = upper;
        for (char& c : lower) c = static_cast<char>(c - 'A' + 'a');
        EXPECT_EQ(parseEulerSequence(upper), intrinsic(order)) << upper;
        EXPECT_EQ(parseEulerSequence(lower), extrinsic(order)) << lower;
    }
    EXPECT_FALSE(parseEulerSequence("xYz").has_value());
    EXPECT_FALSE(parseEulerSequence("ZYz").has_value());
    EXPECT_FALSE(parseEulerSequence("xxy").has_value());
    EXPECT_FALSE(parseEulerSequence("").has_value());
}

TEST(Euler, ParseOrderIsCaseInsensitiveAndRejectsUnknown) {
    for (EulerOrder order : kAllEulerOrders) EXPECT_EQ(parseEulerOrder(toString(order)), order);
    EXPECT_EQ(parseEulerOrder("zyx"), EulerOrder::ZYX);
    EXPECT_EQ(parseEulerOrder("yXz"), EulerOrder::YXZ);
    EXPECT_EQ(parseEulerOrder("xyx"), EulerOrder::XYX);
    EXPECT_EQ(parseEulerOrder("ZYZ"), EulerOrder::ZYZ);
    EXPECT_FALSE(parseEulerOrder("XXY").has_value());
    EXPECT_FALSE(parseEulerOrder("XY").has_value());
    EXPECT_FALSE(parseEulerOrder("").has_value());
    EXPECT_EQ(kAllEulerOrders.size(), 12u);
}

}  // namespace
}  // namespace rotlab
