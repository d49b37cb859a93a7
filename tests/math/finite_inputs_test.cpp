// Every finite input gives a finite, unit answer (or a reason). Huge,
// tiny, subnormal and negative-zero inputs for every place a vector is normalized, for the
// power with a huge exponent, and for the arcball lift of a pixel far outside the circle.
#include "math/arcball.h"
#include "math/power.h"
#include "math/quat.h"
#include "test_support.h"

#include <gtest/gtest.h>

#include <cfloat>
#include <limits>
#include <numbers>

namespace rotlab {
namespace {

using namespace rotlab::testing;

// The bound on every quaternion rotlab prints: unit to 4e-16.
constexpr double kUnit = 4e-16;
constexpr double kSubnormal = std::numeric_limits<double>::denorm_min();

// Lengths from the largest double to the smallest subnormal.
const double kScales[] = {DBL_MAX, 1e300, 1e200, 1e154, 1e20, 1.0, 1e-20, 1e-154, 1e-160,
                          1e-300, DBL_MIN, 1e-310, 1e-320, kSubnormal};

TEST(VectorLength, IsExactAtEveryScale) {
    for (double s : kScales) {
        if (s > 1e300) continue;  // 5·DBL_MAX does not exist
        SCOPED_TRACE(s);
        const double scale = s < 1e-300 ? kSubnormal * 1e10 : s;  // 3, 4 of it are exact
        EXPECT_DOUBLE_EQ(vectorLength(Vec3{3 * scale, 4 * scale, 0.0}), 5 * scale);
    }
    EXPECT_EQ(vectorLength(Vec3{3 * kSubnormal, -4 * kSubnormal, -0.0}), 5 * kSubnormal);
    EXPECT_EQ(vectorLength(Vec3{DBL_MAX, 0.0, 0.0}), DBL_MAX);
    EXPECT_EQ(vectorLength(Vec3{-0.0, 0.0, -0.0}), 0.0);
}

TEST(UnitVector, AnyFiniteNonZeroVectorBecomesUnit) {
    for (double s : kScales) {
        for (const Vec3& d : {Vec3{1, 0, 0}, Vec3{0.6, -0.8, 0}, Vec3{1, 1, 1}, Vec3{-0.0, 0.6, -0.8}}) {
            SCOPED_TRACE(s);
            const Vec3 v = unitVector(s * d);
            const double n = std::sqrt(v.x * v.x + v.y * v.y + v.z * v.z);
            EXPECT_NEAR(n, 1.0, kUnit);
            if (s >= 1e-300) {
                EXPECT_LE(maxDiff(v, unitVector(d)), 4 * kEps);  // the same direction
            }
        }
    }
    EXPECT_THROW(unitVector(Vec3{0.0, -0.0, 0.0}), MathError);
    EXPECT_THROW(unitVector(Vec3{1.0, INFINITY, 0.0}), MathError);
    EXPECT_THROW(unitVector(Vec3{NAN, 1.0, 0.0}), MathError);
}

// An axis of length 1e200 or 1e-160 (calc from-axis-angle 1e200,0,0,90): squaring its
// components overflows or underflows, so the length is taken scale-safely.
TEST(FromAxisAngle, AnyFiniteAxisLengthGivesTheSameUnitQuaternion) {
    const double angle = std::numbers::pi / 2;
    const Quat expected = fromAxisAngle({1, 0, 0}, angle);
    for (double s : kScales) {
        SCOPED_TRACE(s);
        const Quat q = fromAxisAngle({s, 0.0, -0.0}, angle);
        EXPECT_NEAR(norm(q), 1.0, kUnit);
        EXPECT_EQ(q.w, expected.w);
        EXPECT_EQ(q.x, expected.x);
        const Quat r = fromAxisAngle({s, s, s}, angle);
        EXPECT_NEAR(norm(r), 1.0, kUnit);
        EXPECT_LE(maxDiff(r, fromAxisAngle({1, 1, 1}, angle)), 2 * kEps);
    }
    EXPECT_THROW(fromAxisAngle({0.0, -0.0, 0.0}, 1.0), MathError);
}

TEST(FromTwoVectors, AnyFiniteLengthsGiveTheSameUnitQuaternion) {
    const Quat expected = fromTwoVectors({1, 0, 0}, {0, 1, 0});
    for (double s : kScales) {
        for (double t : {DBL_MAX, 1.0, kSubnormal}) {
            const Quat q = fromTwoVectors({s, 0, 0}, {0, t, 0});
            EXPECT_NEAR(norm(q), 1.0, kUnit);
            EXPECT_LE(maxDiff(q, expected), 2 * kEps) << s << " " << t;
        }
        // Opposite: a half turn about an axis perpendicular to u, still unit.
        EXPECT_NEAR(norm(fromTwoVectors({s, s, 0}, {-1, -1, 0})), 1.0, kUnit) << s;
    }
}

// calc pow 0.6,0.8,0,0 1e16 printed [0.545, -1.29, 0, 0]; 1e20 gave components near 1000.
TEST(Pow, AHugeExponentStaysUnit) {
    const Quat q{0.6, 0.8, 0.0, 0.0};
    for (double alpha : {1e16, -1e16, 1e20, 0x1p53 + 2, 1e100, -1e200, 0x1p899, 0x1p900, 0x1p996,
                         1e300, -1e307, 1e308}) {
        for (PowerPath path : {PowerPath::Direct, PowerPath::Short, PowerPath::Long}) {
            SCOPED_TRACE(alpha);
            const Quat p = pow(q, alpha, path);
            ASSERT_TRUE(isFinite(p));
            EXPECT_NEAR(norm(p), 1.0, kUnit) << toString(p);
            const Quat s = slerp(Quat::identity(), q, alpha, path);
            EXPECT_NEAR(norm(s), 1.0, kUnit) << toString(s);
        }
    }
}

// The inline short-way slerp with keys a hair apart and a large α: its u = b − w a carries
// ~ε of rounding that sin(αθ/2)/|v| would blow up; large α goes through pow instead.
TEST(Slerp, LargeAlphaBetweenNearlyEqualKeysStaysUnit) {
    const Quat a = fromAxisAngle({1, 2, 3}, 0.3);
    const Quat b = normalize(fromAxisAngle({1, 2, 3}, 0.3 + 1e-9) * fromAxisAngle({0, 0, 1}, 1e-10));
    for (double alpha : {3.0, 1e6, 1e12, 1e18, -1e30}) {
        EXPECT_NEAR(norm(slerp(a, b, alpha)), 1.0, kUnit) << alpha;
    }
}

// α·θ/2 is reduced exactly: for an α of 11 significant bits the product α·h of the two doubles
// is exact in x87 long double (64-bit significand), and glibc reduces cosl/sinl arguments
// exactly, so it is an independent oracle for huge α.
TEST(Pow, AHugeExponentTurnsByTheExactProductOfAlphaAndTheHalfAngle) {
    const Quat q{0.6, 0.8, 0.0, 0.0};
    const double h = std::atan2(0.8, 0.6);
    for (double alpha : {1025 * 0x1p50, -2047 * 0x1p70, 1537 * 0x1p200, 1999 * 0x1p600}) {
        const long double angle = static_cast<long double>(alpha) * static_cast<long double>(h);
        const Quat p = pow(q, alpha);
        EXPECT_NEAR(p.w, static_cast<double>(cosl(angle)), 4 * kEps) << alpha;
        EXPECT_NEAR(p.x, static_cast<double>(sinl(angle)), 4 * kEps) << alpha;
    }
}

TEST(Pow, AnExponentBeyondAnyAngleIsRefusedWithAReason) {
    // θ/2 = atan2(1, 0) = π/2: α·π/2 overflows the double range for α > 1.14e308.
    const Quat flip{0.0, 1.0, 0.0, 0.0};
    try {
        (void)pow(flip, DBL_MAX);
        FAIL() << "expected a MathError";
    } catch (const MathError& e) {
        EXPECT_NE(std::string(e.what()).find("alpha is too large"), std::string::npos) << e.what();
    }
    EXPECT_NEAR(norm(pow(flip, 1e308)), 1.0, kUnit);  // 1e308·π/2 is still a double
}

// calc arcball ... --to 1e300,1e300 failed with "zero quaternion".
TEST(Lift, AnyFinitePixelOutsideTheCircleLiftsToTheRim) {
    const ScreenCircle circle{{100, 100}, 100};
    const double h = std::sqrt(0.5);
    struct Case {
        Vec2 pixel;
        Vec3 rim;
    };
    for (const Case& c : {Case{{1e300, 1e300}, {h, -h, 0}}, Case{{-1e300, 100}, {-1, 0, 0}},
                          Case{{DBL_MAX, -DBL_MAX}, {h, h, 0}}, Case{{-DBL_MAX, DBL_MAX}, {-h, -h, 0}},
                          Case{{100, 1e200}, {0, -1, 0}}}) {
        const Vec3 v = lift(circle, c.pixel);
        EXPECT_LE(maxDiff(v, c.rim), 2 * kEps) << c.pixel.x << ", " << c.pixel.y;
        const Quat q = arcballRotation(lift(circle, {100, 100}), v, ArcballMode::Object);
        EXPECT_NEAR(norm(q), 1.0, kUnit);
    }
    // A centre as far out as the pixel: the offset itself would overflow.
    const ScreenCircle far{{-DBL_MAX, 0}, 1.0};
    EXPECT_LE(maxDiff(lift(far, {DBL_MAX, 0}), Vec3{1, 0, 0}), 0.0);
    // A tiny radius: every pixel but the centre is outside.
    const ScreenCircle tiny{{0, 0}, 1e-300};
    EXPECT_LE(maxDiff(lift(tiny, {1, -1}), Vec3{h, h, 0}), 2 * kEps);
    EXPECT_THROW(lift(circle, {NAN, 0}), MathError);
    EXPECT_THROW(lift(ScreenCircle{{0, 0}, INFINITY}, {0, 0}), MathError);
}

}  // namespace
}  // namespace rotlab
