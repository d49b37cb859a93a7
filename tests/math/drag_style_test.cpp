// The drag styles and Shoemake's axis constraints (math/arcball.h): the arcball is path
// independent over any pointer path, the trackball leaves the enclosed area as a turn about
// the start point, a constrained drag turns about its axis by twice the angle between the
// projections, and the degenerate cases (a point on the axis, opposite points) stay finite.
#include "math/arcball.h"

#include "test_support.h"

#include <cmath>
#include <glm/geometric.hpp>
#include <numbers>
#include <vector>

namespace rotlab {
namespace {

using namespace rotlab::testing;

// A closed pixel loop: n + 1 points on the circle of `radius` px about `center`, starting and
// ending at angle `start` (exactly the same pixel), counter-clockwise on the screen (y up).
std::vector<Vec2> pixelLoop(const Vec2& center, double radius, int n, double start = 0.0) {
    std::vector<Vec2> loop;
    for (int i = 0; i <= n; ++i) {
        const double t = start + 2.0 * kPi * (i % n) / n;
        loop.push_back(center + radius * Vec2{std::cos(t), -std::sin(t)});  // pixels: y down
    }
    return loop;
}

// The enclosed area of a lifted pixel loop, the other way: a fan of triangles from the lifted
// loop centre (not from v0 as ArcballDrag does), each by l'Huilier's theorem from its sides.
double fanAreaFromCentre(const ScreenCircle& circle, const Vec2& center, const std::vector<Vec2>& loop) {
    const Vec3 c = lift(circle, center);
    double area = 0.0;
    for (std::size_t i = 0; i + 1 < loop.size(); ++i) {
        const Vec3 a = lift(circle, loop[i]), b = lift(circle, loop[i + 1]);
        const double sa = std::acos(std::clamp(glm::dot(b, c), -1.0, 1.0));
        const double sb = std::acos(std::clamp(glm::dot(a, c), -1.0, 1.0));
        const double sc = std::acos(std::clamp(glm::dot(a, b), -1.0, 1.0));
        const double s = 0.5 * (sa + sb + sc);
        const double t = std::tan(s / 2) * std::tan((s - sa) / 2) * std::tan((s - sb) / 2) *
                         std::tan((s - sc) / 2);
        const double e = 4.0 * std::atan(std::sqrt(std::max(t, 0.0)));
        area += glm::dot(c, glm::cross(a, b)) >= 0.0 ? e : -e;
    }
    return area;
}

TEST(DragStyle, ArcballOverAnyPathEqualsOneArcballFromFirstToLastPoint) {
    const ScreenCircle circle{{400, 300}, 250};
    Random rnd;
    for (ArcballMode mode : {ArcballMode::Object, ArcballMode::Eye}) {
        for (int n = 0; n < 500; ++n) {
            std::vector<Vec2> path;
            const int stops = 2 + n % 40;
            for (int i = 0; i < stops; ++i) path.push_back({rnd.uniform(0, 800), rnd.uniform(0, 600)});
            const DragPathResult r =
                composeDragPath(circle, path, mode, DragStyle::Arcball, AxisConstraint::free());
            const Quat one = arcballRotation(lift(circle, path.front()), lift(circle, path.back()), mode);
            ASSERT_EQ(r.rotation, one);  // only the end points count: the very same numbers
        }
    }
}

TEST(DragStyle, ArcballClosedLoopLeavesExactlyNoTurn) {
    const ScreenCircle circle{{400, 300}, 250};
    const DragPathResult r = composeDragPath(circle, pixelLoop({450, 280}, 120, 300), ArcballMode::Object,
                                             DragStyle::Arcball, AxisConstraint::free());
    EXPECT_TRUE(r.closed);
    EXPECT_EQ(r.rotation, Quat::identity());
    EXPECT_EQ(r.residualAngle, 0.0);
    EXPECT_EQ(r.angle, 0.0);
}

TEST(DragStyle, TrackballClosedLoopTurnsAboutStartByTheCapArea) {
    // A pixel circle of radius r about the screen circle's centre lifts to the small circle at
    // polar angle ρ = asin(r/R) about the eye's z: its cap has area 2π(1 − cos ρ). The lifted
    // n-gon falls short of the cap by less than the flat bound 2 sin²ρ (π − (n/2) sin(2π/n)).
    const ScreenCircle circle{{400, 300}, 250};
    for (double r : {25.0, 100.0, 200.0}) {
        constexpr int n = 2048;
        const std::vector<Vec2> loop = pixelLoop(circle.center, r, n, 0.3);
        const DragPathResult res = composeDragPath(circle, loop, ArcballMode::Object,
                                                   DragStyle::Trackball, AxisConstraint::free());
        ASSERT_TRUE(res.closed);
        const double rho = std::asin(r / circle.radius);
        const double cap = 2.0 * kPi * (1.0 - std::cos(rho));
        const double shortfall = 2.0 * std::sin(rho) * std::sin(rho) * (kPi - 0.5 * n * std::sin(2.0 * kPi / n));
        // Counter-clockwise on the screen (seen from outside the sphere): +area about v0.
        EXPECT_NEAR(res.residualAngle, cap, shortfall) << "r = " << r;
        EXPECT_LT(res.residualAngle, cap);
        // The rotation's axis is the start point itself (it maps v0 to v0).
        EXPECT_LE(maxDiff(rotate(res.rotation, res.v0), res.v0), n * kFewUlps);
        EXPECT_NEAR(std::abs(res.residualAngle), res.angle, n * kFewUlps);
    }
}

TEST(DragStyle, TrackballClosedLoopTurnsByTheEnclosedPolygonArea) {
    // Off-centre loops (not small circles on the sphere): the turn about v0 is the lifted
    // polygon's area, computed independently (l'Huilier, a fan from the loop's centre).
    const ScreenCircle circle{{400, 300}, 250};
    for (const Vec2 centre : {Vec2{450, 260}, Vec2{330, 350}, Vec2{400, 170}}) {
        for (double r : {20.0, 60.0}) {
            const std::vector<Vec2> loop = pixelLoop(centre, r, 400, 1.0);
            for (ArcballMode mode : {ArcballMode::Object, ArcballMode::Eye}) {
                const DragPathResult res =
                    composeDragPath(circle, loop, mode, DragStyle::Trackball, AxisConstraint::free());
                const double area = fanAreaFromCentre(circle, centre, loop);
                ASSERT_GT(area, 0.0);
                // The eye's order is swapped: the conjugate, the opposite turn.
                const double expected = mode == ArcballMode::Object ? area : -area;
                EXPECT_NEAR(res.residualAngle, expected, 1e-9);
                EXPECT_NEAR(res.enclosedArea, area, 1e-9);
            }
        }
    }
    // The same loop clockwise: the opposite turn.
    std::vector<Vec2> loop = pixelLoop({450, 260}, 60, 400);
    const DragPathResult ccw = composeDragPath(circle, loop, ArcballMode::Object, DragStyle::Trackball,
                                               AxisConstraint::free());
    std::reverse(loop.begin(), loop.end());
    const DragPathResult cw = composeDragPath(circle, loop, ArcballMode::Object, DragStyle::Trackball,
                                              AxisConstraint::free());
    EXPECT_NEAR(cw.residualAngle, -ccw.residualAngle, 1e-12);
}

TEST(DragStyle, TrackballEyeModeIsTheObjectModesConjugate) {
    const ScreenCircle circle{{400, 300}, 250};
    Random rnd;
    std::vector<Vec2> path;
    for (int i = 0; i < 50; ++i) path.push_back({rnd.uniform(150, 650), rnd.uniform(50, 550)});
    const auto object = composeDragPath(circle, path, ArcballMode::Object, DragStyle::Trackball, {});
    const auto eye = composeDragPath(circle, path, ArcballMode::Eye, DragStyle::Trackball, {});
    EXPECT_EQ(eye.rotation, conjugate(object.rotation));
}

TEST(DragStyle, TrackballStepCarriesAToBAboutTheirCross) {
    Random rnd;
    for (int n = 0; n < kSweep; ++n) {
        const Vec3 a = rnd.unitVec(), b = rnd.unitVec();
        const Quat q = trackballRotation(a, b);
        ASSERT_NEAR(norm(q), 1.0, kFewUlps);
        ASSERT_LE(maxDiff(rotate(q, a), b), 1e-12);  // φ = angle(a, b): θ = φ, not 2φ
        ASSERT_NEAR(2 * std::atan2(glm::length(q.vec()), q.w),
                    std::acos(std::clamp(glm::dot(a, b), -1.0, 1.0)), 1e-7);
    }
    // Opposite points: a half turn about a perpendicular, not NaN.
    for (const Vec3 a : {Vec3{1, 0, 0}, Vec3{0, 0, 1}, glm::normalize(Vec3{1, 2, 3})}) {
        const Quat q = trackballRotation(a, -a);
        ASSERT_TRUE(isFinite(q));
        EXPECT_NEAR(q.w, 0.0, 1e-15);
        EXPECT_NEAR(glm::dot(q.vec(), a), 0.0, 1e-15);
        EXPECT_LE(maxDiff(rotate(q, a), -a), kFewUlps);
    }
    EXPECT_EQ(trackballRotation(Vec3{0, 0, 1}, Vec3{0, 0, 1}), Quat::identity());
}

TEST(DragStyle, TrackballKeepsUnitNormOverALongDrag) {
    const ScreenCircle circle{{400, 300}, 250};
    Random rnd;
    ArcballDrag drag(circle, ArcballMode::Object, DragStyle::Trackball);
    Vec2 p{400, 300};
    drag.begin(p);
    for (int i = 0; i < 100000; ++i) {
        p = glm::clamp(p + Vec2{rnd.uniform(-3, 3), rnd.uniform(-3, 3)}, Vec2{100, 0}, Vec2{700, 600});
        drag.drag(p);
    }
    EXPECT_NEAR(norm(drag.rotation()), 1.0, kFewUlps);
}

TEST(AxisConstraint, TurnsAboutTheAxisByTwiceTheAngleBetweenTheProjections) {
    const ScreenCircle circle{{400, 300}, 250};
    Random rnd;
    for (int n = 0; n < 2000; ++n) {
        const Vec3 axis = rnd.unitVec();
        const Vec2 from{rnd.uniform(100, 700), rnd.uniform(50, 550)};
        const Vec2 to{rnd.uniform(100, 700), rnd.uniform(50, 550)};
        const Vec2 via{rnd.uniform(100, 700), rnd.uniform(50, 550)};
        const DragPathResult r = composeDragPath(circle, std::vector<Vec2>{from, via, to}, ArcballMode::Object,
                                                 DragStyle::Arcball, AxisConstraint::fixed(axis));
        // The projections, computed here from the definition.
        auto project = [&](const Vec3& v) { return glm::normalize(v - glm::dot(v, axis) * axis); };
        const Vec3 p0 = project(lift(circle, from)), p1 = project(lift(circle, to));
        const double between = std::atan2(glm::dot(glm::cross(p0, p1), axis), glm::dot(p0, p1));
        ASSERT_TRUE(r.axis.has_value());
        // The axis of Q is ±axis: its vector part has no component across it.
        ASSERT_LE(glm::length(glm::cross(r.rotation.vec(), axis)), 1e-12);
        // θ = 2 × the signed angle, as a rotation: compare the quaternions, up to sign.
        ASSERT_LE(maxDiffUpToSign(r.rotation, fromAxisAngle(axis, 2.0 * between)), 1e-12);
        ASSERT_NEAR(r.angle, 2.0 * std::abs(between), 1e-9);
    }
}

TEST(AxisConstraint, TrackballTurnsAboutTheAxisByTheWindingOfTheProjections) {
    // Constrained, every trackball step is about the same axis: the steps add up to the
    // angle between the projections (θ = φ, once round: no 2), here along a short path.
    const ScreenCircle circle{{400, 300}, 250};
    const Vec3 axis{0, 1, 0};
    std::vector<Vec2> path;
    for (int i = 0; i <= 40; ++i) path.push_back({300.0 + 5.0 * i, 320.0 - 2.0 * i});
    const DragPathResult r =
        composeDragPath(circle, path, ArcballMode::Object, DragStyle::Trackball, AxisConstraint::fixed(axis));
    const Vec3 v0 = lift(circle, path.front()), v1 = lift(circle, path.back());
    const Vec3 p0 = glm::normalize(Vec3{v0.x, 0, v0.z}), p1 = glm::normalize(Vec3{v1.x, 0, v1.z});
    const double between = std::atan2(glm::dot(glm::cross(p0, p1), axis), glm::dot(p0, p1));
    EXPECT_GT(between, 0.3);
    EXPECT_LE(maxDiffUpToSign(r.rotation, fromAxisAngle(axis, between)), 1e-12);
}

TEST(AxisConstraint, ShiftPicksTheEyeAxisNearestTheInitialMotion) {
    const ScreenCircle circle{{400, 300}, 250};
    const AxisConstraint eyeAxes = AxisConstraint::nearestOf(Mat3(1.0));
    // Sideways from near the centre asks for a turn about y; up asks for a turn about −x...
    struct Case { Vec2 from, to; Vec3 axis; };
    for (const Case& c : {Case{{400, 300}, {430, 303}, {0, 1, 0}}, Case{{400, 300}, {402, 260}, {-1, 0, 0}},
                          // ...and a tangential move near the rim, a turn about z.
                          Case{{600, 300}, {598, 270}, {0, 0, 1}}}) {
        ArcballDrag drag(circle, ArcballMode::Object, DragStyle::Arcball, eyeAxes);
        drag.begin(c.from);
        drag.drag(c.from + 0.4 * (c.to - c.from) * (2.0 / glm::length(c.to - c.from)));  // < 3 px
        EXPECT_FALSE(drag.axis().has_value());
        EXPECT_EQ(drag.rotation(), Quat::identity());
        drag.drag(c.to);
        ASSERT_TRUE(drag.axis().has_value());
        EXPECT_EQ(*drag.axis(), c.axis);
        EXPECT_LE(glm::length(glm::cross(drag.rotation().vec(), c.axis)), 1e-15);
    }
    // The object's own axes (Ctrl): the candidates are the frame's columns.
    const Quat turned = fromAxisAngle({0, 0, 1}, kPi / 6);
    const AxisConstraint objectAxes = AxisConstraint::nearestOf(toMat3(turned));
    ArcballDrag drag(circle, ArcballMode::Object, DragStyle::Arcball, objectAxes);
    drag.begin({400, 300});
    drag.drag({440, 300});  // about eye y: nearest is the object's y, 30° off
    ASSERT_TRUE(drag.axis().has_value());
    EXPECT_LE(maxDiff(*drag.axis(), rotate(turned, {0, 1, 0})), kFewUlps);
}

TEST(AxisConstraint, PointOnTheAxisStaysFinite) {
    // Constrained to the eye's z, a press at the circle's centre lifts onto the axis itself:
    // its projection has no direction. Then the pointer crosses the centre again mid-drag.
    const ScreenCircle circle{{400, 300}, 250};
    for (DragStyle style : {DragStyle::Arcball, DragStyle::Trackball}) {
        ArcballDrag drag(circle, ArcballMode::Object, style, AxisConstraint::fixed({0, 0, 1}));
        drag.begin({400, 300});
        EXPECT_TRUE(isFinite(drag.rotation()));
        for (const Vec2 p : {Vec2{500, 300}, Vec2{400, 300}, Vec2{400, 400}, Vec2{300, 300}}) {
            drag.drag(p);
            ASSERT_TRUE(isFinite(drag.rotation()));
            ASSERT_NEAR(norm(drag.rotation()), 1.0, kFewUlps);
            ASSERT_LE(glm::length(glm::cross(drag.rotation().vec(), Vec3{0, 0, 1})), 1e-15);
        }
    }
    EXPECT_EQ(projectOntoPlane({0, 0, 1}, {0, 0, 1}, {1, 0, 0}), Vec3(1, 0, 0));
    EXPECT_THROW(AxisConstraint::fixed({0, 0, 0}), MathError);
}

TEST(SphericalArea, KnownTriangles) {
    // The octant (x, y, z): an eighth of the sphere, 4π/8; the other way round, its negative.
    EXPECT_NEAR(sphericalTriangleArea({1, 0, 0}, {0, 1, 0}, {0, 0, 1}), kPi / 2, kFewUlps);
    EXPECT_NEAR(sphericalTriangleArea({1, 0, 0}, {0, 0, 1}, {0, 1, 0}), -kPi / 2, kFewUlps);
    EXPECT_EQ(sphericalTriangleArea({1, 0, 0}, {1, 0, 0}, {0, 1, 0}), 0.0);
}

TEST(SignedAngleAbout, SignFollowsTheAxis) {
    EXPECT_NEAR(signedAngleAbout(fromAxisAngle({0, 0, 1}, 0.5), {0, 0, 1}), 0.5, kFewUlps);
    EXPECT_NEAR(signedAngleAbout(fromAxisAngle({0, 0, 1}, 0.5), {0, 0, -1}), -0.5, kFewUlps);
    EXPECT_NEAR(signedAngleAbout(-fromAxisAngle({0, 0, 1}, 0.5), {0, 0, 1}), 0.5, kFewUlps);  // −Q: same
    EXPECT_NEAR(signedAngleAbout(fromAxisAngle({0, 0, 1}, 3.5), {0, 0, 1}), 3.5 - 2 * kPi, kChain);
}

}  // namespace
}  // namespace rotlab
