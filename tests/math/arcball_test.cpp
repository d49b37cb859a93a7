// The arcball: the screen circle, lifting pixels onto the hemisphere, the notes' rotation
// [v0·v1, v0×v1] (θ = 2φ), path independence in both modes, and long drags.
#include "math/arcball.h"

#include "test_support.h"

#include <glm/gtc/matrix_transform.hpp>

#include <cmath>
#include <numbers>

namespace rotlab {
namespace {

using namespace rotlab::testing;

// A random point on the upper hemisphere (z ≥ 0).
Vec3 hemispherePoint(Random& rnd) {
    Vec3 v = rnd.unitVec();
    v.z = std::abs(v.z);
    return v;
}

TEST(ScreenCircle, OrthographicHandComputed) {
    // Eye at (0,0,5) looking at the origin; ortho x ∈ [−2, 2], y ∈ [−1.5, 1.5] onto 800×600:
    // 200 px per unit. A unit sphere at the origin: centre (400, 300), radius 200.
    const Mat4 view = glm::lookAt(Vec3{0, 0, 5}, Vec3{0, 0, 0}, Vec3{0, 1, 0});
    const Mat4 proj = glm::ortho(-2.0, 2.0, -1.5, 1.5, 0.1, 100.0);
    const Viewport vp{0, 0, 800, 600};
    const auto c = screenCircle({0, 0, 0}, 1.0, view, proj, vp);
    ASSERT_TRUE(c.has_value());
    EXPECT_NEAR(c->center.x, 400.0, 1e-12);
    EXPECT_NEAR(c->center.y, 300.0, 1e-12);
    EXPECT_NEAR(c->radius, 200.0, 1e-12);
    // Moved to (0.5, 0.5, 0) with radius 0.25: centre (500, 200) (y down), radius 50.
    const auto d = screenCircle({0.5, 0.5, 0}, 0.25, view, proj, vp);
    ASSERT_TRUE(d.has_value());
    EXPECT_NEAR(d->center.x, 500.0, 1e-12);
    EXPECT_NEAR(d->center.y, 200.0, 1e-12);
    EXPECT_NEAR(d->radius, 50.0, 1e-12);
}

TEST(ScreenCircle, PerspectiveHandComputed) {
    // fovy 90°, depth 5: y_ndc of a point 1 above the centre = (1/tan 45°)·1/5 = 0.2, which is
    // 0.2·300 = 60 px on a 600 px tall viewport placed at (100, 50).
    const Mat4 view = glm::lookAt(Vec3{0, 0, 5}, Vec3{0, 0, 0}, Vec3{0, 1, 0});
    const Mat4 proj = glm::perspective(kPi / 2, 800.0 / 600.0, 0.1, 100.0);
    const auto c = screenCircle({0, 0, 0}, 1.0, view, proj, {100, 50, 800, 600});
    ASSERT_TRUE(c.has_value());
    EXPECT_NEAR(c->center.x, 500.0, 1e-12);
    EXPECT_NEAR(c->center.y, 350.0, 1e-12);
    EXPECT_NEAR(c->radius, 60.0, 1e-12);
    // Off-centre at (1, 0, 0): x_ndc = (1/(tan 45°·4/3))·1/5 = 0.15 → 100 + 400·1.15 = 560.
    const auto d = screenCircle({1, 0, 0}, 1.0, view, proj, {100, 50, 800, 600});
    ASSERT_TRUE(d.has_value());
    EXPECT_NEAR(d->center.x, 560.0, 1e-12);
    EXPECT_NEAR(d->center.y, 350.0, 1e-12);
}

TEST(ScreenCircle, BehindTheEyeHasNone) {
    const Mat4 view = glm::lookAt(Vec3{0, 0, 5}, Vec3{0, 0, 0}, Vec3{0, 1, 0});
    const Mat4 proj = glm::perspective(kPi / 2, 1.0, 0.1, 100.0);
    EXPECT_FALSE(screenCircle({0, 0, 10}, 1.0, view, proj, {0, 0, 100, 100}).has_value());
    EXPECT_FALSE(screenCircle({0, 0, 5}, 1.0, view, proj, {0, 0, 100, 100}).has_value());
}

TEST(WindowPixel, APointInEyeCoordinatesLandsWhereTheScreenCircleCentreDoes) {
    // The eye-space point (1, 0, −5) of the hand-computed perspective case: x = 560, y = 350.
    const Mat4 proj = glm::perspective(kPi / 2, 800.0 / 600.0, 0.1, 100.0);
    const auto p = windowPixel({1.0, 0.0, -5.0, 1.0}, proj, {100, 50, 800, 600});
    ASSERT_TRUE(p.has_value());
    EXPECT_NEAR(p->x, 560.0, 1e-12);
    EXPECT_NEAR(p->y, 350.0, 1e-12);
    EXPECT_FALSE(windowPixel({0.0, 0.0, 5.0, 1.0}, proj, {100, 50, 800, 600}).has_value()) << "behind the eye";
    EXPECT_FALSE(windowPixel({0.0, 0.0, 0.0, 1.0}, proj, {100, 50, 800, 600}).has_value()) << "at the eye";
}

TEST(Lift, CentreIsStraightUp) {
    const ScreenCircle c{{400, 300}, 200};
    EXPECT_EQ(lift(c, {400, 300}), Vec3(0, 0, 1));
}

TEST(Lift, InsideTheCircleHandComputed) {
    const ScreenCircle c{{400, 300}, 200};
    // Half a radius right: (½, 0, √¾). Half a radius up the screen (smaller pixel y): +y.
    EXPECT_LE(maxDiff(lift(c, {500, 300}), Vec3{0.5, 0, std::sqrt(0.75)}), kFewUlps);
    EXPECT_LE(maxDiff(lift(c, {400, 200}), Vec3{0, 0.5, std::sqrt(0.75)}), kFewUlps);
    EXPECT_LE(maxDiff(lift(c, {400, 400}), Vec3{0, -0.5, std::sqrt(0.75)}), kFewUlps);
    // (0.6, 0.0) and (0.36 + 0.48² ...): (0.48, 0.36) → z = 0.8.
    EXPECT_LE(maxDiff(lift(c, {496, 228}), Vec3{0.48, 0.36, 0.8}), kFewUlps);
}

TEST(Lift, OutsideTheCircleGoesToTheRimWithZeroZ) {
    const ScreenCircle c{{400, 300}, 200};
    // 3r right, 4r down: the rim point (0.6, −0.8, 0).
    EXPECT_LE(maxDiff(lift(c, {1000, 1100}), Vec3{0.6, -0.8, 0}), kFewUlps);
    EXPECT_EQ(lift(c, {1000, 1100}).z, 0.0);
    EXPECT_EQ(lift(c, {600, 300}), Vec3(1, 0, 0));  // exactly on the rim
    EXPECT_EQ(lift(c, {0, 300}), Vec3(-1, 0, 0));
}

TEST(Lift, IsAlwaysUnitAndOnTheUpperHemisphere) {
    Random rnd;
    const ScreenCircle c{{321.5, 123.25}, 97};
    for (int n = 0; n < kSweep; ++n) {
        const Vec3 v = lift(c, {rnd.uniform(-500, 1500), rnd.uniform(-500, 1500)});
        ASSERT_NEAR(glm::length(v), 1.0, kFewUlps);
        ASSERT_GE(v.z, 0.0);
    }
}

TEST(Lift, RejectsNonPositiveRadius) {
    EXPECT_THROW(lift(ScreenCircle{{0, 0}, 0.0}, {1, 1}), MathError);
    EXPECT_THROW(lift(ScreenCircle{{0, 0}, -5.0}, {1, 1}), MathError);
    EXPECT_THROW(lift(ScreenCircle{{0, 0}, std::nan("")}, {1, 1}), MathError);
}

TEST(Arcball, RotationIsDotAndCross) {
    // v0 = z, v1 = x: φ = 90°, [0, z × x] = [0, y]: a half turn about y.
    EXPECT_EQ(arcballRotation({0, 0, 1}, {1, 0, 0}, ArcballMode::Object), (Quat{0, 0, 1, 0}));
    EXPECT_EQ(arcballRotation({0, 0, 1}, {1, 0, 0}, ArcballMode::Eye), (Quat{0, 0, -1, 0}));
    Random rnd;
    for (int n = 0; n < kSweep; ++n) {
        const Vec3 v0 = hemispherePoint(rnd), v1 = hemispherePoint(rnd);
        const Quat q = arcballRotation(v0, v1, ArcballMode::Object);
        ASSERT_LE(maxDiff(q, Quat::fromScalarVector(glm::dot(v0, v1), glm::cross(v0, v1))),
                  kFewUlps);
        ASSERT_NEAR(norm(q), 1.0, kFewUlps);
    }
}

TEST(Arcball, ThetaIsTwicePhi) {
    Random rnd;
    for (int n = 0; n < kSweep; ++n) {
        const Vec3 v0 = hemispherePoint(rnd), v1 = hemispherePoint(rnd);
        const double phi = std::atan2(glm::length(glm::cross(v0, v1)), glm::dot(v0, v1));
        const Quat q = arcballRotation(v0, v1, ArcballMode::Object);
        // The quaternion's own angle θ = 2 atan2(|v|, w) ∈ [0, 2π] is twice the arc φ.
        ASSERT_NEAR(2 * std::atan2(glm::length(q.vec()), q.w), 2 * phi, kChain);
        // So the drag turns v0 by 2φ: past v1, to v0 mirrored through v1.
        ASSERT_LE(maxDiff(rotate(q, v0), 2 * glm::dot(v0, v1) * v1 - v0), kChain);
    }
}

TEST(Arcball, NotesProductIsTheAntipode) {
    // Taken literally, [0, v1][0, v0] = [−v1·v0, v1×v0] = −[v0·v1, v0×v1]: the notes' "=" holds
    // up to sign. Same rotation (same matrix), opposite quaternion.
    const Vec3 v0{0, 0, 1}, v1{0.5, 0, std::sqrt(0.75)};  // φ = 30°
    const Quat literal = Quat::pure(v1) * Quat::pure(v0);
    const Quat ours = arcballRotation(v0, v1, ArcballMode::Object);
    EXPECT_LT(literal.w, 0.0);
    EXPECT_GT(ours.w, 0.0);
    EXPECT_LE(maxDiff(literal, -ours), kFewUlps);
    EXPECT_LE(maxDiff(ours, Quat{std::sqrt(0.75), 0, 0.5, 0}), kFewUlps);  // 60° about y
    Random rnd;
    for (int n = 0; n < kSweep; ++n) {
        const Vec3 a = hemispherePoint(rnd), b = hemispherePoint(rnd);
        const Quat lit = Quat::pure(b) * Quat::pure(a);
        const Quat q = arcballRotation(a, b, ArcballMode::Object);
        ASSERT_LE(maxDiff(lit, -q), kFewUlps);
        ASSERT_LE(maxDiff(toMat3(lit), toMat3(q)), kChain);
        // Eye mode: [v0·v1, v1×v0] = −[0, v0][0, v1].
        ASSERT_LE(maxDiff(Quat::pure(a) * Quat::pure(b), -arcballRotation(a, b, ArcballMode::Eye)),
                  kFewUlps);
    }
}

TEST(Arcball, EyeModeSwapsTheOrder) {
    Random rnd;
    for (int n = 0; n < kSweep; ++n) {
        const Vec3 v0 = hemispherePoint(rnd), v1 = hemispherePoint(rnd);
        // [v0·v1, v1×v0] is the object rotation's inverse, and the object rotation of (v1, v0).
        const Quat eye = arcballRotation(v0, v1, ArcballMode::Eye);
        ASSERT_LE(maxDiff(eye, conjugate(arcballRotation(v0, v1, ArcballMode::Object))), kFewUlps);
        ASSERT_LE(maxDiff(eye, arcballRotation(v1, v0, ArcballMode::Object)), kFewUlps);
    }
}

// Scripts a drag through `pixels`; returns the increments composed the mode's way.
Quat composeDrag(ArcballDrag& drag, const std::vector<Vec2>& pixels) {
    drag.begin(pixels.front());
    Quat composed = Quat::identity();
    for (std::size_t i = 1; i < pixels.size(); ++i) {
        const Quat inc = drag.drag(pixels[i]);
        composed = drag.mode() == ArcballMode::Object ? inc * composed : composed * inc;
    }
    return composed;
}

TEST(Arcball, PathIndependentInBothModes) {
    const ScreenCircle circle{{400, 300}, 250};
    Random rnd;
    for (ArcballMode mode : {ArcballMode::Object, ArcballMode::Eye}) {
        for (int n = 0; n < 1000; ++n) {
            const Vec2 start{rnd.uniform(100, 700), rnd.uniform(0, 600)};
            const Vec2 end{rnd.uniform(100, 700), rnd.uniform(0, 600)};
            // Two different routes (10 random stops each, some outside the circle) to the end.
            std::vector<Vec2> route1{start}, route2{start};
            for (int i = 0; i < 10; ++i) {
                route1.push_back({rnd.uniform(0, 800), rnd.uniform(0, 600)});
                route2.push_back({rnd.uniform(0, 800), rnd.uniform(0, 600)});
            }
            route1.push_back(end);
            route2.push_back(end);
            ArcballDrag d1(circle, mode), d2(circle, mode);
            const Quat q1 = composeDrag(d1, route1), q2 = composeDrag(d2, route2);
            // Left (object) or right (eye) concatenation of the increments is the start-to-end
            // rotation: [0,v2][0,v1][0,v1][0,v0] = −[0,v2][0,v0] and the signs cancel. Eleven
            // products: a chain per product.
            ASSERT_LE(maxDiff(q1, d1.rotation()), 11 * kFewUlps);
            ASSERT_LE(maxDiff(q2, d2.rotation()), 11 * kFewUlps);
            ASSERT_LE(maxDiff(d1.rotation(), d2.rotation()), 0.0);  // same v0, v1
            ASSERT_LE(maxDiff(d1.rotation(),
                              arcballRotation(lift(circle, start), lift(circle, end), mode)),
                      0.0);
        }
    }
}

TEST(Arcball, DraggingAcrossTheHemisphereRequestsAFullTurn) {
    // Left rim to right rim through the centre: φ = π, so θ = 2φ = 360°, the quaternion
    // [−1, 0, 0, 0] (the identity rotation, reached by a full turn about y).
    const ScreenCircle circle{{400, 300}, 200};
    ArcballDrag drag(circle, ArcballMode::Object);
    drag.begin({200, 300});
    Quat composed = Quat::identity();
    double requested = 0.0;  // the sum of the increments' angles 2φᵢ
    constexpr int kSteps = 200;
    for (int i = 1; i <= kSteps; ++i) {
        const Quat inc = drag.drag({200 + 400.0 * i / kSteps, 300});
        requested += 2 * std::atan2(glm::length(inc.vec()), inc.w);
        composed = inc * composed;
        if (i == kSteps / 2) {  // halfway, at the centre: φ = 90°, a half turn about y
            EXPECT_LE(maxDiff(drag.rotation(), Quat{0, 0, 1, 0}), kFewUlps);
        }
    }
    EXPECT_NEAR(requested, 2 * kPi, kChain);
    EXPECT_LE(maxDiff(drag.rotation(), Quat{-1, 0, 0, 0}), kFewUlps);
    EXPECT_LE(maxDiff(composed, Quat{-1, 0, 0, 0}), kSteps * kFewUlps);
    EXPECT_LE(maxDiff(toMat3(composed), Mat3(1.0)), kSteps * kFewUlps);  // full turn: back home
}

TEST(Arcball, StateMachine) {
    ArcballDrag drag({{100, 100}, 50}, ArcballMode::Eye);
    EXPECT_FALSE(drag.active());
    EXPECT_EQ(drag.mode(), ArcballMode::Eye);
    EXPECT_EQ(drag.rotation(), Quat::identity());
    drag.begin({120, 90});
    EXPECT_TRUE(drag.active());
    EXPECT_EQ(drag.v0(), drag.v1());
    EXPECT_EQ(drag.rotation(), Quat::identity());  // [v0·v0, 0] = [1, 0] after normalizing
    drag.drag({80, 130});
    EXPECT_EQ(drag.v1(), lift(drag.circle(), {80, 130}));
    drag.end();
    EXPECT_FALSE(drag.active());
}

TEST(Arcball, UnitNormKeptOverALongDrag) {
    // 100,000 small increments (a seeded random walk of the mouse) composed into one rotation.
    // Each increment is renormalized; the product's norm drifts only by the rounding of the
    // products, a random walk of ~ε per step: √N·ε ≈ 7e-14 expected, N·ε = 2.2e-11 at worst.
    // And path independence still holds over the whole drag, to the same budget.
    const ScreenCircle circle{{400, 300}, 250};
    Random rnd;
    for (ArcballMode mode : {ArcballMode::Object, ArcballMode::Eye}) {
        ArcballDrag drag(circle, mode);
        Vec2 p{400, 300};
        drag.begin(p);
        Quat composed = Quat::identity();
        constexpr int kIncrements = 100000;
        for (int i = 0; i < kIncrements; ++i) {
            p += Vec2{rnd.uniform(-3, 3), rnd.uniform(-3, 3)};
            p = glm::clamp(p, Vec2{100, 0}, Vec2{700, 600});
            const Quat inc = drag.drag(p);
            composed = mode == ArcballMode::Object ? inc * composed : composed * inc;
            ASSERT_TRUE(isFinite(composed));
        }
        EXPECT_NEAR(norm(composed), 1.0, kIncrements * kEps);
        EXPECT_LE(maxDiff(composed, drag.rotation()), kIncrements * kEps);
    }
}

}  // namespace
}  // namespace rotlab
