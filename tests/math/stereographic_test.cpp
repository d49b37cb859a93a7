// The stereographic projection of S³ from −1 (math/stereographic.h): known quaternions land
// where p = v/(1 + w) says, the antipode is the inversion p → −p/|p|², the hemisphere w ≥ 0
// fills the unit ball, and the projected slerp arcs are points of the slerp formula.
#include "math/stereographic.h"

#include "test_support.h"

#include <cmath>
#include <glm/geometric.hpp>
#include <numbers>

namespace rotlab {
namespace {

using namespace rotlab::testing;

TEST(Stereographic, KnownQuaternions) {
    // The identity at the centre; a half turn about x (w = 0) on the unit sphere at x̂.
    EXPECT_EQ(*stereographic(Quat::identity()), Vec3(0.0));
    EXPECT_EQ(*stereographic(Quat{0, 1, 0, 0}), Vec3(1, 0, 0));
    // A quarter turn about z: [cos 45°, 0, 0, sin 45°] → (0, 0, sin45/(1 + cos45)) = tan(22.5°) ẑ.
    const auto quarter = stereographic(fromAxisAngle({0, 0, 1}, kPi / 2));
    ASSERT_TRUE(quarter.has_value());
    EXPECT_NEAR(quarter->z, std::tan(kPi / 8), kFewUlps);
    EXPECT_EQ(quarter->x, 0.0);
    // In general θ about â goes to tan(θ/4) â: the angle, read off the radius.
    EXPECT_NEAR(glm::length(*stereographic(fromAxisAngle({1, 2, 2}, 2.0))), std::tan(0.5), kFewUlps);
    // The full turn −1 is the point at infinity.
    EXPECT_FALSE(stereographic(Quat{-1, 0, 0, 0}).has_value());
}

TEST(Stereographic, AntipodesMapToInversions) {
    Random rnd;
    for (int n = 0; n < kSweep; ++n) {
        const Quat q = rnd.unitQuat();
        const auto p = stereographic(q), m = stereographic(-q);
        if (!p || !m || glm::length(*p) < 1e-3 || glm::length(*m) < 1e-3) continue;
        const Vec3 inverted = antipodeImage(*p);
        ASSERT_LE(glm::length(inverted - *m), 1e-12 * std::max(1.0, glm::dot(*m, *m)));
        // One inside the ball, the other outside (or both on the sphere w = 0).
        ASSERT_NEAR(glm::length(*p) * glm::length(*m), 1.0, 1e-12);
    }
}

TEST(Stereographic, HemisphereWNonNegativeFillsTheUnitBall) {
    Random rnd;
    for (int n = 0; n < kSweep; ++n) {
        const Quat q = rnd.unitQuat();
        const auto p = stereographic(q);
        if (!p) continue;
        ASSERT_EQ(q.w >= 0.0, glm::length(*p) <= 1.0 + 1e-15) << toString(q);
    }
}

TEST(Stereographic, InverseUndoesTheProjection) {
    Random rnd;
    for (int n = 0; n < kSweep; ++n) {
        const Quat q = rnd.unitQuat();
        const auto p = stereographic(q);
        if (!p || glm::length(*p) > 100.0) continue;
        ASSERT_LE(maxDiff(inverseStereographic(*p), q), 1e-12);
        ASSERT_NEAR(norm(inverseStereographic(*p)), 1.0, kFewUlps);
    }
}

TEST(Stereographic, ArcPointsSatisfyTheSlerpFormula) {
    // Each drawn point, lifted back, is (sin((1−t)Ω) a + sin(tΩ) b') / sin Ω with cos Ω = a·b'
    // and b' = ±b as the path says: the textbook formula, not the power form that made it.
    Random rnd;
    for (int n = 0; n < 200; ++n) {
        const Quat a = rnd.unitQuat(), b = rnd.unitQuat();
        for (const PowerPath path : {PowerPath::Short, PowerPath::Long}) {
            const double sign = (dot(a, b) >= 0.0) == (path == PowerPath::Short) ? 1.0 : -1.0;
            const Quat bp = sign * b;
            const double omega = std::acos(std::clamp(dot(a, bp), -1.0, 1.0));
            if (std::sin(omega) < 1e-3) continue;
            const auto arc = projectedSlerpArc(a, b, path, 33);
            ASSERT_EQ(arc.size(), 33u);
            for (std::size_t i = 0; i < arc.size(); ++i) {
                if (!arc[i] || glm::length(*arc[i]) > 100.0) continue;
                const double t = static_cast<double>(i) / 32;
                const Quat expected = (1.0 / std::sin(omega)) *
                                      (std::sin((1 - t) * omega) * a + std::sin(t * omega) * bp);
                ASSERT_LE(maxDiff(inverseStereographic(*arc[i]), expected), 1e-10)
                    << "t = " << t << " path " << toString(path);
            }
        }
    }
}

TEST(Stereographic, LongArcOfANearHalfTurnLeavesTheBall) {
    // A = 1, B = 179° about y: the short arc stays inside the ball, the long one ends at −B
    // outside it — the double cover, seen.
    const Quat a = Quat::identity(), b = fromAxisAngle({0, 1, 0}, 179.0 * kPi / 180.0);
    double shortMax = 0.0, longMax = 0.0;
    for (const auto& p : projectedSlerpArc(a, b, PowerPath::Short, 65)) shortMax = std::max(shortMax, glm::length(*p));
    for (const auto& p : projectedSlerpArc(a, b, PowerPath::Long, 65)) longMax = std::max(longMax, glm::length(*p));
    EXPECT_LT(shortMax, 1.0);
    EXPECT_GT(longMax, 1.0);
}

TEST(Stereographic, AlignSignsMakesAPathContinuous) {
    std::vector<Quat> path{Quat::identity(), -fromAxisAngle({0, 0, 1}, 0.1), fromAxisAngle({0, 0, 1}, 0.2)};
    alignSigns(path);
    EXPECT_GT(path[1].w, 0.0);
    EXPECT_GT(path[2].w, 0.0);
}

}  // namespace
}  // namespace rotlab
