// Power Q^α (direct, short, long), slerp = (b a⁻¹)^α a with the same paths, and nlerp.
#include "math/power.h"

#include "test_support.h"

#include <glm/ext/quaternion_exponential.hpp>
#include <glm/gtc/quaternion.hpp>

#include <cmath>
#include <numbers>

namespace rotlab {
namespace {

using namespace rotlab::testing;
constexpr PowerPath kAllPaths[] = {PowerPath::Direct, PowerPath::Short, PowerPath::Long};

TEST(Pow, AlphaZeroIsExactlyTheIdentity) {
    Random rnd;
    for (int n = 0; n < kSweep; ++n) {
        const Quat q = rnd.unitQuat();
        for (PowerPath path : kAllPaths) ASSERT_EQ(pow(q, 0.0, path), Quat::identity());
    }
}

TEST(Pow, AlphaOneIsTheChosenRepresentative) {
    Random rnd;
    for (int n = 0; n < kSweep; ++n) {
        const Quat q = rnd.unitQuat();
        // cos(atan2(|v|, w)) and sin(...)·v/|v| reproduce w and v up to a few roundings.
        ASSERT_LE(maxDiff(pow(q, 1.0), q), kFewUlps) << toString(q);
        ASSERT_LE(maxDiff(powShortWay(q, 1.0), shortWayRepresentative(q)), kFewUlps);
        ASSERT_LE(maxDiff(powLongWay(q, 1.0), -shortWayRepresentative(q)), kFewUlps);
    }
}

TEST(Pow, AlphaHalfIsTheSquareRoot) {
    Random rnd;
    for (int n = 0; n < kSweep; ++n) {
        const Quat q = rnd.unitQuat();
        const Quat h = pow(q, 0.5);
        ASSERT_LE(maxDiff(h * h, q), kChain);
        const Quat hs = powShortWay(q, 0.5);
        ASSERT_LE(maxDiff(hs * hs, shortWayRepresentative(q)), kChain);
        ASSERT_GE(hs.w, kSqrtHalf - kFewUlps);  // half of at most π: at most π/2
    }
    // Hard-coded: half of 90° about z is 45° about z.
    EXPECT_LE(maxDiff(pow(Quat{kSqrtHalf, 0, 0, kSqrtHalf}, 0.5),
                      Quat{std::cos(kPi / 8), 0, 0, std::sin(kPi / 8)}),
              kFewUlps);
    EXPECT_LE(maxDiff(pow(Quat{kSqrtHalf, 0, 0, kSqrtHalf}, 0.5),
                      Quat{0.92387953251128674, 0, 0, 0.38268343236508978}),
              kFewUlps);
}

TEST(Pow, IsTheNotesFormulaForEveryAngle) {
    // [cos(θ/2), â sin(θ/2)]^α = [cos(αθ/2), â sin(αθ/2)] for θ ∈ (−2π, 2π), direct path.
    Random rnd;
    for (int n = 0; n < kSweep; ++n) {
        const Vec3 axis = rnd.unitVec();
        const double theta = rnd.uniform(-2 * kPi, 2 * kPi);
        const double alpha = rnd.uniform(-2, 3);  // outside [0, 1] too
        const Quat q = pow(fromAxisAngle(axis, theta), alpha);
        ASSERT_LE(maxDiff(q, fromAxisAngle(axis, alpha * theta)), kChain)
            << "theta " << theta << " alpha " << alpha;
        ASSERT_NEAR(norm(q), 1.0, kFewUlps);
    }
}

TEST(Pow, MatchesGlmForShortWayQuaternions) {
    // glm::pow as an independent oracle where it is right: w ≥ 0 (its asin branch drops the
    // sign of w) and |v|² above its epsilon cut-off. Its acos/asin steps round more than
    // atan2, hence the chain budget.
    Random rnd;
    double worst = 0.0;
    for (int n = 0; n < kSweep; ++n) {
        const Quat q = shortWayRepresentative(rnd.unitQuat());
        const double alpha = rnd.uniform(-1, 2);
        const double d = maxDiff(pow(q, alpha), fromGlm(glm::pow(toGlm(q), alpha)));
        worst = std::fmax(worst, d);
        ASSERT_LE(d, kChain) << toString(q) << " alpha " << alpha;
        // glm::slerp from the identity is the short-way power too.
        ASSERT_LE(maxDiff(powShortWay(q, alpha),
                          fromGlm(glm::slerp(glm::dquat(1, 0, 0, 0), toGlm(q), alpha))),
                  kChain);
    }
    RecordProperty("worst", std::to_string(worst));
}

TEST(Pow, DirectGoesTheLongWayWhenWIsNegative) {
    const Quat q = fromAxisAngle({0, 0, 1}, 1.5 * kPi);  // 270° ccw about z: w < 0
    ASSERT_LT(q.w, 0.0);
    // direct: half of 270° ccw = 135° ccw.
    EXPECT_LE(maxDiff(pow(q, 0.5), fromAxisAngle({0, 0, 1}, 0.75 * kPi)), kFewUlps);
    EXPECT_LE(maxDiff(pow(q, 0.5, PowerPath::Long), fromAxisAngle({0, 0, 1}, 0.75 * kPi)),
              kFewUlps);
    // short: −Q is 90° cw; half of it is 45° cw.
    EXPECT_LE(maxDiff(pow(q, 0.5, PowerPath::Short), fromAxisAngle({0, 0, 1}, -0.25 * kPi)),
              kFewUlps);
    EXPECT_LE(
        maxDiff(pow(q, 0.5, PowerPath::Short), Quat{std::cos(kPi / 8), 0, 0, -std::sin(kPi / 8)}),
        kFewUlps);
}

TEST(Pow, ShortAndLongDifferByAHalfTurnAtAlphaHalf) {
    Random rnd;
    for (int n = 0; n < kSweep; ++n) {
        const Quat q = rnd.unitQuat();
        const Quat s = powShortWay(q, 0.5), l = powLongWay(q, 0.5);
        // Same rotation at α = 1, ...
        ASSERT_LE(maxDiff(toMat3(powShortWay(q, 1.0)), toMat3(powLongWay(q, 1.0))), kChain);
        // ... but halves of θ and θ − 2π: they differ by π, l = s · [0, ±â].
        ASSERT_NEAR(angleBetween(s, l), kPi, 1e-7);  // acos-like conditioning at π: √ε
        ASSERT_LE(std::abs(dot(s, l)), kFewUlps);
        // Short turns at most π, long at least π (as angles of the powered representative).
        const double shortAngle =
            2 * std::atan2(glm::length(powShortWay(q, 1.0).vec()), shortWayRepresentative(q).w);
        ASSERT_LE(shortAngle, kPi + kFewUlps);
        ASSERT_LE(
            std::abs(2 * std::atan2(glm::length(l.vec()), l.w) - 0.5 * (2 * kPi - shortAngle)),
            kChain);
    }
}

TEST(Pow, DirectMatchesShortOrLongBySignOfW) {
    Random rnd;
    for (int n = 0; n < kSweep; ++n) {
        const Quat q = rnd.unitQuat();
        const double alpha = rnd.uniform(-1, 2);
        ASSERT_EQ(pow(q, alpha), q.w >= 0 ? powShortWay(q, alpha) : powLongWay(q, alpha));
        ASSERT_EQ(pow(q, alpha, PowerPath::Direct), pow(q, alpha));
        ASSERT_EQ(pow(q, alpha, PowerPath::Short), powShortWay(q, alpha));
        ASSERT_EQ(pow(q, alpha, PowerPath::Long), powLongWay(q, alpha));
    }
}

TEST(Pow, ShortAndDirectAtAnExactFlipTurnCcwAboutTheGivenAxis) {
    // w = ±0 (θ = π): both antipodes have w ≥ 0; short (and direct) keep v's sign.
    for (PowerPath path : {PowerPath::Direct, PowerPath::Short}) {
        EXPECT_LE(maxDiff(pow(Quat{0, 0, 0, 1}, 0.5, path), Quat{kSqrtHalf, 0, 0, kSqrtHalf}),
                  kFewUlps);
        EXPECT_LE(maxDiff(pow(Quat{0, 0, 0, -1}, 0.5, path), Quat{kSqrtHalf, 0, 0, -kSqrtHalf}),
                  kFewUlps);
        EXPECT_LE(maxDiff(pow(Quat{-0.0, 0, 1, 0}, 0.5, path), Quat{kSqrtHalf, 0, kSqrtHalf, 0}),
                  kFewUlps);
    }
}

TEST(Pow, LongAtAnExactFlipTurnsTheOtherWay) {
    // Q and −Q power opposite ways; at θ = π both turn 180°, so the long way takes −Q and turns
    // about −v̂: the short/long toggle changes the motion at a flip too.
    EXPECT_LE(maxDiff(powLongWay(Quat{0, 0, 0, 1}, 0.5), Quat{kSqrtHalf, 0, 0, -kSqrtHalf}),
              kFewUlps);
    EXPECT_LE(maxDiff(powLongWay(Quat{0, 0, 0, -1}, 0.5), Quat{kSqrtHalf, 0, 0, kSqrtHalf}),
              kFewUlps);
    EXPECT_LE(maxDiff(powLongWay(Quat{-0.0, 0, 1, 0}, 0.5), Quat{kSqrtHalf, 0, -kSqrtHalf, 0}),
              kFewUlps);
    EXPECT_EQ(poweredRepresentative(Quat{0, 0.6, 0, 0.8}, PowerPath::Long),
              (Quat{-0.0, -0.6, -0.0, -0.8}));
    EXPECT_EQ(poweredRepresentative(Quat{0, 0.6, 0, 0.8}, PowerPath::Short),
              (Quat{0, 0.6, 0, 0.8}));
    // The same through slerp: a = 1, b = a flip about z; long turns about −z.
    const Quat flipZ{0, 0, 0, 1};
    EXPECT_LE(maxDiff(slerp(Quat::identity(), flipZ, 0.5, PowerPath::Long),
                      Quat{kSqrtHalf, 0, 0, -kSqrtHalf}),
              kFewUlps);
    EXPECT_LE(maxDiff(slerp(Quat::identity(), flipZ, 0.5, PowerPath::Short),
                      Quat{kSqrtHalf, 0, 0, kSqrtHalf}),
              kFewUlps);
}

TEST(Pow, IdentityAndMinusOne) {
    for (double alpha : {-1.0, 0.25, 0.5, 2.0})
        for (PowerPath path : {PowerPath::Direct, PowerPath::Short})
            EXPECT_EQ(pow(Quat::identity(), alpha, path), Quat::identity());
    // −1 = a full turn with no axis: direct and long power it about x (documented).
    EXPECT_LE(maxDiff(pow(Quat{-1, 0, 0, 0}, 0.5), Quat{0, 1, 0, 0}), kEps);
    EXPECT_LE(maxDiff(pow(Quat{-1, 0, 0, 0}, 0.25), Quat{kSqrtHalf, kSqrtHalf, 0, 0}), kEps);
    EXPECT_LE(maxDiff(powLongWay(Quat::identity(), 0.5), Quat{0, 1, 0, 0}), kEps);
    // short: −1 ↦ 1, the identity.
    EXPECT_EQ(powShortWay(Quat{-1, 0, 0, 0}, 0.5), Quat::identity());
}

TEST(Pow, AlphaOutsideUnitIntervalExtrapolates) {
    Random rnd;
    for (int n = 0; n < kSweep; ++n) {
        const Quat q = rnd.unitQuat();
        ASSERT_LE(maxDiff(pow(q, 2.0), q * q), kChain);
        ASSERT_LE(maxDiff(pow(q, 3.0), q * q * q), kChain);
        ASSERT_LE(maxDiff(pow(q, -1.0), conjugate(q)), kFewUlps);
    }
}

TEST(Pow, NoNanAndFullAccuracyNearIdentity) {
    // θ = 1e-9 (and smaller): the vector part ~5e-10 keeps its relative accuracy, because
    // sin(αθ/2)/|v| is formed from accurate small numbers (no 1 − cos cancellation).
    // (θ ≤ 1e-154: |v|² underflows unless |v| is measured at a scale, which pow does.)
    for (double theta : {1e-9, 1e-12, 1e-20, 1e-100, 1e-200, 1e-300}) {
        const Vec3 axis = glm::normalize(Vec3{1, -2, 3});
        const Quat q = fromAxisAngle(axis, theta);
        for (double alpha : {0.0, 0.25, 0.5, 1.0, 2.0}) {
            for (PowerPath path : {PowerPath::Direct, PowerPath::Short}) {
                const Quat p = pow(q, alpha, path);
                ASSERT_TRUE(isFinite(p));
                const Quat expected = fromAxisAngle(axis, alpha * theta);
                ASSERT_NEAR(p.w, expected.w, kEps);
                ASSERT_LE(maxDiff(p.vec(), expected.vec()),
                          kFewUlps * glm::length(expected.vec()) + 1e-320)
                    << "theta " << theta << " alpha " << alpha;
            }
        }
        // The long way from near identity goes almost a full turn.
        const Quat l = powLongWay(q, 0.5);
        ASSERT_TRUE(isFinite(l));
        ASSERT_LE(maxDiff(l, fromAxisAngle(-axis, 0.5 * (2 * kPi - theta))), kChain);
    }
}

TEST(Pow, ASubnormalAxisTheLongWayIsAFiniteTurnAboutIt) {
    // Q = [−1, ŷ s] with s subnormal: θ ≈ 2π about ŷ, a turn with a defined axis whose
    // sin(αθ/2) stays large while 1/|v| overflows. Q^α = [cos απ, ŷ sin απ] to rounding, and the
    // other key [1, ŷ s] taken the long way is its antipode's power: about −ŷ.
    for (double s : {5e-323, 1e-310, 2e-308}) {
        for (double alpha : {0.3, 0.5, 1.0, 1.5, -0.7}) {
            const Quat direct = pow(Quat{-1.0, 0.0, s, 0.0}, alpha);
            const Quat longWay = pow(Quat{1.0, 0.0, s, 0.0}, alpha, PowerPath::Long);
            const double c = std::cos(alpha * kPi), si = std::sin(alpha * kPi);
            ASSERT_TRUE(isFinite(direct) && isFinite(longWay)) << "s " << s << " alpha " << alpha;
            EXPECT_LE(maxDiff(direct, Quat{c, 0.0, si, 0.0}), kFewUlps) << "s " << s << " alpha " << alpha;
            EXPECT_LE(maxDiff(longWay, Quat{c, 0.0, -si, 0.0}), kFewUlps) << "s " << s << " alpha " << alpha;
            EXPECT_NEAR(norm(direct), 1.0, 4e-16);
        }
    }
    EXPECT_LE(maxDiff(quatLog(Quat{-1.0, 0.0, 5e-323, 0.0}), Quat{0.0, 0.0, kPi, 0.0}), kFewUlps);
}

TEST(Pow, NoNanAndAccurateNearHalfTurn) {
    // θ = π − 1e-9: w ≈ 5e-10. Short keeps it, long negates it; both finite and on formula.
    const Vec3 axis = glm::normalize(Vec3{2, 1, -1});
    for (double gap : {1e-9, 1e-12, 1e-15}) {
        const double theta = kPi - gap;
        const Quat q = fromAxisAngle(axis, theta);
        for (double alpha : {0.0, 0.5, 1.0, 1.5}) {
            const Quat s = powShortWay(q, alpha), l = powLongWay(q, alpha);
            ASSERT_TRUE(isFinite(s) && isFinite(l));
            ASSERT_LE(maxDiff(s, fromAxisAngle(axis, alpha * theta)), kChain);
            ASSERT_LE(maxDiff(l, fromAxisAngle(-axis, alpha * (2 * kPi - theta))), kChain);
        }
    }
}

TEST(PowerPathNames, ParseAndPrintRoundTrip) {
    for (PowerPath path : kAllPaths) EXPECT_EQ(parsePowerPath(toString(path)), path);
    EXPECT_EQ(toString(PowerPath::Direct), "direct");
    EXPECT_EQ(toString(PowerPath::Short), "short");
    EXPECT_EQ(toString(PowerPath::Long), "long");
    EXPECT_FALSE(parsePowerPath("shortest").has_value());
    EXPECT_FALSE(parsePowerPath("").has_value());
}

TEST(Slerp, EndpointsAreExact) {
    Random rnd;
    for (int n = 0; n < kSweep; ++n) {
        const Quat a = rnd.unitQuat(), b = rnd.unitQuat();
        // α = 0: the power is exactly [1, 0, 0, 0], and 1·a is exact.
        for (PowerPath path : kAllPaths) ASSERT_EQ(slerp(a, b, 0.0, path), a);
        // α = 1: b itself, bit for bit (−b where the path takes the antipode), though
        // (b a⁻¹)^1 a rounds: the inline short form, the pow-based paths, the dispatcher.
        const Quat bShort = dot(a, b) < 0 ? -b : b;
        const auto expectSame = [](const Quat& got, const Quat& want) {
            EXPECT_EQ(got.w, want.w);
            EXPECT_EQ(got.x, want.x);
            EXPECT_EQ(got.y, want.y);
            EXPECT_EQ(got.z, want.z);
        };
        expectSame(slerp(a, b, 1.0), bShort);
        expectSame(slerp(a, b, 1.0, PowerPath::Short), bShort);
        expectSame(slerpDirect(a, b, 1.0), b);
        expectSame(slerp(a, b, 1.0, PowerPath::Direct), b);
        expectSame(slerpLongWay(a, b, 1.0), -bShort);
        expectSame(slerp(a, b, 1.0, PowerPath::Long), -bShort);
        for (PowerPath path : kAllPaths) expectSame(slerp(a, b, 0.0, path), a);
        expectSame(slerpDirect(a, b, 0.0), a);
        expectSame(slerpLongWay(a, b, 0.0), a);
        if (HasFailure()) return;
    }
}

TEST(Slerp, EndsExactlyOnItsKeysWhereThePowerFormTakesItsSlowPath) {
    // b = ±a (no axis) and |v|² below 2^-1000 go through pow; a flip (a·b = 0) chooses by sign.
    const Quat a = normalize(Quat{0.3, -0.5, 0.7, 0.2});
    const Quat nearA{a.w, a.x, a.y, std::nextafter(a.z, 1.0)};
    const Quat flip{-a.x, a.w, -a.z, a.y};  // a·flip = 0
    for (const Quat& b : {a, -a, nearA, flip}) {
        for (PowerPath path : kAllPaths) {
            const Quat end = slerp(a, b, 1.0, path);
            const Quat want = path == PowerPath::Direct ? b
                              : path == PowerPath::Short ? (dot(a, b) < 0.0 ? -b : b)
                                                         : (dot(a, b) >= 0.0 ? -b : b);
            EXPECT_EQ(end.w, want.w) << toString(path);
            EXPECT_EQ(end.x, want.x) << toString(path);
            EXPECT_EQ(end.y, want.y) << toString(path);
            EXPECT_EQ(end.z, want.z) << toString(path);
        }
    }
}

TEST(Slerp, IsTheNotesPowerFormLiterally) {
    // slerp folds the last product into cos(αθ/2) a + sin(αθ/2)/|v| (b − w a); check it
    // against (b a⁻¹)^α a multiplied out, as the notes write it. Two different roundings of
    // the same chain.
    Random rnd;
    for (int n = 0; n < kSweep; ++n) {
        const Quat a = rnd.unitQuat(), b = rnd.unitQuat();
        const double alpha = rnd.uniform(-0.5, 1.5);
        ASSERT_LE(maxDiff(slerp(a, b, alpha), powShortWay(b * inverse(a), alpha) * a), kChain)
            << toString(a) << " " << toString(b) << " alpha " << alpha;
    }
}

TEST(Slerp, MatchesGlmSlerp) {
    // glm::slerp = (sin((1−α)Ω) a + sin(αΩ) b') / sin Ω, b' = ±b with a·b' ≥ 0: the same
    // curve, another formula. Both are chains of a dozen roundings; GLM's acos(a·b) loses
    // digits of Ω near Ω = 0, which its ratio of sines mostly cancels.
    Random rnd;
    double worst = 0.0;
    for (int n = 0; n < kSweep; ++n) {
        const Quat a = rnd.unitQuat(), b = rnd.unitQuat();
        const double alpha = rnd.uniform(0, 1);
        const double d =
            maxDiff(slerp(a, b, alpha), fromGlm(glm::slerp(toGlm(a), toGlm(b), alpha)));
        worst = std::fmax(worst, d);
        ASSERT_LE(d, kChain) << toString(a) << " " << toString(b) << " alpha " << alpha;
    }
    RecordProperty("worst", std::to_string(worst));
}

TEST(Slerp, HasConstantAngularSpeed) {
    Random rnd;
    constexpr int kSteps = 16;
    for (int n = 0; n < kSweep / kSteps; ++n) {
        const Quat a = rnd.unitQuat(), b = rnd.unitQuat();
        const double total = angleBetween(a, b);
        Quat previous = a;
        for (int i = 1; i <= kSteps; ++i) {
            const double alpha = double(i) / kSteps;
            const Quat q = slerp(a, b, alpha);
            // Each step covers Ω/N and the path so far covers αΩ. angleBetween's atan2 is
            // well conditioned, so this holds to a chain of roundings.
            ASSERT_NEAR(angleBetween(previous, q), total / kSteps, kChain);
            ASSERT_NEAR(angleBetween(a, q), alpha * total, kChain);
            ASSERT_NEAR(norm(q), 1.0, kFewUlps);
            previous = q;
        }
    }
}

TEST(Slerp, TakesShortWayWhenDotNegative) {
    Random rnd;
    for (int n = 0; n < kSweep; ++n) {
        Quat a = rnd.unitQuat(), b = rnd.unitQuat();
        if (dot(a, b) > 0) b = -b;
        const double alpha = rnd.uniform(0, 1);
        // The short way ignores b's sign and covers α of the (≤ π) angle between a and b.
        ASSERT_LE(maxDiff(slerp(a, b, alpha), slerp(a, -b, alpha)), kChain);
        ASSERT_NEAR(angleBetween(a, slerp(a, b, alpha)), alpha * angleBetween(a, b), kChain);
        // Direct honours the sign: the long way, 2π − Ω in all.
        ASSERT_LE(maxDiff(slerpDirect(a, b, alpha), slerpLongWay(a, b, alpha)), kChain);
    }
}

TEST(Slerp, LongWayCoversTheRestOfTheTurn) {
    // a = identity, b = 90° about z: the long way is 270° cw; at α = ⅓, 90° cw.
    const Quat b = fromAxisAngle({0, 0, 1}, kPi / 2);
    EXPECT_LE(
        maxDiff(slerpLongWay(Quat::identity(), b, 1.0 / 3.0), fromAxisAngle({0, 0, 1}, -kPi / 2)),
        kFewUlps);
    EXPECT_LE(maxDiff(slerp(Quat::identity(), b, 1.0 / 3.0), fromAxisAngle({0, 0, 1}, kPi / 6)),
              kFewUlps);
    Random rnd;
    for (int n = 0; n < kSweep; ++n) {
        const Quat a = rnd.unitQuat(), c = rnd.unitQuat();
        const Quat s = slerp(a, c, 0.5), l = slerpLongWay(a, c, 0.5);
        ASSERT_LE(std::abs(dot(s, l)), kChain);  // the two midpoints are a half turn apart
    }
}

TEST(Slerp, PathOverloadDispatches) {
    Random rnd;
    for (int n = 0; n < 1000; ++n) {
        const Quat a = rnd.unitQuat(), b = rnd.unitQuat();
        const double alpha = rnd.uniform(-1, 2);
        ASSERT_EQ(slerp(a, b, alpha, PowerPath::Short), slerp(a, b, alpha));
        ASSERT_EQ(slerp(a, b, alpha, PowerPath::Direct), slerpDirect(a, b, alpha));
        ASSERT_EQ(slerp(a, b, alpha, PowerPath::Long), slerpLongWay(a, b, alpha));
    }
}

TEST(Slerp, NearIdenticalInputsGiveNoNan) {
    Random rnd;
    for (double theta : {1e-9, 1e-12, 1e-16, 0.0}) {
        for (int n = 0; n < 100; ++n) {
            const Quat a = rnd.unitQuat();
            const Vec3 axis = rnd.unitVec();
            const Quat b = fromAxisAngle(axis, theta) * a;
            for (PowerPath path : {PowerPath::Direct, PowerPath::Short}) {
                const Quat q = slerp(a, b, 0.5, path);
                ASSERT_TRUE(isFinite(q));
                ASSERT_LE(maxDiff(q, fromAxisAngle(axis, 0.5 * theta) * a), kChain);
            }
        }
    }
}

TEST(Slerp, NegativeDotRegressionCases) {
    Random rnd;
    for (int n = 0; n < 1000; ++n) {
        const Quat a = rnd.unitQuat();
        // b = −a: the same rotation. Short: stay at a (a sign test on a·b that picks the long
        // way would spin a full turn here).
        for (double alpha : {0.25, 0.5, 0.75}) ASSERT_LE(maxDiff(slerp(a, -a, alpha), a), kChain);
        // b = −(small rotation of a): short is a tiny move, direct a near full turn.
        const Vec3 axis = rnd.unitVec();
        const Quat b = -(fromAxisAngle(axis, 1e-6) * a);
        ASSERT_LT(dot(a, b), 0.0);
        ASSERT_LE(maxDiff(slerp(a, b, 0.5), fromAxisAngle(axis, 0.5e-6) * a), kChain);
        ASSERT_NEAR(angleBetween(a, slerpDirect(a, b, 0.5)), kPi - 0.5e-6, 1e-9);
        // Dot just below zero (θ just over π): short goes the other way round.
        const Quat c = fromAxisAngle(axis, kPi + 1e-9) * a;
        const Quat m = slerp(a, c, 0.5);
        ASSERT_LE(maxDiffUpToSign(m, fromAxisAngle(axis, -0.5 * (kPi - 1e-9)) * a), kChain);
    }
}

TEST(Nlerp, EndpointsAndMidpointAgreeWithSlerp) {
    Random rnd;
    for (int n = 0; n < kSweep; ++n) {
        const Quat a = rnd.unitQuat(), b = rnd.unitQuat();
        const Quat bShort = dot(a, b) < 0 ? -b : b;
        ASSERT_LE(maxDiff(nlerp(a, b, 0.0), a), kFewUlps);
        ASSERT_LE(maxDiff(nlerp(a, b, 1.0), bShort), kFewUlps);
        // By symmetry the normalized chord midpoint is the arc midpoint.
        ASSERT_LE(maxDiff(nlerp(a, b, 0.5), slerp(a, b, 0.5)), kChain);
        ASSERT_NEAR(norm(nlerp(a, b, 0.3)), 1.0, kFewUlps);
        ASSERT_LE(maxDiff(nlerp(a, b, 0.5, PowerPath::Long), slerpLongWay(a, b, 0.5)), 1e-7)
            << "long nlerp midpoint";  // near a·b' ≈ −1 the chord is short: √ε conditioning
        ASSERT_LE(maxDiff(nlerp(a, b, 0.5, PowerPath::Direct), slerpDirect(a, b, 0.5)), 1e-7);
    }
}

TEST(Nlerp, IsNotConstantSpeed) {
    // 160° apart: at α = ¼, nlerp has covered less than ¼ of the angle... no, more: the chord
    // projects to the arc fastest near the ends. Either way it is off αΩ by a visible amount.
    const Quat a = Quat::identity(), b = fromAxisAngle({0, 1, 0}, 160.0 * kPi / 180.0);
    const double quarter = angleBetween(a, nlerp(a, b, 0.25));
    EXPECT_GT(std::abs(quarter - 0.25 * angleBetween(a, b)), 0.05);
    EXPECT_NEAR(angleBetween(a, slerp(a, b, 0.25)), 0.25 * angleBetween(a, b), kFewUlps);
}

TEST(Nlerp, ThrowsWhenTheBlendIsZero) {
    // The long way from a to a blends a with −a: the zero quaternion at α = ½.
    const Quat a = normalize(Quat{1, 2, 3, 4});
    EXPECT_THROW(nlerp(a, a, 0.5, PowerPath::Long), MathError);
    EXPECT_NO_THROW(nlerp(a, -a, 0.5, PowerPath::Short));
}

// ---- log and exp (the pieces of squad) ------------------------------------------------------

TEST(QuatLog, IsHalfTheAngleAlongTheAxisAsGlmLogSays) {
    Random rnd;
    for (int n = 0; n < 1000; ++n) {
        const Quat q = rnd.unitQuat();  // either sign: log takes Q as given
        const glm::dquat expected = glm::log(toGlm(q));
        const Quat l = quatLog(q);
        EXPECT_EQ(l.w, 0.0);
        EXPECT_LT(maxDiff(l, {0.0, expected.x, expected.y, expected.z}), kChain);
    }
}

TEST(QuatLog, ExpUndoesLogAndPowIsExpOfAlphaLog) {
    Random rnd;
    for (int n = 0; n < 1000; ++n) {
        const Quat q = rnd.unitQuat();
        EXPECT_LT(maxDiff(quatExp(quatLog(q)), q), kChain);
        const double alpha = rnd.uniform(-2, 2);
        EXPECT_LT(maxDiff(quatExp(alpha * quatLog(q)), pow(q, alpha)), kChain);
    }
}

TEST(QuatLog, NearAndAtTheIdentityHasNoNaN) {
    EXPECT_EQ(quatLog(Quat::identity()), (Quat{0, 0, 0, 0}));
    EXPECT_EQ(quatExp(Quat{0, 0, 0, 0}), Quat::identity());
    const Quat tiny = fromAxisAngle({0, 1, 0}, 1e-300);
    EXPECT_NEAR(quatLog(tiny).y, 0.5e-300, 1e-315);
    EXPECT_NEAR(quatExp(Quat::pure({0, 0.5e-300, 0})).y, 0.5e-300, 1e-315);
    // −1: a full turn about an axis nobody chose; x, as pow turns it.
    EXPECT_EQ(quatLog(Quat{-1, 0, 0, 0}), (Quat{0, kPi, 0, 0}));
    EXPECT_LT(maxDiff(quatExp(0.3 * quatLog(Quat{-1, 0, 0, 0})), pow(Quat{-1, 0, 0, 0}, 0.3)), kFewUlps);
}

TEST(QuatExp, ScalesByEToTheScalarPart) {
    const Quat e = quatExp({1.0, 0.0, 0.0, kPi / 2});
    EXPECT_LT(maxDiff(e, {0.0, 0.0, 0.0, std::exp(1.0)}), 1e-15);
}

}  // namespace
}  // namespace rotlab
