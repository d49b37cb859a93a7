// Rbt: (t, r) with matrix T(t) R(r); composition, inverse, points and vectors, A Q A⁻¹ O.
#include "math/rbt.h"

#include "test_support.h"

#include <glm/gtc/matrix_transform.hpp>
#include <glm/matrix.hpp>

#include <numbers>

namespace rotlab {
namespace {

using namespace rotlab::testing;

Rbt randomRbt(Random& rnd) {
    return {rnd.vec(-5, 5), rnd.unitQuat()};
}

// Translations up to 5·√3 in size scale the rounding of the translation column.
constexpr double kTranslationScale = 10.0;

TEST(Rbt, MatrixIsTranslationTimesRotation) {
    // t = (1, 2, 3), r = 90° about z.
    const Rbt m{{1, 2, 3}, fromAxisAngle({0, 0, 1}, kPi / 2)};
    const Mat4 expected(glm::dvec4(0, 1, 0, 0), glm::dvec4(-1, 0, 0, 0), glm::dvec4(0, 0, 1, 0),
                        glm::dvec4(1, 2, 3, 1));  // columns
    EXPECT_LE(maxDiff(m.matrix(), expected), kFewUlps);
    Random rnd;
    for (int n = 0; n < kSweep; ++n) {
        const Rbt a = randomRbt(rnd);
        const Mat4 byHand = glm::translate(Mat4(1.0), a.t) * toMat4(a.r);
        ASSERT_EQ(a.matrix(), byHand);
        ASSERT_EQ(Vec3(a.matrix()[3]), a.t);  // the translation column, untouched by R
    }
}

TEST(Rbt, IdentityAndFactories) {
    EXPECT_EQ(Rbt::identity().matrix(), Mat4(1.0));
    EXPECT_EQ(Rbt::fromTranslation({1, 2, 3}).matrix(), glm::translate(Mat4(1.0), Vec3{1, 2, 3}));
    const Quat q{0.5, 0.5, 0.5, 0.5};
    EXPECT_EQ(Rbt::fromRotation(q).matrix(), toMat4(q));
}

TEST(Rbt, ComposeIsTranslationPlusRotatedTranslation) {
    // (t1, r1)(t2, r2) = (t1 + r1 t2, r1 r2), hard-coded: r1 = 90° about z sends (1,0,0) to y.
    const Rbt a{{1, 0, 0}, fromAxisAngle({0, 0, 1}, kPi / 2)};
    const Rbt b{{1, 0, 0}, fromAxisAngle({1, 0, 0}, kPi / 2)};
    const Rbt ab = a * b;
    EXPECT_LE(maxDiff(ab.t, Vec3{1, 1, 0}), kFewUlps);
    EXPECT_LE(maxDiff(ab.r, a.r * b.r), 0.0);
}

TEST(Rbt, ComposeMatchesMatrixProduct) {
    Random rnd;
    for (int n = 0; n < kSweep; ++n) {
        const Rbt a = randomRbt(rnd), b = randomRbt(rnd);
        ASSERT_LE(maxDiff((a * b).matrix(), a.matrix() * b.matrix()), kTranslationScale * kChain);
    }
}

TEST(Rbt, InverseMatchesMatrixInverse) {
    Random rnd;
    for (int n = 0; n < kSweep; ++n) {
        const Rbt a = randomRbt(rnd);
        const Rbt inv = inverse(a);
        // (t, r)⁻¹ = (−r⁻¹t, r⁻¹), against GLM's general 4x4 inverse (cofactors: more rounding).
        ASSERT_LE(maxDiff(inv.matrix(), glm::inverse(a.matrix())), kTranslationScale * kChain);
        ASSERT_LE(maxDiff((a * inv).matrix(), Mat4(1.0)), kTranslationScale * kChain);
        ASSERT_LE(maxDiff((inv * a).matrix(), Mat4(1.0)), kTranslationScale * kChain);
    }
    // Hard-coded: the inverse of "translate by (1,2,3) then turn 90° about z" is
    // "turn −90°, translate by −r⁻¹t = (−2, 1, −3)".
    const Rbt m{{1, 2, 3}, fromAxisAngle({0, 0, 1}, kPi / 2)};
    EXPECT_LE(maxDiff(inverse(m).t, Vec3{-2, 1, -3}), kFewUlps);
    EXPECT_LE(maxDiff(inverse(m).r, fromAxisAngle({0, 0, 1}, -kPi / 2)), kFewUlps);
}

TEST(Rbt, PointsGetTheTranslationVectorsDoNot) {
    const Rbt m{{10, 0, 0}, fromAxisAngle({0, 0, 1}, kPi / 2)};
    EXPECT_LE(maxDiff(transformPoint(m, {1, 0, 0}), Vec3{10, 1, 0}), kFewUlps * 10);
    EXPECT_LE(maxDiff(transformVector(m, {1, 0, 0}), Vec3{0, 1, 0}), kFewUlps);
    Random rnd;
    for (int n = 0; n < kSweep; ++n) {
        const Rbt a = randomRbt(rnd);
        const Vec3 p = rnd.vec(-5, 5);
        const glm::dvec4 mp = a.matrix() * glm::dvec4(p, 1.0);
        const glm::dvec4 mv = a.matrix() * glm::dvec4(p, 0.0);
        ASSERT_LE(maxDiff(transformPoint(a, p), Vec3(mp)), kTranslationScale * kChain);
        ASSERT_LE(maxDiff(transformVector(a, p), Vec3(mv)), kTranslationScale * kChain);
        ASSERT_EQ(mv.w, 0.0);
    }
}

TEST(Rbt, DoQtoOwrtAIsAQAInverseO) {
    Random rnd;
    for (int n = 0; n < kSweep; ++n) {
        const Rbt q = Rbt::fromRotation(rnd.unitQuat()), o = randomRbt(rnd), a = randomRbt(rnd);
        const Mat4 expected = a.matrix() * q.matrix() * glm::inverse(a.matrix()) * o.matrix();
        // Four composed transforms with translations up to ~10: scaled chain, twice.
        ASSERT_LE(maxDiff(doQtoOwrtA(q, o, a).matrix(), expected), 4 * kTranslationScale * kChain);
    }
}

TEST(Rbt, DoQtoOwrtAHardCodedCases) {
    const Rbt q = Rbt::fromRotation(fromAxisAngle({0, 0, 1}, kPi / 2));
    // O at the world origin, A at (1, 0, 0): O swings about A's origin to (1, −1, 0).
    const Rbt moved = doQtoOwrtA(q, Rbt::identity(), Rbt::fromTranslation({1, 0, 0}));
    EXPECT_LE(maxDiff(moved.t, Vec3{1, -1, 0}), kFewUlps);
    EXPECT_LE(maxDiff(moved.r, q.r), kFewUlps);
    // A = world: O' = Q O (left multiplication). A = O: O' = O Q (about O's own axes).
    Random rnd;
    for (int n = 0; n < 1000; ++n) {
        const Rbt o = randomRbt(rnd);
        ASSERT_LE(maxDiff(doQtoOwrtA(q, o, Rbt::identity()).matrix(), (q * o).matrix()),
                  kTranslationScale * kChain);
        ASSERT_LE(maxDiff(doQtoOwrtA(q, o, o).matrix(), (o * q).matrix()),
                  4 * kTranslationScale * kChain);
    }
}

TEST(Rbt, MixedFrameKeepsTheObjectsOriginAndTheEyesAxes) {
    Random rnd;
    for (int n = 0; n < 1000; ++n) {
        const Rbt o = randomRbt(rnd), e = randomRbt(rnd);
        const Rbt a = makeMixedFrame(o, e);
        ASSERT_EQ(a.t, o.t);
        ASSERT_EQ(a.r, e.r);
        // Rotating O about the mixed frame turns it in place: its origin does not move, and
        // the rotation is Q expressed in the eye's axes, E_r Q E_r⁻¹, applied on the left.
        const Rbt q = Rbt::fromRotation(rnd.unitQuat());
        const Rbt moved = doQtoOwrtA(q, o, a);
        ASSERT_LE(maxDiff(moved.t, o.t), kTranslationScale * kChain);
        ASSERT_LE(maxDiff(moved.r, e.r * q.r * conjugate(e.r) * o.r), kChain);
    }
}

}  // namespace
}  // namespace rotlab
