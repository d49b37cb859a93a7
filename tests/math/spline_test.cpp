// Keyframe splines against independent evaluations: GLM's slerp, mix, log/exp, squad and
// intermediate, axis-angle built by hand, the Hermite form of Catmull-Rom; and the motion
// laws the schemes are chosen for (through every key, continuous angular velocity).
#include "math/spline.h"

#include "math/power.h"
#include "test_support.h"

#define GLM_ENABLE_EXPERIMENTAL
#include <glm/gtx/quaternion.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

namespace rotlab {
namespace {

using testing::fromGlm;
using testing::kChain;
using testing::maxDiff;
using testing::maxDiffUpToSign;
using testing::Random;
using testing::toGlm;

constexpr SplineScheme kAllSchemes[] = {SplineScheme::Slerp, SplineScheme::CatmullRom,
                                        SplineScheme::Squad};

// N random keys, each within 120° of the one before (so every segment has a well-defined
// short way and a visible turn), random signs.
std::vector<Quat> randomKeys(Random& rng, std::size_t n) {
    std::vector<Quat> keys{rng.unitQuat()};
    while (keys.size() < n) {
        const Quat step = fromAxisAngle(rng.unitVec(), rng.uniform(0.3, 2.1));
        const Quat next = step * keys.back();
        keys.push_back(rng.uniform(0, 1) < 0.5 ? next : -next);
    }
    return keys;
}

// The world-frame rotation vector of unit R, short way: 2 log(±R) with w ≥ 0 (GLM's log).
Vec3 rotationVector(const Quat& r) {
    const glm::dquat l = glm::log(toGlm(shortWayRepresentative(r)));
    return 2.0 * Vec3{l.x, l.y, l.z};
}

// ---- time and segments --------------------------------------------------------------------

TEST(SplineTime, SegmentIsFloorOfTAndTheLastKeyBelongsToTheLastSegment) {
    EXPECT_EQ(splineTime(5, 0.0).segment, 0u);
    EXPECT_EQ(splineTime(5, 0.0).u, 0.0);
    EXPECT_EQ(splineTime(5, 2.25).segment, 2u);
    EXPECT_EQ(splineTime(5, 2.25).u, 0.25);
    EXPECT_EQ(splineTime(5, 3.0).segment, 3u);
    EXPECT_EQ(splineTime(5, 3.0).u, 0.0);
    EXPECT_EQ(splineTime(5, 4.0).segment, 3u);
    EXPECT_EQ(splineTime(5, 4.0).u, 1.0);
}

TEST(SplineTime, RefusesTimesOutsideTheKeysAndKeyCountsOutsideTwoToTheLimit) {
    EXPECT_THROW(splineTime(5, -1e-12), MathError);
    EXPECT_THROW(splineTime(5, 4.0000001), MathError);
    EXPECT_THROW(splineTime(5, std::nan("")), MathError);
    EXPECT_THROW(splineTime(1, 0.0), MathError);
    EXPECT_THROW(splineTime(kMaxSplineKeys + 1, 0.0), MathError);
    EXPECT_NO_THROW(splineTime(kMaxSplineKeys, static_cast<double>(kMaxSplineKeys - 1)));
}

TEST(SplineScheme, NamesRoundTrip) {
    for (SplineScheme s : kAllSchemes) EXPECT_EQ(parseSplineScheme(toString(s)), s);
    EXPECT_EQ(parseSplineScheme("catmull"), std::nullopt);
}

TEST(QuatSpline, RefusesAZeroKeyNamingItAndTooFewOrTooManyKeys) {
    const std::vector<Quat> withZero = {Quat::identity(), {0, 0, 0, 0}, Quat::identity()};
    try {
        makeQuatSpline(withZero, SplineScheme::Slerp);
        FAIL() << "no throw";
    } catch (const MathError& e) {
        EXPECT_NE(std::string(e.what()).find("key 1"), std::string::npos) << e.what();
    }
    EXPECT_THROW(makeQuatSpline(std::vector<Quat>{Quat::identity()}, SplineScheme::Squad), MathError);
    EXPECT_THROW(makeQuatSpline(std::vector<Quat>(kMaxSplineKeys + 1, Quat::identity()), SplineScheme::Slerp),
                 MathError);
}

// ---- the formulas against independent evaluations ----------------------------------------

TEST(PiecewiseSlerp, IsGlmSlerpOfTheSegmentsTwoKeys) {
    Random rng;
    for (int trial = 0; trial < 200; ++trial) {
        const std::vector<Quat> keys = randomKeys(rng, 5);
        const QuatSpline spline = makeQuatSpline(keys, SplineScheme::Slerp);
        const double t = rng.uniform(0.0, 4.0);
        const std::size_t i = static_cast<std::size_t>(t);
        const Quat expected =
            fromGlm(glm::slerp(toGlm(keys[i]), toGlm(keys[i + 1]), t - static_cast<double>(i)));
        EXPECT_LT(maxDiff(evaluate(spline, t), expected), 1e-12) << "t " << t;
    }
}

// d_i and e_i built from the axis and angle of X = c_{i+1} c_{i−1}⁻¹ (GLM): X^{±1/6} is the
// turn of ±θ/6 about X's axis.
TEST(CatmullRom, ControlPointsAreASixthOfTheNeighboursTransitionByAxisAngle) {
    Random rng;
    for (int trial = 0; trial < 100; ++trial) {
        const std::vector<Quat> keys = randomKeys(rng, 6);
        const CatmullRomControls controls = catmullRomControls(keys);
        for (std::size_t i = 0; i < keys.size(); ++i) {
            const glm::dquat before = toGlm(keys[i == 0 ? 0 : i - 1]);
            const glm::dquat after = toGlm(keys[std::min(i + 1, keys.size() - 1)]);
            glm::dquat x = after * glm::inverse(before);
            if (x.w < 0) x = -x;
            const double angle = glm::angle(x);
            const glm::dvec3 axis = angle > 0 ? glm::axis(x) : glm::dvec3(1, 0, 0);
            const glm::dquat c = toGlm(keys[i]);
            EXPECT_LT(maxDiff(controls.d[i], fromGlm(glm::angleAxis(angle / 6, axis) * c)), 1e-12);
            EXPECT_LT(maxDiff(controls.e[i], fromGlm(glm::angleAxis(-angle / 6, axis) * c)), 1e-12);
        }
    }
}

TEST(CatmullRom, PhantomKeysMakeTheEndControlsASixthOfTheFirstAndLastSegment) {
    const std::vector<Quat> keys = {Quat::identity(), fromAxisAngle({0, 0, 1}, 0.6),
                                    fromAxisAngle({0, 0, 1}, 1.5)};
    const CatmullRomControls controls = catmullRomControls(keys);
    EXPECT_LT(maxDiff(controls.d[0], fromAxisAngle({0, 0, 1}, 0.1)), kChain);  // c_{−1} = c_0
    EXPECT_LT(maxDiff(controls.e[2], fromAxisAngle({0, 0, 1}, 1.5 - 0.9 / 6)), kChain);  // c_3 = c_2
}

TEST(CatmullRom, IsDeCasteljauOfGlmSlerpOnTheBezierControls) {
    Random rng;
    for (int trial = 0; trial < 200; ++trial) {
        const std::vector<Quat> keys = randomKeys(rng, 5);
        const QuatSpline spline = makeQuatSpline(keys, SplineScheme::CatmullRom);
        const CatmullRomControls controls = catmullRomControls(keys);
        const double t = rng.uniform(0.0, 4.0);
        const std::size_t i = static_cast<std::size_t>(t);
        const double u = t - static_cast<double>(i);
        const glm::dquat p0 = toGlm(keys[i]), p1 = toGlm(controls.d[i]),
                         p2 = toGlm(controls.e[i + 1]), p3 = toGlm(keys[i + 1]);
        const glm::dquat a = glm::slerp(p0, p1, u), b = glm::slerp(p1, p2, u),
                         c = glm::slerp(p2, p3, u);
        const glm::dquat expected = glm::slerp(glm::slerp(a, b, u), glm::slerp(b, c, u), u);
        EXPECT_LT(maxDiff(evaluate(spline, t), fromGlm(expected)), 1e-12) << "t " << t;
    }
}

TEST(Squad, AlignsSignsSoNeighbouringKeysHaveNonNegativeDot) {
    Random rng;
    const std::vector<Quat> keys = randomKeys(rng, 20);
    const std::vector<Quat> aligned = alignSigns(keys);
    EXPECT_EQ(aligned[0], keys[0]);
    for (std::size_t i = 0; i < keys.size(); ++i) {
        EXPECT_TRUE(aligned[i] == keys[i] || aligned[i] == -keys[i]);
        if (i > 0) {
            EXPECT_GE(dot(aligned[i - 1], aligned[i]), 0.0);
        }
    }
}

// GLM's intermediate is the world-frame form exp(−(log(c_{i+1} c_i⁻¹) + log(c_{i−1} c_i⁻¹))/4) c_i
// of the same point (log(c⁻¹ X c) = c⁻¹ log(X) c).
TEST(Squad, InnerPointsAreGlmIntermediateAndTheEndsAreTheKeys) {
    Random rng;
    for (int trial = 0; trial < 100; ++trial) {
        const std::vector<Quat> keys = alignSigns(randomKeys(rng, 6));
        const std::vector<Quat> s = squadControls(keys);
        EXPECT_EQ(s.front(), keys.front());
        EXPECT_EQ(s.back(), keys.back());
        for (std::size_t i = 1; i + 1 < keys.size(); ++i) {
            const glm::dquat expected =
                glm::intermediate(toGlm(keys[i - 1]), toGlm(keys[i]), toGlm(keys[i + 1]));
            EXPECT_LT(maxDiff(s[i], fromGlm(expected)), 1e-12) << "key " << i;
        }
    }
}

// glm::squad = mix(mix(q1, q2, h), mix(s1, s2, h), 2(1−h)h) with GLM's mix, which never flips
// a sign: the formula exactly as given.
TEST(Squad, IsGlmSquadOfTheAlignedKeysAndInnerPoints) {
    Random rng;
    for (int trial = 0; trial < 200; ++trial) {
        const std::vector<Quat> keys = randomKeys(rng, 5);
        const QuatSpline spline = makeQuatSpline(keys, SplineScheme::Squad);
        const std::vector<Quat> aligned = alignSigns(keys);
        const std::vector<Quat> s = squadControls(aligned);
        const double t = rng.uniform(0.0, 4.0);
        const std::size_t i = static_cast<std::size_t>(t);
        const glm::dquat expected = glm::squad(toGlm(aligned[i]), toGlm(aligned[i + 1]), toGlm(s[i]),
                                               toGlm(s[i + 1]), t - static_cast<double>(i));
        EXPECT_LT(maxDiff(evaluate(spline, t), fromGlm(expected)), 1e-12) << "t " << t;
    }
}

// ---- the laws -----------------------------------------------------------------------------

TEST(EveryScheme, PassesThroughEveryKey) {
    Random rng;
    for (SplineScheme scheme : kAllSchemes) {
        SCOPED_TRACE(std::string(toString(scheme)));
        for (int trial = 0; trial < 50; ++trial) {
            const std::vector<Quat> keys = randomKeys(rng, 7);
            const QuatSpline spline = makeQuatSpline(keys, scheme);
            for (std::size_t k = 0; k < keys.size(); ++k) {
                // Exactly the key, bit for bit: the last one too (u = 1 of the last segment),
                // up to the sign the scheme arrives with (the short way, squad's aligned keys).
                const Quat& key = spline.keys[k];
                EXPECT_LT(maxDiffUpToSign(key, keys[k]), kChain) << "key " << k;
                const Quat q = evaluate(spline, static_cast<double>(k));
                const Quat s = dot(q, key) < 0.0 ? -q : q;
                EXPECT_EQ(s.w, key.w) << "key " << k;
                EXPECT_EQ(s.x, key.x) << "key " << k;
                EXPECT_EQ(s.y, key.y) << "key " << k;
                EXPECT_EQ(s.z, key.z) << "key " << k;
            }
            if (HasFailure()) return;
        }
    }
}

TEST(EveryScheme, EndsExactlyOnTheLastKeyAsTheUserGaveIt) {
    // Keys unit to rounding are used as given (not renormalized by an ulp): the curve's end is
    // the user's last key. 30° steps about y: every scheme arrives at +c_{N−1}.
    std::vector<Quat> keys;
    for (int i = 0; i < 5; ++i) keys.push_back(fromAxisAngle({0.0, 1.0, 0.0}, 0.5236 * i + 0.1));
    for (SplineScheme scheme : kAllSchemes) {
        const QuatSpline spline = makeQuatSpline(keys, scheme);
        const Quat end = evaluate(spline, 4.0);
        EXPECT_EQ(end.w, keys[4].w) << toString(scheme);
        EXPECT_EQ(end.x, keys[4].x) << toString(scheme);
        EXPECT_EQ(end.y, keys[4].y) << toString(scheme);
        EXPECT_EQ(end.z, keys[4].z) << toString(scheme);
        EXPECT_EQ(rbtSpline(std::vector<Rbt>{Rbt::fromRotation(keys[0]), Rbt::fromRotation(keys[1])}, scheme, 1.0).r,
                  keys[1]) << toString(scheme);
    }
}

TEST(EveryScheme, KeepsUnitNormEverywhere) {
    Random rng;
    for (SplineScheme scheme : kAllSchemes) {
        const QuatSpline spline = makeQuatSpline(randomKeys(rng, 8), scheme);
        for (int j = 0; j <= 700; ++j) {
            const Quat q = evaluate(spline, 0.01 * j);
            EXPECT_NEAR(norm(q), 1.0, 1e-14) << toString(scheme) << " t " << 0.01 * j;
        }
    }
}

TEST(EveryScheme, RepeatedAndAntipodalKeysGiveNoNaNAndStandStill) {
    const Quat q = fromAxisAngle({1, 2, 3}, 0.7);
    const std::vector<Quat> keys = {q, q, -q, q};  // one rotation, keyed four times
    for (SplineScheme scheme : kAllSchemes) {
        SCOPED_TRACE(std::string(toString(scheme)));
        const QuatSpline spline = makeQuatSpline(keys, scheme);
        for (const SplineSample& s : sampleEvenly(spline, 31)) {
            EXPECT_LT(maxDiffUpToSign(s.q, q), kChain) << "t " << s.t;
            EXPECT_LT(s.omega, 1e-9) << "t " << s.t;
            EXPECT_TRUE(std::isfinite(s.omegaDot)) << "t " << s.t;
        }
    }
}

// ω⃗ from both sides of key k by plain finite differences of evaluate(): rotation vector of
// q(k) q(k−δ)⁻¹ and of q(k+δ) q(k)⁻¹, over δ. Each is ω⃗ to O(δ|ω⃗'|).
struct OneSidedVelocities {
    Vec3 left, right;
};
OneSidedVelocities velocitiesAround(const QuatSpline& spline, double k) {
    constexpr double delta = 1e-6;
    const Quat q = evaluate(spline, k);
    return {rotationVector(q * conjugate(evaluate(spline, k - delta))) / delta,
            rotationVector(evaluate(spline, k + delta) * conjugate(q)) / delta};
}

TEST(AngularVelocity, IsContinuousAtInteriorKeysForCatmullRomAndSquad) {
    Random rng;
    for (SplineScheme scheme : {SplineScheme::CatmullRom, SplineScheme::Squad}) {
        SCOPED_TRACE(std::string(toString(scheme)));
        for (int trial = 0; trial < 50; ++trial) {
            const QuatSpline spline = makeQuatSpline(randomKeys(rng, 6), scheme);
            for (int k = 1; k <= 4; ++k) {
                const OneSidedVelocities v = velocitiesAround(spline, k);
                // δ = 1e-6 against |ω⃗'| of a few rad per unit T²: a mismatch of ~1e-5.
                EXPECT_LT(maxDiff(v.left, v.right), 1e-4) << "key " << k;
            }
        }
    }
}

// ---- keys at their own times (a recording's uneven sampling) ------------------------------

// Times 0 < t_1 < … with gaps from 0.0077 to 0.11 s, as TUM's.
std::vector<double> unevenTimes(Random& rng, std::size_t n) {
    std::vector<double> t{0.0};
    while (t.size() < n) t.push_back(t.back() + rng.uniform(0.0077, 0.11));
    return t;
}

TEST(SplineTimes, TheSegmentIsFoundByTimeAndUIsTheFractionOfItsSpan) {
    const std::vector<double> times = {0.0, 0.5, 2.0, 2.25};
    const SplineTime a = splineTime(times, 4, 1.25);
    EXPECT_EQ(a.segment, 1u);
    EXPECT_DOUBLE_EQ(a.u, 0.5);
    EXPECT_EQ(splineTime(times, 4, 2.0).segment, 2u);
    EXPECT_EQ(splineTime(times, 4, 2.25).segment, 2u) << "the last key belongs to the last segment";
    EXPECT_DOUBLE_EQ(splineTime(times, 4, 2.25).u, 1.0);
    EXPECT_THROW(splineTime(times, 4, 2.2500001), MathError);
    EXPECT_THROW(makeQuatSpline(std::vector<Quat>(4, Quat::identity()), SplineScheme::Slerp,
                                std::vector<double>{0.0, 1.0, 1.0, 2.0}),
                 MathError);
}

TEST(SplineTimes, SlerpAtRealTimesIsThePerSegmentFormula) {
    Random rng;
    for (int trial = 0; trial < 20; ++trial) {
        const std::vector<Quat> keys = randomKeys(rng, 8);
        const std::vector<double> times = unevenTimes(rng, 8);
        const QuatSpline spline = makeQuatSpline(keys, SplineScheme::Slerp, times);
        for (int j = 0; j < 50; ++j) {
            const double t = rng.uniform(0.0, times.back());
            std::size_t i = 0;
            while (i + 2 < times.size() && times[i + 1] <= t) ++i;
            const double u = (t - times[i]) / (times[i + 1] - times[i]);
            const Quat expected = fromGlm(glm::slerp(toGlm(spline.keys[i]), toGlm(spline.keys[i + 1]), u));
            EXPECT_LT(maxDiffUpToSign(evaluate(spline, t), expected), 1e-12) << "t = " << t;
        }
    }
}

// ω⃗ just before and just after time t_k, in rad per second (one-sided differences).
OneSidedVelocities velocitiesAroundTime(const QuatSpline& spline, double t) {
    constexpr double delta = 1e-7;
    const Quat q = evaluate(spline, t);
    return {2.0 * quatLog(shortWayRepresentative(q * conjugate(evaluate(spline, t - delta)))).vec() / delta,
            2.0 * quatLog(shortWayRepresentative(evaluate(spline, t + delta) * conjugate(q))).vec() / delta};
}

TEST(SplineTimes, AngularVelocityIsContinuousInRadiansPerSecondAtUnevenKeys) {
    Random rng;
    for (SplineScheme scheme : {SplineScheme::CatmullRom, SplineScheme::Squad}) {
        SCOPED_TRACE(std::string(toString(scheme)));
        double worst = 0.0;
        for (int trial = 0; trial < 50; ++trial) {
            std::vector<Quat> keys;  // turns of 0.02–0.4 rad between samples 8–110 ms apart
            keys.push_back(rng.unitQuat());
            while (keys.size() < 6) keys.push_back(fromAxisAngle(rng.unitVec(), rng.uniform(0.02, 0.4)) * keys.back());
            const std::vector<double> times = unevenTimes(rng, 6);
            const QuatSpline spline = makeQuatSpline(keys, scheme, times);
            for (int k = 1; k <= 4; ++k) {
                const OneSidedVelocities v = velocitiesAroundTime(spline, times[static_cast<std::size_t>(k)]);
                // sampleAt agrees in rad/s (the right-hand segment's derivative, per second).
                EXPECT_LT(maxDiff(sampleAt(spline, times[static_cast<std::size_t>(k)]).angularVelocity, v.right),
                          1e-3 * (1.0 + glm::length(v.right)));
                worst = std::max(worst, maxDiff(v.left, v.right) / (1.0 + glm::length(v.right)));
            }
        }
        // δ = 1e-7 s against |ω⃗'| of up to ~1e3 rad/s²: a mismatch of ~1e-4 relative.
        EXPECT_LT(worst, 1e-3);
    }
}

TEST(SplineTimes, WithoutTheTimesTheUnevenKeysVelocityWouldJump) {
    // The same keys with uniform control points (as if the times were ignored) break ω at a
    // key between a short and a long gap: the test above can fail.
    Random rng;
    const std::vector<Quat> keys = {Quat::identity(), fromAxisAngle({0, 0, 1}, 0.1),
                                    fromAxisAngle({0, 0, 1}, 0.2), fromAxisAngle({0, 0, 1}, 0.3)};
    const std::vector<double> times = {0.0, 0.01, 0.11, 0.12};
    for (SplineScheme scheme : {SplineScheme::CatmullRom, SplineScheme::Squad}) {
        QuatSpline spline = makeQuatSpline(keys, scheme, times);
        const OneSidedVelocities timed = velocitiesAroundTime(spline, 0.01);
        EXPECT_LT(maxDiff(timed.left, timed.right), 1e-3 * glm::length(timed.right)) << toString(scheme);
        const QuatSpline uniform = makeQuatSpline(keys, scheme);
        spline.outer = uniform.outer;
        spline.inner = uniform.inner.empty() ? uniform.outer : uniform.inner;
        const OneSidedVelocities ignored = velocitiesAroundTime(spline, 0.01);
        EXPECT_GT(maxDiff(ignored.left, ignored.right), 0.1 * glm::length(ignored.right)) << toString(scheme);
    }
}

TEST(SplineTimes, EqualSpacingGivesTheUniformCurveScaledInTime) {
    Random rng;
    const std::vector<Quat> keys = randomKeys(rng, 6);
    const std::vector<double> times = {0.0, 0.5, 1.0, 1.5, 2.0, 2.5};
    for (SplineScheme scheme : kAllSchemes) {
        const QuatSpline timed = makeQuatSpline(keys, scheme, times);
        const QuatSpline uniform = makeQuatSpline(keys, scheme);
        for (double t : {0.0, 0.3, 1.1, 2.5}) {
            EXPECT_LT(maxDiffUpToSign(evaluate(timed, t), evaluate(uniform, 2.0 * t)), 1e-14);
            EXPECT_LT(maxDiff(sampleAt(timed, t).angularVelocity, 2.0 * sampleAt(uniform, 2.0 * t).angularVelocity), 1e-8);
        }
    }
}

TEST(SplineTimes, ChannelCatmullRomHasContinuousVelocityAtUnevenKeys) {
    const std::vector<double> p = {0.0, 1.0, 1.5, 4.0, 4.2};
    const std::vector<double> times = {0.0, 0.02, 0.2, 0.23, 0.5};
    for (std::size_t k = 1; k + 1 < p.size(); ++k) {
        const double t = times[k], d = 1e-7;
        const double left = (catmullRomPiecewise<double>(p, t, times) - catmullRomPiecewise<double>(p, t - d, times)) / d;
        const double right = (catmullRomPiecewise<double>(p, t + d, times) - catmullRomPiecewise<double>(p, t, times)) / d;
        EXPECT_NEAR(left, right, 1e-4 * (1.0 + std::abs(right))) << "key " << k;
        EXPECT_NEAR(right, (p[k + 1] - p[k - 1]) / (times[k + 1] - times[k - 1]), 1e-4 * (1.0 + std::abs(right)));
    }
}

TEST(AngularVelocity, JumpsAtInteriorKeysForPiecewiseSlerp) {
    Random rng;
    for (int trial = 0; trial < 50; ++trial) {
        const QuatSpline spline = makeQuatSpline(randomKeys(rng, 6), SplineScheme::Slerp);
        for (int k = 1; k <= 4; ++k) {
            const OneSidedVelocities v = velocitiesAround(spline, k);
            // Left: the transition into key k; right: the one out of it. Random turns of
            // 0.3–2.1 rad about random axes differ by far more than the differences' error.
            EXPECT_GT(maxDiff(v.left, v.right), 0.01) << "key " << k;
        }
    }
}

// ---- sampling: ω and ω' against closed forms ------------------------------------------------

TEST(SampleAt, PiecewiseSlerpTurnsAtTheSegmentsAngleWithZeroAcceleration) {
    Random rng;
    const std::vector<Quat> keys = randomKeys(rng, 5);
    const QuatSpline spline = makeQuatSpline(keys, SplineScheme::Slerp);
    for (int j = 0; j <= 40; ++j) {
        const double t = 0.1 * j;
        const SplineSample s = sampleAt(spline, t);
        const std::size_t i = splineTime(keys.size(), t).segment;
        const Vec3 expected = rotationVector(keys[i + 1] * conjugate(keys[i]));
        EXPECT_LT(maxDiff(s.angularVelocity, expected), 1e-11) << "t " << t;
        EXPECT_NEAR(s.omega, angleBetween(keys[i], keys[i + 1]), 1e-11) << "t " << t;
        EXPECT_LT(glm::length(s.angularAcceleration), 1e-8) << "t " << t;
        EXPECT_NEAR(s.omegaDot, 0.0, 1e-8) << "t " << t;
    }
}

// The Bézier leaves c_i at three times its first leg: ω⃗(i) = 3 rotvec(d_i c_i⁻¹) =
// ½ rotvec(c_{i+1} c_{i−1}⁻¹), the Catmull-Rom tangent (phantoms at the ends).
TEST(SampleAt, CatmullRomVelocityAtAKeyIsHalfTheNeighboursTransition) {
    Random rng;
    for (int trial = 0; trial < 20; ++trial) {
        const std::vector<Quat> keys = randomKeys(rng, 5);
        const QuatSpline spline = makeQuatSpline(keys, SplineScheme::CatmullRom);
        for (std::size_t k = 0; k < keys.size(); ++k) {
            const Quat before = keys[k == 0 ? 0 : k - 1], after = keys[std::min(k + 1, keys.size() - 1)];
            const Vec3 expected = 0.5 * rotationVector(after * conjugate(before));
            EXPECT_LT(maxDiff(sampleAt(spline, static_cast<double>(k)).angularVelocity, expected), 1e-11)
                << "key " << k;
        }
    }
}

// squad'(0) = c_i (log(c_i⁻¹ c_{i+1}) + 2 log(c_i⁻¹ s_i)) = c_i (L₊ − L₋)/2 with
// L± = log(c_i⁻¹ c_{i±1}): in the body frame ω⃗ = vec(L₊ − L₋); at the ends (s = c) 2 L₊ or 2 L₋.
TEST(SampleAt, SquadVelocityAtAKeyIsTheDifferenceOfTheNeighboursLogs) {
    Random rng;
    for (int trial = 0; trial < 20; ++trial) {
        const std::vector<Quat> keys = alignSigns(randomKeys(rng, 5));
        const QuatSpline spline = makeQuatSpline(keys, SplineScheme::Squad);
        for (std::size_t k = 0; k < keys.size(); ++k) {
            const glm::dquat c = toGlm(keys[k]), inv = glm::inverse(c);
            const glm::dquat lPlus = k + 1 < keys.size() ? glm::log(inv * toGlm(keys[k + 1])) : glm::dquat(0, 0, 0, 0);
            const glm::dquat lMinus = k > 0 ? glm::log(inv * toGlm(keys[k - 1])) : glm::dquat(0, 0, 0, 0);
            const double scale = (k == 0 || k + 1 == keys.size()) ? 2.0 : 1.0;
            const glm::dvec3 body = scale * (glm::dvec3(lPlus.x, lPlus.y, lPlus.z) -
                                             glm::dvec3(lMinus.x, lMinus.y, lMinus.z));
            const Vec3 expected = glm::rotate(c, body);
            EXPECT_LT(maxDiff(sampleAt(spline, static_cast<double>(k)).angularVelocity, expected), 1e-11)
                << "key " << k;
        }
    }
}

TEST(SampleAt, AccelerationIsTheRateOfChangeOfTheVelocity) {
    Random rng;
    for (SplineScheme scheme : kAllSchemes) {
        const QuatSpline spline = makeQuatSpline(randomKeys(rng, 5), scheme);
        for (double t : {0.3, 1.5, 2.7, 3.4}) {
            constexpr double d = 1e-4;
            const SplineSample s = sampleAt(spline, t);
            const Vec3 expected = (sampleAt(spline, t + d).angularVelocity -
                                   sampleAt(spline, t - d).angularVelocity) / (2 * d);
            EXPECT_LT(maxDiff(s.angularAcceleration, expected), 1e-6) << toString(scheme) << " t " << t;
            const double speedRate = (sampleAt(spline, t + d).omega - sampleAt(spline, t - d).omega) / (2 * d);
            EXPECT_NEAR(s.omegaDot, speedRate, 1e-6) << toString(scheme) << " t " << t;
        }
    }
}

TEST(SampleEvenly, SpansTheWholeTimelineInEqualSteps) {
    const std::vector<Quat> keys = {Quat::identity(), fromAxisAngle({0, 1, 0}, 1.0),
                                    fromAxisAngle({1, 0, 0}, 1.0), Quat::identity()};
    const std::vector<SplineSample> samples = sampleEvenly(makeQuatSpline(keys, SplineScheme::Squad), 7);
    ASSERT_EQ(samples.size(), 7u);
    for (std::size_t j = 0; j < samples.size(); ++j) EXPECT_DOUBLE_EQ(samples[j].t, 0.5 * static_cast<double>(j));
    EXPECT_EQ(samples.back().t, 3.0);
    EXPECT_THROW(sampleEvenly(makeQuatSpline(keys, SplineScheme::Squad), 1), MathError);
}

// ---- per channel ----------------------------------------------------------------------------

// The Hermite form of Catmull-Rom: tangents m_i = (p_{i+1} − p_{i−1})/2 (phantoms at the
// ends), p(u) = h00 p_i + h10 m_i + h01 p_{i+1} + h11 m_{i+1}.
double hermiteCatmullRom(const std::vector<double>& p, double t) {
    const std::size_t n = p.size();
    const std::size_t i = std::min(static_cast<std::size_t>(t), n - 2);
    const double u = t - static_cast<double>(i);
    const auto at = [&](std::ptrdiff_t k) {
        return p[static_cast<std::size_t>(std::clamp<std::ptrdiff_t>(k, 0, static_cast<std::ptrdiff_t>(n) - 1))];
    };
    const auto ii = static_cast<std::ptrdiff_t>(i);
    const double m0 = (at(ii + 1) - at(ii - 1)) / 2, m1 = (at(ii + 2) - at(ii)) / 2;
    const double h00 = 2 * u * u * u - 3 * u * u + 1, h10 = u * u * u - 2 * u * u + u;
    const double h01 = -2 * u * u * u + 3 * u * u, h11 = u * u * u - u * u;
    return h00 * at(ii) + h10 * m0 + h01 * at(ii + 1) + h11 * m1;
}

TEST(ChannelSpline, CatmullRomIsTheHermiteFormWithCentralTangents) {
    Random rng;
    std::vector<double> p(6);
    for (double& v : p) v = rng.uniform(-3, 3);
    for (int j = 0; j <= 50; ++j) {
        const double t = 0.1 * j;
        EXPECT_NEAR(catmullRomPiecewise<double>(p, t), hermiteCatmullRom(p, t), 1e-14) << "t " << t;
    }
}

TEST(ChannelSpline, LerpIsPiecewiseLinearAndBothPassThroughTheKeys) {
    const std::vector<Vec3> p = {{0, 0, 0}, {2, 0, 0}, {2, 4, 0}};
    EXPECT_EQ(lerpPiecewise<Vec3>(p, 0.25), Vec3(0.5, 0, 0));
    EXPECT_EQ(lerpPiecewise<Vec3>(p, 1.5), Vec3(2, 2, 0));
    for (ChannelScheme scheme : {ChannelScheme::Lerp, ChannelScheme::CatmullRom})
        for (std::size_t k = 0; k < p.size(); ++k)
            EXPECT_LT(maxDiff(channelSpline<Vec3>(p, scheme, static_cast<double>(k)), p[k]), 1e-15);
}

TEST(ChannelSpline, MatrixEntriesPassThroughTheKeysButAreNotARotationBetween) {
    const std::vector<Quat> keys = {Quat::identity(), fromAxisAngle({0, 0, 1}, 2.0),
                                    fromAxisAngle({1, 0, 0}, 2.0)};
    for (ChannelScheme scheme : {ChannelScheme::Lerp, ChannelScheme::CatmullRom}) {
        for (std::size_t k = 0; k < keys.size(); ++k) {
            const MatrixLerp m = matrixSpline(keys, scheme, static_cast<double>(k));
            EXPECT_LT(maxDiff(m.m, toMat3(keys[k])), 1e-15);
            EXPECT_TRUE(m.isRotation());
        }
        EXPECT_FALSE(matrixSpline(keys, scheme, 0.5).isRotation());
    }
}

TEST(ChannelSpline, EulerAnglesAreSplinedPerAngleAndRecomposed) {
    const std::vector<Quat> keys = {fromEuler({0.1, 0.2, 0.3}), fromEuler({0.5, -0.2, 0.9}),
                                    fromEuler({1.0, 0.4, -0.3})};
    const EulerLerp e = eulerSpline(keys, ChannelScheme::CatmullRom, 1.25);
    std::vector<double> first = {0.1, 0.5, 1.0};
    EXPECT_NEAR(e.angles.x, hermiteCatmullRom(first, 1.25), 1e-14);
    EXPECT_LT(maxDiff(e.q, fromEuler(e.angles)), 1e-15);
    EXPECT_LT(maxDiffUpToSign(eulerSpline(keys, ChannelScheme::Lerp, 2.0).q, keys[2]), kChain);
}

TEST(RbtSpline, TranslationFollowsTheSchemeLinearForSlerpCatmullRomOtherwise) {
    const std::vector<Rbt> keys = {{{0, 0, 0}, Quat::identity()},
                                   {{1, 0, 0}, fromAxisAngle({0, 0, 1}, 1.0)},
                                   {{1, 1, 0}, fromAxisAngle({0, 0, 1}, 2.0)}};
    const std::vector<double> xs = {0, 1, 1};
    EXPECT_NEAR(rbtSpline(keys, SplineScheme::Slerp, 0.5).t.x, 0.5, 1e-15);
    EXPECT_NEAR(rbtSpline(keys, SplineScheme::CatmullRom, 0.5).t.x, hermiteCatmullRom(xs, 0.5), 1e-15);
    EXPECT_NEAR(rbtSpline(keys, SplineScheme::Squad, 0.5).t.x, hermiteCatmullRom(xs, 0.5), 1e-15);
    EXPECT_LT(maxDiff(rbtSpline(keys, SplineScheme::Slerp, 1.5).r, fromAxisAngle({0, 0, 1}, 1.5)), kChain);
}

}  // namespace
}  // namespace rotlab

namespace rotlab {
namespace {

bool sameSplineBits(const QuatSpline& a, const QuatSpline& b) {
    const auto same = [](const std::vector<Quat>& x, const std::vector<Quat>& y) {
        if (x.size() != y.size()) return false;
        for (std::size_t i = 0; i < x.size(); ++i)
            if (!(x[i] == y[i])) return false;
        return true;
    };
    return a.scheme == b.scheme && same(a.keys, b.keys) && same(a.outer, b.outer) && same(a.inner, b.inner) &&
           a.times == b.times;
}

TEST(ReplaceSplineKey, ReplacingOneKeyGivesTheSplineBuiltAnewBitForBit) {
    // Eight keys at uneven times; each key in turn moved a little (not past a hemisphere).
    std::vector<Quat> keys;
    std::vector<double> times;
    for (int i = 0; i < 8; ++i) {
        keys.push_back(fromAxisAngle(glm::normalize(Vec3{0.3 * i, 1.0, 0.2 - 0.1 * i}), 0.4 * i));
        times.push_back(i == 0 ? 0.0 : times.back() + 0.02 + 0.013 * (i % 3));
    }
    for (const SplineScheme scheme : {SplineScheme::Slerp, SplineScheme::CatmullRom, SplineScheme::Squad})
        for (const bool timed : {false, true})
            for (std::size_t k = 0; k < keys.size(); ++k) {
                const std::vector<double> t = timed ? times : std::vector<double>{};
                QuatSpline spline = makeQuatSpline(keys, scheme, t);
                std::vector<Quat> moved = keys;
                moved[k] = 1.5 * (fromAxisAngle({0.0, 0.0, 1.0}, 0.05) * keys[k]);  // not unit: normalized
                ASSERT_TRUE(replaceSplineKey(spline, k, moved[k])) << toString(scheme) << " key " << k;
                EXPECT_TRUE(sameSplineBits(spline, makeQuatSpline(moved, scheme, t)))
                    << toString(scheme) << (timed ? " timed" : "") << " key " << k;
            }
}

TEST(ReplaceSplineKey, ASquadKeyThatWouldFlipItsSuccessorsSignIsLeftToARebuild) {
    // Keys 90° apart in turn; key 1 moved to the far side of key 2's hemisphere.
    const std::vector<Quat> keys = {Quat::identity(), fromAxisAngle({0.0, 1.0, 0.0}, 1.0),
                                    fromAxisAngle({0.0, 1.0, 0.0}, 2.0), fromAxisAngle({0.0, 1.0, 0.0}, 3.0)};
    QuatSpline spline = makeQuatSpline(keys, SplineScheme::Squad);
    const QuatSpline before = spline;
    const Quat far = fromAxisAngle({0.0, 1.0, 0.0}, -2.2);  // w > 0 beside key 0, but · key 2 < 0
    ASSERT_GE(dot(far, spline.keys[0]), 0.0);
    ASSERT_LT(dot(far, spline.keys[2]), 0.0);
    EXPECT_FALSE(replaceSplineKey(spline, 1, far));
    EXPECT_TRUE(sameSplineBits(spline, before)) << "unchanged when refused";
    EXPECT_THROW(replaceSplineKey(spline, 1, Quat{0.0, 0.0, 0.0, 0.0}), MathError);
    EXPECT_THROW(replaceSplineKey(spline, 4, Quat::identity()), MathError);
}

}  // namespace
}  // namespace rotlab
