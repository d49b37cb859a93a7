// Quat: the notes' quaternion, its product, inverse, matrix and vector rotations, the
// conversions (matrix, axis-angle, two vectors) and angleBetween.
#include "math/quat.h"

#include "test_support.h"

#include <glm/gtc/matrix_access.hpp>
#include <glm/gtc/quaternion.hpp>
#include <glm/gtx/norm.hpp>

#include <cmath>
#include <limits>
#include <numbers>

namespace rotlab {
namespace {

using namespace rotlab::testing;

TEST(QuatNorm, IsTheTrueLengthForHugeAndTinyComponents) {
    // |Q|² overflows to inf at 1e200 and underflows to 0 at 1e-170: both are scaled first.
    EXPECT_EQ(norm(Quat{1e200, 0.0, 0.0, 0.0}), 1e200);
    EXPECT_DOUBLE_EQ(norm(Quat{1e-170, 0.0, 0.0, 1e-170}), std::sqrt(2.0) * 1e-170);
    EXPECT_DOUBLE_EQ(norm(Quat{3e300, 4e300, 0.0, 0.0}), 5e300);
    EXPECT_EQ(norm(Quat{0.0, 0.0, 0.0, 0.0}), 0.0);
    EXPECT_EQ(norm(Quat{0.6, 0.0, 0.8, 0.0}), std::sqrt(0.36 + 0.64000000000000012));
}

TEST(Quat, GlmConstructorOrderIsWxyz) {
    // The oracle must be fed correctly: GLM 0.9.9.8's qua(w, x, y, z).
    const glm::dquat g(1.0, 2.0, 3.0, 4.0);
    EXPECT_EQ(g.w, 1.0);
    EXPECT_EQ(g.x, 2.0);
    EXPECT_EQ(g.y, 3.0);
    EXPECT_EQ(g.z, 4.0);
}

TEST(Quat, IdentityIsOneZeroZeroZero) {
    const Quat id = Quat::identity();
    EXPECT_EQ(id, (Quat{1.0, 0.0, 0.0, 0.0}));
    EXPECT_EQ(Quat{}, id);
    EXPECT_EQ(fromAxisAngle({0.3, -2.0, 5.0}, 0.0), id);  // θ = 0 about any axis
    EXPECT_EQ(toMat3(id), Mat3(1.0));                     // exactly
    const Vec3 c{1.5, -2.0, 0.25};
    EXPECT_EQ(rotate(id, c), c);
    EXPECT_EQ(rotateByMatrix(id, c), c);
}

TEST(Quat, FlipIsZeroScalarAndAxis) {
    // θ = π about â: [0, â] (cos(π/2) = 6.1e-17 in double: one rounding of π).
    const Vec3 a = glm::normalize(Vec3{1.0, 2.0, -2.0});
    const Quat q = fromAxisAngle(a, kPi);
    EXPECT_NEAR(q.w, 0.0, kEps);
    EXPECT_LE(maxDiff(q.vec(), a), kFewUlps);
    // R([0, â]) = 2ââᵀ − I: a half turn.
    const Mat3 expected = 2.0 * glm::outerProduct(a, a) - Mat3(1.0);
    EXPECT_LE(maxDiff(toMat3(Quat::pure(a)), expected), kFewUlps);
    // Hard-coded: the flip about x is diag(1, −1, −1), exactly.
    const Mat3 flipX = toMat3({0.0, 1.0, 0.0, 0.0});
    EXPECT_EQ(flipX, Mat3(Vec3{1, 0, 0}, Vec3{0, -1, 0}, Vec3{0, 0, -1}));
}

TEST(Quat, AntipodesAreTheSameRotation) {
    Random rnd;
    for (int n = 0; n < kSweep; ++n) {
        const Quat q = rnd.unitQuat();
        // The notes' matrix is quadratic in Q, so R(−Q) = R(Q) bit for bit.
        ASSERT_EQ(toMat3(-q), toMat3(q));
        const Vec3 c = rnd.vec(-2, 2);
        // Both sandwich products round the same way up to the order of terms: few ulps of |c|.
        ASSERT_LE(maxDiff(rotate(-q, c), rotate(q, c)), 2 * kFewUlps) << toString(q);
    }
}

TEST(Quat, MatrixIsTheNotesMatrixForKnownCases) {
    // 120° about (1,1,1)/√3 is [½, ½, ½, ½]: the cyclic permutation x→y→z→x. Exact.
    const Mat3 m = toMat3({0.5, 0.5, 0.5, 0.5});
    // columns are the images of x, y, z.
    EXPECT_EQ(m[0], Vec3(0, 1, 0));
    EXPECT_EQ(m[1], Vec3(0, 0, 1));
    EXPECT_EQ(m[2], Vec3(1, 0, 0));
    // 90° about z: [√½, 0, 0, √½] → x ↦ y, y ↦ −x.
    const Mat3 rz = toMat3({kSqrtHalf, 0, 0, kSqrtHalf});
    EXPECT_LE(maxDiff(rz, Mat3(Vec3{0, 1, 0}, Vec3{-1, 0, 0}, Vec3{0, 0, 1})), kFewUlps);
    // toMat4 is the same block with [0 0 0 1].
    const Mat4 m4 = toMat4({0.5, 0.5, 0.5, 0.5});
    EXPECT_EQ(Mat3(m4), m);
    EXPECT_EQ(m4[3], glm::dvec4(0, 0, 0, 1));
    EXPECT_EQ(glm::row(m4, 3), glm::dvec4(0, 0, 0, 1));
}

TEST(Quat, MatrixMatchesCoordinateAxisRotations) {
    for (int axis = 0; axis < 3; ++axis) {
        Vec3 e{0.0};
        e[axis] = 1.0;
        for (double angle : {0.1, 1.0, 2.5, -0.7, kPi - 1e-9}) {
            EXPECT_LE(maxDiff(toMat3(fromAxisAngle(e, angle)), axisMatrix(axis, angle)), kFewUlps)
                << "axis " << axis << " angle " << angle;
        }
    }
}

TEST(Quat, MatrixMatchesGlmMat3Cast) {
    Random rnd;
    double worst = 0.0;
    for (int n = 0; n < kSweep; ++n) {
        const Quat q = rnd.unitQuat();
        const double d = maxDiff(toMat3(q), glm::mat3_cast(toGlm(q)));
        worst = std::fmax(worst, d);
        ASSERT_LE(d, kFewUlps) << toString(q);
    }
    RecordProperty("worst", std::to_string(worst));
}

TEST(Quat, ProductHardCodedUnits) {
    const Quat i{0, 1, 0, 0}, j{0, 0, 1, 0}, k{0, 0, 0, 1}, minusOne{-1, 0, 0, 0};
    EXPECT_EQ(i * j, k);
    EXPECT_EQ(j * k, i);
    EXPECT_EQ(k * i, j);
    EXPECT_EQ(j * i, -k);
    EXPECT_EQ(i * i, minusOne);
    EXPECT_EQ(i * j * k, minusOne);
    // [w1 w2 − v1·v2, w1 v2 + w2 v1 + v1 × v2] with small integers, exactly.
    const Quat a{1, 2, 3, 4}, b{5, 6, 7, 8};
    EXPECT_EQ(a * b, (Quat{5 - 12 - 21 - 32, 1 * 6 + 5 * 2 + (3 * 8 - 4 * 7),
                           1 * 7 + 5 * 3 + (4 * 6 - 2 * 8), 1 * 8 + 5 * 4 + (2 * 7 - 3 * 6)}));
}

TEST(Quat, ProductMatchesGlmProduct) {
    Random rnd;
    for (int n = 0; n < kSweep; ++n) {
        const Quat a = rnd.unitQuat(), b = rnd.unitQuat();
        // Same formula, terms maybe summed in another order: a few ulps.
        ASSERT_LE(maxDiff(a * b, fromGlm(toGlm(a) * toGlm(b))), kFewUlps);
    }
}

TEST(Quat, ProductRepresentsMatrixProduct) {
    Random rnd;
    for (int n = 0; n < kSweep; ++n) {
        const Quat a = rnd.unitQuat(), b = rnd.unitQuat();
        // R(Q1 Q2) vs R(Q1) R(Q2): a product then a matrix, against two matrices and a
        // 3x3 product (entries are sums of three products of O(1) terms): a short chain.
        ASSERT_LE(maxDiff(toMat3(a * b), toMat3(a) * toMat3(b)), kChain) << toString(a);
    }
}

TEST(Quat, InverseOfUnitIsNegatedVector) {
    Random rnd;
    for (int n = 0; n < kSweep; ++n) {
        const Quat q = rnd.unitQuat();
        // conj / |Q|² with |Q|² = 1 ± 2ε.
        ASSERT_LE(maxDiff(inverse(q), Quat{q.w, -q.x, -q.y, -q.z}), kFewUlps);
        ASSERT_LE(maxDiff(q * inverse(q), Quat::identity()), kFewUlps);
        ASSERT_LE(maxDiff(inverse(q) * q, Quat::identity()), kFewUlps);
        // R(Q⁻¹) = R(Q)ᵀ
        // (an inverse, then matrix entries that weigh each component up to 4×: a short chain)
        ASSERT_LE(maxDiff(toMat3(inverse(q)), glm::transpose(toMat3(q))), kChain);
    }
}

TEST(Quat, InverseOfNonUnitIsConjugateOverNormSquared) {
    EXPECT_EQ(inverse(Quat{2, 0, 0, 0}), (Quat{0.5, -0.0, -0.0, -0.0}));
    EXPECT_EQ(inverse(Quat{0, 0, 4, 0}), (Quat{0, 0, -0.25, 0}));
    const Quat q{1, 2, 3, 4};  // |q|² = 30
    EXPECT_LE(maxDiff(inverse(q), Quat{1 / 30.0, -2 / 30.0, -3 / 30.0, -4 / 30.0}), kEps);
    EXPECT_LE(maxDiff(q * inverse(q), Quat::identity()), kFewUlps);
}

TEST(Quat, InverseRejectsZeroAndNonFinite) {
    EXPECT_THROW(inverse(Quat{0, 0, 0, 0}), MathError);
    EXPECT_THROW(inverse(Quat{std::nan(""), 0, 0, 0}), MathError);
    EXPECT_THROW(inverse(Quat{1, std::numeric_limits<double>::infinity(), 0, 0}), MathError);
}

TEST(Quat, NormalizeGivesUnitNorm) {
    Random rnd;
    for (int n = 0; n < kSweep; ++n) {
        const Quat q = rnd.uniform(1e-3, 1e3) * rnd.unitQuat();
        ASSERT_NEAR(norm(normalize(q)), 1.0, 2 * kEps);
    }
    EXPECT_EQ(normalize(Quat{0, 0, -3, 0}), (Quat{0, 0, -1, 0}));
    // |Q|² overflows double: still normalized.
    const Quat big = normalize(Quat{1e300, 1e300, 0, 0});
    EXPECT_NEAR(big.w, kSqrtHalf, kEps);
    EXPECT_NEAR(big.x, kSqrtHalf, kEps);
    // Tiny but nonzero.
    EXPECT_EQ(normalize(Quat{0, 1e-200, 0, 0}), (Quat{0, 1, 0, 0}));
}

TEST(Quat, NormalizeRejectsZeroAndNonFinite) {
    EXPECT_THROW(normalize(Quat{0, 0, 0, 0}), MathError);
    EXPECT_THROW(normalize(Quat{1, std::nan(""), 0, 0}), MathError);
    EXPECT_THROW(normalize(Quat{-std::numeric_limits<double>::infinity(), 0, 0, 0}), MathError);
    EXPECT_FALSE(isFinite(Quat{1, 0, std::nan(""), 0}));
    EXPECT_TRUE(isFinite(Quat{1, 0, 0, 0}));
}

TEST(Quat, ShortWayRepresentativeHasNonNegativeW) {
    EXPECT_EQ(shortWayRepresentative(Quat{-0.5, 0.5, 0.5, 0.5}), (Quat{0.5, -0.5, -0.5, -0.5}));
    EXPECT_EQ(shortWayRepresentative(Quat{0.5, 0.5, 0.5, 0.5}), (Quat{0.5, 0.5, 0.5, 0.5}));
    EXPECT_EQ(shortWayRepresentative(Quat{0, 0, 0, -1}), (Quat{0, 0, 0, -1}));  // flip: kept
}

TEST(Quat, RotateKnownCases) {
    const Quat rz90 = fromAxisAngle({0, 0, 1}, kPi / 2);
    EXPECT_LE(maxDiff(rotate(rz90, {1, 0, 0}), Vec3{0, 1, 0}), kFewUlps);
    EXPECT_LE(maxDiff(rotate(rz90, {0, 1, 0}), Vec3{-1, 0, 0}), kFewUlps);
    EXPECT_LE(maxDiff(rotate(rz90, {0, 0, 2}), Vec3{0, 0, 2}), kFewUlps);
    // 120° about (1,1,1): x → y, exactly representable.
    EXPECT_EQ(rotate({0.5, 0.5, 0.5, 0.5}, {1, 0, 0}), Vec3(0, 1, 0));
}

TEST(Quat, BothVectorRotationsAgree) {
    Random rnd;
    for (int n = 0; n < kSweep; ++n) {
        const Quat q = rnd.unitQuat();
        const Vec3 c = rnd.vec(-2, 2);
        const Vec3 bySandwich = rotate(q, c);  // [0, c'] = Q [0, c] Q⁻¹
        const Vec3 byMatrix = rotateByMatrix(q, c);
        // Two products vs. one matrix and one mat-vec, |c| ≤ 2√3: a short chain times |c|.
        ASSERT_LE(maxDiff(bySandwich, byMatrix), 4 * kChain) << toString(q);
        // The scalar part of the sandwich is 0 up to rounding.
        ASSERT_LE(std::abs((q * Quat::pure(c) * inverse(q)).w), 4 * kChain);
        // GLM's q * v as the oracle.
        ASSERT_LE(maxDiff(bySandwich, toGlm(q) * c), 4 * kChain);
        // Rotations keep length.
        ASSERT_NEAR(glm::length(bySandwich), glm::length(c), 4 * kChain);
    }
}

TEST(Quat, RotateUsesTheTrueInverseForNonUnit) {
    Random rnd;
    for (int n = 0; n < 1000; ++n) {
        const Quat q = rnd.unitQuat();
        const Vec3 c = rnd.vec(-1, 1);
        ASSERT_LE(maxDiff(rotate(3.0 * q, c), rotate(q, c)), 4 * kChain);
    }
}

// Builds a unit quaternion whose largest-magnitude component is `big` (0 = w, 1..3 = x..z),
// which picks fromMat3's branch: trace ≥ M_ii ⇔ w² ≥ x_i², and M_ii largest ⇔ x_i largest.
Quat withLargest(Random& rnd, int big) {
    for (;;) {
        Quat q = rnd.unitQuat();
        double c[4] = {q.w, q.x, q.y, q.z};
        int arg = 0;
        for (int i = 1; i < 4; ++i)
            if (std::abs(c[i]) > std::abs(c[arg])) arg = i;
        if (arg == big) return q;
    }
}

TEST(FromMat3, RoundTripsInEveryTraceBranch) {
    Random rnd;
    for (int branch = 0; branch < 4; ++branch) {
        double worst = 0.0;
        for (int n = 0; n < kSweep / 4; ++n) {
            const Quat q = withLargest(rnd, branch);
            const Quat back = fromMat3(toMat3(q));
            ASSERT_GE(back.w, 0.0);
            // The quaternion with w ≥ 0 of the same rotation. Shepperd divides by the largest
            // component (≥ ½), so the round trip stays a short chain.
            const double d = maxDiff(back, shortWayRepresentative(q));
            worst = std::fmax(worst, d);
            ASSERT_LE(d, kChain) << "branch " << branch << " " << toString(q);
        }
    }
}

TEST(FromMat3, HalfTurnsHaveZeroScalar) {
    // θ = π: trace = −1, w = 0; each axis picks another branch.
    EXPECT_EQ(fromMat3(Mat3(Vec3{1, 0, 0}, Vec3{0, -1, 0}, Vec3{0, 0, -1})), (Quat{0, 1, 0, 0}));
    EXPECT_EQ(fromMat3(Mat3(Vec3{-1, 0, 0}, Vec3{0, 1, 0}, Vec3{0, 0, -1})), (Quat{0, 0, 1, 0}));
    EXPECT_EQ(fromMat3(Mat3(Vec3{-1, 0, 0}, Vec3{0, -1, 0}, Vec3{0, 0, 1})), (Quat{0, 0, 0, 1}));
    // A half turn about (1, 1, 0)/√2 and about a random axis: R = 2ââᵀ − I.
    Random rnd;
    for (int n = 0; n < 1000; ++n) {
        const Vec3 a = n == 0 ? glm::normalize(Vec3{1, 1, 0}) : rnd.unitVec();
        const Quat q = fromMat3(2.0 * glm::outerProduct(a, a) - Mat3(1.0));
        ASSERT_LE(std::abs(q.w), kFewUlps);
        ASSERT_LE(maxDiffUpToSign(q, Quat::pure(a)), kChain);
    }
}

TEST(FromMat3, IdentityAndSmallAngles) {
    EXPECT_EQ(fromMat3(Mat3(1.0)), Quat::identity());
    // θ = 1e-9 about z: the trace branch; the vector part is recovered to relative accuracy
    // ~ε/θ of the entries' rounding (M10 − M01 = 2 sin θ is exact-ish, 1e-9 with ulp 1e-25).
    const Quat q = fromMat3(axisMatrix(2, 1e-9));
    EXPECT_NEAR(q.z, std::sin(0.5e-9), 1e-24);
    EXPECT_EQ(q.x, 0.0);
    EXPECT_EQ(q.y, 0.0);
}

TEST(FromMat3, AgreesWithGlmQuatCast) {
    Random rnd;
    for (int n = 0; n < kSweep; ++n) {
        const Quat q = rnd.unitQuat();
        const Mat3 m = toMat3(q);
        ASSERT_LE(maxDiffUpToSign(fromMat3(m), fromGlm(glm::quat_cast(m))), kChain);
    }
}

TEST(FromMat3, RejectsNonRotations) {
    EXPECT_THROW(fromMat3(2.0 * Mat3(1.0)), MathError);  // scale
    EXPECT_THROW(fromMat3(Mat3(Vec3{1, 0, 0}, Vec3{0, 1, 0}, Vec3{0, 0, -1})),
                 MathError);                        // mirror
    EXPECT_THROW(fromMat3(-Mat3(1.0)), MathError);  // det −1
    Mat3 shear(1.0);
    shear[1][0] = 0.5;
    EXPECT_THROW(fromMat3(shear), MathError);
    EXPECT_THROW(fromMat3(Mat3(0.0)), MathError);
    Mat3 withNan(1.0);
    withNan[2][1] = std::nan("");
    EXPECT_THROW(fromMat3(withNan), MathError);
    Mat3 withInf(1.0);
    withInf[0][0] = std::numeric_limits<double>::infinity();
    EXPECT_THROW(fromMat3(withInf), MathError);
    // The stated tolerance: 10× over it is rejected, 100× under it accepted.
    Mat3 off = toMat3(normalize(Quat{1, 2, 3, 4}));
    off[0][0] += 10 * kRotationMatrixTolerance;
    EXPECT_THROW(fromMat3(off), MathError);
    Mat3 nearly = toMat3(normalize(Quat{1, 2, 3, 4}));
    nearly[0][0] += 0.01 * kRotationMatrixTolerance;
    EXPECT_NO_THROW(fromMat3(nearly));
    // The message says why.
    try {
        fromMat3(2.0 * Mat3(1.0));
        FAIL();
    } catch (const MathError& e) {
        EXPECT_NE(std::string(e.what()).find("not a rotation"), std::string::npos);
    }
}

TEST(AxisAngle, FromAxisAngleIsCosHalfSinHalf) {
    // [cos(θ/2), â sin(θ/2)], the axis normalized first.
    const Quat q = fromAxisAngle({0, 0, 5}, kPi / 2);
    EXPECT_LE(maxDiff(q, Quat{kSqrtHalf, 0, 0, kSqrtHalf}), kEps);
    Random rnd;
    for (int n = 0; n < kSweep; ++n) {
        const Vec3 axis = rnd.vec(-3, 3);
        const double angle = rnd.uniform(-2 * kPi, 2 * kPi);
        ASSERT_LE(maxDiff(fromAxisAngle(axis, angle),
                          fromGlm(glm::angleAxis(angle, glm::normalize(axis)))),
                  kFewUlps);
    }
}

TEST(AxisAngle, ToAxisAngleGivesAngleInZeroPiAndFlipsAxis) {
    // 270° about z is 90° about −z.
    const AxisAngle aa = toAxisAngle(fromAxisAngle({0, 0, 1}, 1.5 * kPi));
    EXPECT_TRUE(aa.hasAxis);
    EXPECT_NEAR(aa.angle, kPi / 2, kFewUlps);
    EXPECT_LE(maxDiff(aa.axis, Vec3{0, 0, -1}), kFewUlps);
    Random rnd;
    for (int n = 0; n < kSweep; ++n) {
        const Quat q = rnd.unitQuat();
        const AxisAngle r = toAxisAngle(q);
        ASSERT_GE(r.angle, 0.0);
        ASSERT_LE(r.angle, kPi);
        ASSERT_NEAR(glm::length(r.axis), 1.0, kFewUlps);
        ASSERT_LE(maxDiff(fromAxisAngle(r.axis, r.angle), shortWayRepresentative(q)), kChain);
    }
}

TEST(AxisAngle, TinyRotationKeepsItsAxisBelowTheSquareUnderflow) {
    // [1, 1e-170, 0, 0] is a 2e-170 rad turn about x: x² underflows, the axis must not vanish.
    const AxisAngle aa = toAxisAngle(Quat{1.0, 1e-170, 0.0, 0.0});
    EXPECT_TRUE(aa.hasAxis);
    EXPECT_EQ(aa.axis, Vec3(1.0, 0.0, 0.0));
    EXPECT_DOUBLE_EQ(aa.angle, 2e-170);
    EXPECT_DOUBLE_EQ(angleBetween(Quat::identity(), Quat{1.0, 0.0, 1e-170, 0.0}), 2e-170);
}

TEST(AxisAngle, IdentityHasNoAxis) {
    const AxisAngle aa = toAxisAngle(Quat::identity());
    EXPECT_FALSE(aa.hasAxis);
    EXPECT_EQ(aa.angle, 0.0);
    EXPECT_EQ(aa.axis, Vec3(1, 0, 0));
    EXPECT_FALSE(toAxisAngle(Quat{-1, 0, 0, 0}).hasAxis);  // the antipode too
}

TEST(AxisAngle, RejectsZeroAndNonFiniteInput) {
    EXPECT_THROW(fromAxisAngle({0, 0, 0}, 1.0), MathError);
    EXPECT_THROW(fromAxisAngle({std::nan(""), 0, 1}, 1.0), MathError);
    EXPECT_THROW(fromAxisAngle({0, 0, 1}, std::numeric_limits<double>::infinity()), MathError);
}

TEST(FromTwoVectors, TakesUToVTheShortestWay) {
    Random rnd;
    for (int n = 0; n < kSweep; ++n) {
        const Vec3 u = rnd.uniform(0.1, 10) * rnd.unitVec(),
                   v = rnd.uniform(0.1, 10) * rnd.unitVec();
        const Quat q = fromTwoVectors(u, v);
        ASSERT_NEAR(norm(q), 1.0, kFewUlps);
        ASSERT_LE(maxDiff(rotate(q, glm::normalize(u)), glm::normalize(v)), kChain);
        // Shortest: the angle is the angle between u and v, the axis is ⟂ to both.
        const double between = std::atan2(glm::length(glm::cross(u, v)), glm::dot(u, v));
        ASSERT_NEAR(toAxisAngle(q).angle, between, kChain);
        ASSERT_LE(std::abs(glm::dot(q.vec(), u)) / glm::length(u), kChain);
    }
}

TEST(FromTwoVectors, OppositeVectorsGiveAHalfTurnAboutAPerpendicular) {
    Random rnd;
    for (int n = 0; n < 1000; ++n) {
        const Vec3 u = n < 3 ? Vec3{n == 0, n == 1, n == 2} : rnd.uniform(0.1, 10) * rnd.unitVec();
        const Vec3 v = -rnd.uniform(0.1, 10) * u;
        const Quat q = fromTwoVectors(u, v);
        ASSERT_TRUE(isFinite(q));
        ASSERT_LE(std::abs(q.w), kEps);  // a flip: cos(π/2) in double is 6.1e-17
        ASSERT_NEAR(glm::length(q.vec()), 1.0, kFewUlps);
        ASSERT_LE(std::abs(glm::dot(q.vec(), glm::normalize(u))), kFewUlps);
        ASSERT_LE(maxDiff(rotate(q, glm::normalize(u)), glm::normalize(v)), kChain);
    }
}

TEST(FromTwoVectors, NearlyOppositeVectorsStayAccurate) {
    // 1e-9 rad short of opposite: not the fallback, and still takes u to v.
    // ([1 + u·v, u×v] computed directly gives an exact flip here, 1e-9 off.)
    for (double gap : {1e-3, 1e-9, 1e-12, 1e-15, 1e-20, 1e-200}) {
        const Vec3 u{1, 0, 0};
        const Vec3 v{-std::cos(gap), std::sin(gap), 0};
        const Quat q = fromTwoVectors(u, v);
        ASSERT_TRUE(isFinite(q));
        EXPECT_LE(maxDiff(rotate(q, u), v), kChain) << "gap " << gap;
        EXPECT_NEAR(q.w, std::sin(0.5 * gap), kFewUlps) << "gap " << gap;  // cos((π − gap)/2)
    }
    // Random directions, gap from 1e-3 down to 1e-15 rad.
    Random rnd;
    for (int n = 0; n < kSweep; ++n) {
        const Vec3 u = rnd.unitVec();
        const Vec3 perp = glm::normalize(glm::cross(u, rnd.unitVec()));
        const double gap = std::pow(10.0, rnd.uniform(-15, -3));
        const Vec3 v = -std::cos(gap) * u + std::sin(gap) * glm::cross(perp, u);
        const Quat q = fromTwoVectors(u, v);
        ASSERT_LE(maxDiff(rotate(q, u), v), kChain) << "gap " << gap;
    }
}

TEST(FromTwoVectors, HugeAndTinyVectorsKeepTheirDirection) {
    // |u|² overflows above ~1e154 and underflows below ~1e-154; the direction must not care.
    for (const double scale : {1e200, 1e-200, 1e300, 1e-300}) {
        const Quat q = fromTwoVectors(Vec3{scale, 0.0, 0.0}, Vec3{0.0, scale, 0.0});
        EXPECT_NEAR(q.w, kSqrtHalf, 4e-16) << scale;
        EXPECT_NEAR(q.z, kSqrtHalf, 4e-16) << scale;
        EXPECT_EQ(q.x, 0.0);
        EXPECT_EQ(q.y, 0.0);
    }
}

TEST(FromTwoVectors, EqualVectorsGiveIdentity) {
    EXPECT_LE(maxDiff(fromTwoVectors({1, 2, 3}, {2, 4, 6}), Quat::identity()), kFewUlps);
}

TEST(FromTwoVectors, RejectsZeroAndNonFinite) {
    EXPECT_THROW(fromTwoVectors({0, 0, 0}, {1, 0, 0}), MathError);
    EXPECT_THROW(fromTwoVectors({1, 0, 0}, {0, 0, 0}), MathError);
    EXPECT_THROW(fromTwoVectors({1, 0, std::nan("")}, {1, 0, 0}), MathError);
}

TEST(AngleBetween, IsInZeroPiAndIgnoresSign) {
    Random rnd;
    for (int n = 0; n < kSweep; ++n) {
        const Quat a = rnd.unitQuat(), b = rnd.unitQuat();
        const double t = angleBetween(a, b);
        ASSERT_GE(t, 0.0);
        ASSERT_LE(t, kPi);
        ASSERT_EQ(angleBetween(a, -b), t);
        ASSERT_EQ(angleBetween(-a, b), t);
        ASSERT_NEAR(angleBetween(b, a), t, kFewUlps);
        ASSERT_NEAR(toAxisAngle(conjugate(a) * b).angle, t, kFewUlps);
        // GLM oracle: 2 acos|a·b| (acos is ill-conditioned near |a·b| = 1, so only away from it).
        const double c = std::abs(glm::dot(toGlm(a), toGlm(b)));
        if (c < 0.99) {
            ASSERT_NEAR(2 * std::acos(c), t, kChain);
        }
    }
}

TEST(AngleBetween, KnownAngles) {
    EXPECT_NEAR(angleBetween(Quat::identity(), fromAxisAngle({1, 0, 0}, 1.0)), 1.0, kFewUlps);
    EXPECT_NEAR(angleBetween(Quat::identity(), fromAxisAngle({0, 1, 0}, 1.5 * kPi)), 0.5 * kPi,
                kFewUlps);
    EXPECT_NEAR(angleBetween(Quat::identity(), Quat{0, 0, 0, 1}), kPi, kFewUlps);
    EXPECT_EQ(angleBetween(Quat{0.5, 0.5, 0.5, 0.5}, Quat{0.5, 0.5, 0.5, 0.5}), 0.0);
    // θ ≈ 1e-9: atan2 keeps relative accuracy (acos would lose half the digits).
    const double tiny = angleBetween(Quat::identity(), fromAxisAngle({0, 0, 1}, 1e-9));
    EXPECT_NEAR(tiny, 1e-9, 1e-9 * kFewUlps);
    const double nearPi = angleBetween(Quat::identity(), fromAxisAngle({0, 0, 1}, kPi - 1e-9));
    EXPECT_NEAR(nearPi, kPi - 1e-9, kFewUlps);
}

TEST(QuatToString, SixDecimals) {
    EXPECT_EQ(toString(Quat{1, 0, -0.5, 0.25}), "[1.000000, 0.000000, -0.500000, 0.250000]");
}

}  // namespace
}  // namespace rotlab
