#include "sandbox/frame_input.h"
#include "sandbox/input.h"
#include "sandbox/layout.h"
#include "sandbox/pane_view.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <glm/geometric.hpp>
#include <random>

namespace rotlab::sandbox {
namespace {

constexpr double kTight = 1e-12;
const Vec2 kWindow{1600.0, 900.0};

void expectRbtNear(const Rbt& actual, const Rbt& expected, double tolerance) {
    EXPECT_NEAR(actual.r.w, expected.r.w, tolerance);
    EXPECT_NEAR(actual.r.x, expected.r.x, tolerance);
    EXPECT_NEAR(actual.r.y, expected.r.y, tolerance);
    EXPECT_NEAR(actual.r.z, expected.r.z, tolerance);
    EXPECT_NEAR(actual.t.x, expected.t.x, tolerance);
    EXPECT_NEAR(actual.t.y, expected.t.y, tolerance);
    EXPECT_NEAR(actual.t.z, expected.t.z, tolerance);
}

MouseEvent event(MouseEvent::Kind kind, Vec2 position, int button = 0) {
    MouseEvent e;
    e.kind = kind;
    e.button = button;
    e.position = position;
    return e;
}

FrameInput dragInput(const std::vector<Vec2>& path) {
    FrameInput input;
    input.dtSeconds = 0.0;
    input.windowSize = kWindow;
    input.mouse.push_back(event(MouseEvent::Kind::Press, path.front()));
    for (std::size_t i = 1; i < path.size(); ++i) {
        input.mouse.push_back(event(MouseEvent::Kind::Move, path[i]));
    }
    input.mouse.push_back(event(MouseEvent::Kind::Release, path.back()));
    return input;
}

AppState sampleState() {
    AppState s;
    s.keys[0] = Rbt{{0.3, -0.2, 0.1}, normalize(Quat{0.9, 0.1, -0.3, 0.2})};
    s.keys[1] = Rbt{{0.2, 0.1, -0.3}, normalize(Quat{0.4, -0.5, 0.6, 0.3})};
    s.eye = Rbt{{0.5, 1.0, 6.0}, fromAxisAngle({1.0, 0.2, 0.0}, -0.15)};
    return s;
}

Viewport quatPane(const AppState& s) {
    return computeLayout(kWindow, s.fontSize, s.inspector).panes[paneIndex(PaneKind::QuatPower)];
}

// The circle the math core gives for the sphere on `centre`, seen from the pane's eye.
ScreenCircle expectedCircle(const AppState& s, const Vec3& centre, double radius) {
    const Viewport vp = quatPane(s);
    const PaneCamera camera = paneCamera(s.eye, vp);
    const auto circle = screenCircle(centre, radius, camera.view, camera.projection, vp);
    EXPECT_TRUE(circle);
    return *circle;
}

TEST(ArcballInput, DragInQuatPaneRotatesKeyByArcballRotationWrtObjectEyeFrame) {
    AppState s = sampleState();
    selectKeyTarget(s, 1);
    s.frame = ArcballFrame::ObjectEye;
    const Rbt before = s.keys[1];
    const ScreenCircle c = expectedCircle(s, before.t, kObjectSphereRadius);
    const Vec2 p0 = c.center + Vec2{-0.3, 0.2} * c.radius;
    const Vec2 p1 = c.center + Vec2{0.4, -0.1} * c.radius;
    applyInput(s, dragInput({p0, p1}));

    const Quat q = arcballRotation(lift(c, p0), lift(c, p1), ArcballMode::Object);
    const Rbt expected =
        doQtoOwrtA(Rbt::fromRotation(q), before, makeMixedFrame(before, sampleState().eye));
    expectRbtNear(s.keys[1], expected, kTight);
    // The object turns about its own origin: its translation does not move.
    EXPECT_NEAR(glm::length(s.keys[1].t - before.t), 0.0, kTight);
    expectRbtNear(s.keys[0], sampleState().keys[0], 0.0);
}

TEST(ArcballInput, WorldEyeFrameTurnsKeyAboutWorldOriginWithEyeAxes) {
    AppState s = sampleState();
    selectKeyTarget(s, 0);
    s.frame = ArcballFrame::WorldEye;
    const Rbt before = s.keys[0];
    const ScreenCircle c = expectedCircle(s, Vec3{0.0}, kWorldSphereRadius);
    const Vec2 p0 = c.center + Vec2{0.1, 0.1} * c.radius;
    const Vec2 p1 = c.center + Vec2{-0.5, 0.3} * c.radius;
    applyInput(s, dragInput({p0, p1}));

    const Quat q = arcballRotation(lift(c, p0), lift(c, p1), ArcballMode::Object);
    const Rbt expected = doQtoOwrtA(Rbt::fromRotation(q), before, Rbt::fromRotation(s.eye.r));
    expectRbtNear(s.keys[0], expected, kTight);
    // About the origin: the distance to it is kept, the position itself moves.
    EXPECT_NEAR(glm::length(s.keys[0].t), glm::length(before.t), kTight);
    EXPECT_GT(glm::length(s.keys[0].t - before.t), 1e-3);
}

TEST(ArcballInput, EyeTargetUsesSwappedOrderAndOrbitsTheOrigin) {
    AppState s = sampleState();
    s.target = DragTarget::Eye;
    const Rbt before = s.eye;
    const ScreenCircle c = expectedCircle(s, Vec3{0.0}, kWorldSphereRadius);
    const Vec2 p0 = c.center + Vec2{0.2, -0.1} * c.radius;
    const Vec2 p1 = c.center + Vec2{-0.2, 0.4} * c.radius;
    applyInput(s, dragInput({p0, p1}));

    const Quat q = arcballRotation(lift(c, p0), lift(c, p1), ArcballMode::Eye);
    // The notes: moving the eye, [v0·v1, v1×v0], right-concatenated: R(E') = R(E) Q.
    const Quat expectedR = before.r * q;
    EXPECT_NEAR(std::abs(dot(s.eye.r, expectedR)), 1.0, kTight);
    EXPECT_NEAR(glm::length(s.eye.t), glm::length(before.t), kTight);
    expectRbtNear(s.eye, doQtoOwrtA(Rbt::fromRotation(q), before, Rbt::fromRotation(before.r)),
                  kTight);
    // Orbiting about the origin keeps the origin at the same eye coordinates.
    const Vec3 originInEyeBefore = transformPoint(inverse(before), Vec3{0.0});
    const Vec3 originInEyeAfter = transformPoint(inverse(s.eye), Vec3{0.0});
    EXPECT_NEAR(glm::length(originInEyeAfter - originInEyeBefore), 0.0, kTight);
}

TEST(ArcballInput, PathIndependentThroughApplyInput) {
    AppState direct = sampleState();
    AppState wandering = sampleState();
    const ScreenCircle c = expectedCircle(direct, direct.keys[1].t, kObjectSphereRadius);
    const Vec2 start = c.center + Vec2{-0.2, -0.3} * c.radius;
    const Vec2 end = c.center + Vec2{0.35, 0.25} * c.radius;
    std::vector<Vec2> path{start};
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> u(-0.9, 0.9);
    for (int i = 0; i < 50; ++i) path.push_back(c.center + Vec2{u(rng), u(rng)} * c.radius);
    path.push_back(end);
    applyInput(direct, dragInput({start, end}));
    applyInput(wandering, dragInput(path));
    expectRbtNear(wandering.keys[1], direct.keys[1], kTight);
}

TEST(ArcballInput, PathIndependentForTheEyeToo) {
    AppState direct = sampleState();
    direct.target = DragTarget::Eye;
    AppState wandering = direct;
    const ScreenCircle c = expectedCircle(direct, Vec3{0.0}, kWorldSphereRadius);
    const Vec2 start = c.center + Vec2{0.3, 0.1} * c.radius;
    const Vec2 end = c.center + Vec2{-0.4, -0.2} * c.radius;
    applyInput(direct, dragInput({start, end}));
    applyInput(wandering, dragInput({start, c.center + Vec2{0.8, -0.5} * c.radius,
                                     c.center + Vec2{-0.1, 0.7} * c.radius, end}));
    expectRbtNear(wandering.eye, direct.eye, kTight);
}

TEST(ArcballInput, EachMoveShowsInTheSameFrame) {
    AppState s = sampleState();
    const Rbt before = s.keys[1];
    const ScreenCircle c = expectedCircle(s, before.t, kObjectSphereRadius);
    FrameInput press;
    press.windowSize = kWindow;
    press.mouse.push_back(event(MouseEvent::Kind::Press, c.center));
    applyInput(s, press);
    ASSERT_TRUE(s.drag);
    expectRbtNear(s.keys[1], before, 0.0);
    FrameInput move;
    move.windowSize = kWindow;
    move.mouse.push_back(event(MouseEvent::Kind::Move, c.center + Vec2{0.5 * c.radius, 0.0}));
    applyInput(s, move);
    EXPECT_GT(angleBetween(s.keys[1].r, before.r), 0.1);
    ASSERT_TRUE(s.drag);  // still dragging until the release
}

TEST(ArcballInput, LastDragRecordsV0V1AndQuatInEyeCoordinates) {
    AppState s = sampleState();
    const ScreenCircle c = expectedCircle(s, s.keys[1].t, kObjectSphereRadius);
    const Vec2 p0 = c.center + Vec2{0.0, 0.0};
    const Vec2 p1 = c.center + Vec2{0.6, 0.0} * c.radius;
    applyInput(s, dragInput({p0, p1}));
    ASSERT_TRUE(s.lastDrag);
    EXPECT_NEAR(s.lastDrag->v0.z, 1.0, kTight);                 // the centre lifts to +z
    EXPECT_NEAR(s.lastDrag->v1.x, 0.6, kTight);                 // right of centre: +x
    EXPECT_NEAR(s.lastDrag->v1.z, std::sqrt(1.0 - 0.36), kTight);
    const Quat q = arcballRotation(s.lastDrag->v0, s.lastDrag->v1, ArcballMode::Object);
    EXPECT_EQ(s.lastDrag->quat, q);
    EXPECT_FALSE(s.drag);  // released
}

TEST(ArcballInput, LongDragKeepsUnitNorm) {
    AppState s = sampleState();
    const ScreenCircle c = expectedCircle(s, s.keys[1].t, kObjectSphereRadius);
    std::vector<Vec2> path{c.center};
    std::mt19937 rng(11);
    std::uniform_real_distribution<double> u(-1.3, 1.3);
    for (int i = 0; i < 20000; ++i) path.push_back(c.center + Vec2{u(rng), u(rng)} * c.radius);
    applyInput(s, dragInput(path));
    EXPECT_NEAR(norm(s.keys[1].r), 1.0, 1e-15);
}

TEST(ArcballInput, PressOutsidePanesOrWithOtherButtonsDoesNothing) {
    AppState s = sampleState();
    const Layout l = computeLayout(kWindow, s.fontSize);
    FrameInput input;
    input.windowSize = kWindow;
    input.mouse.push_back(event(MouseEvent::Kind::Press, {l.inspector.x + 10.0, 300.0}));
    input.mouse.push_back(event(MouseEvent::Kind::Move, {100.0, 300.0}));
    const Viewport& vp = l.panes[0];
    input.mouse.push_back(event(MouseEvent::Kind::Press, {vp.x + 50.0, vp.y + 50.0}, 1));
    input.mouse.push_back(event(MouseEvent::Kind::Move, {vp.x + 150.0, vp.y + 90.0}));
    applyInput(s, input);
    EXPECT_FALSE(s.drag);
    EXPECT_FALSE(s.lastDrag);
    expectRbtNear(s.keys[1], sampleState().keys[1], 0.0);
}

TEST(ArcballInput, MovesAfterReleaseDoNothing) {
    AppState s = sampleState();
    const ScreenCircle c = expectedCircle(s, s.keys[1].t, kObjectSphereRadius);
    applyInput(s, dragInput({c.center, c.center + Vec2{0.3, 0.2} * c.radius}));
    const Rbt afterDrag = s.keys[1];
    FrameInput move;
    move.windowSize = kWindow;
    move.mouse.push_back(event(MouseEvent::Kind::Move, c.center + Vec2{-0.5, 0.0} * c.radius));
    applyInput(s, move);
    expectRbtNear(s.keys[1], afterDrag, 0.0);
}

TEST(ArcballInput, DragInAnyPaneUsesThatPanesCircle) {
    AppState s = sampleState();
    const Layout l = computeLayout(kWindow, s.fontSize);
    const Viewport vp = l.panes[paneIndex(PaneKind::MatrixLerp)];
    const PaneCamera camera = paneCamera(s.eye, vp);
    const ScreenCircle c =
        *screenCircle(s.keys[1].t, kObjectSphereRadius, camera.view, camera.projection, vp);
    const Rbt before = s.keys[1];
    const Vec2 p0 = c.center + Vec2{0.1, 0.4} * c.radius;
    const Vec2 p1 = c.center + Vec2{-0.3, -0.2} * c.radius;
    applyInput(s, dragInput({p0, p1}));
    const Quat q = arcballRotation(lift(c, p0), lift(c, p1), ArcballMode::Object);
    expectRbtNear(s.keys[1], doQtoOwrtA(Rbt::fromRotation(q), before, makeMixedFrame(before, s.eye)),
                  kTight);
}

TEST(ArcballInput, AClickWithoutMotionLeavesTheKeysBitIdentical) {
    // Press, a move to the same pixel, release: Q = [1, 0, 0, 0] and nothing is multiplied in
    // (A Q A⁻¹ O would put rounding noise into the key, and move the Euler readout).
    for (const ArcballFrame frame : {ArcballFrame::ObjectEye, ArcballFrame::WorldEye}) {
        for (const int target : {0, 1, -1}) {  // key A, key B, the eye
            AppState s = sampleState();
            s.frame = frame;
            if (target < 0) s.target = DragTarget::Eye;
            else selectKeyTarget(s, static_cast<std::size_t>(target));
            const AppState before = s;
            const Viewport vp = quatPane(s);
            const Vec2 pixel{vp.x + 0.55 * vp.width, vp.y + 0.45 * vp.height};
            applyInput(s, dragInput({pixel, pixel, pixel}));
            EXPECT_EQ(s.keys[0].r, before.keys[0].r);
            EXPECT_EQ(s.keys[0].t, before.keys[0].t);
            EXPECT_EQ(s.keys[1].r, before.keys[1].r);
            EXPECT_EQ(s.keys[1].t, before.keys[1].t);
            EXPECT_EQ(s.eye.r, before.eye.r);
            EXPECT_EQ(s.eye.t, before.eye.t);
            ASSERT_TRUE(s.lastDrag);
            EXPECT_EQ(s.lastDrag->quat, Quat::identity());
        }
    }
}

// A state whose keys lie far off to one side, so that framing them moves the eye.
AppState farKeysState() {
    AppState s = sampleState();
    s.keys.push_back(Rbt{{12.0, 0.0, -4.0}, Quat::identity()});
    return s;
}

FrameInput tapInput(Vec2 at, double dtSeconds) {
    FrameInput input = dragInput({at});
    input.dtSeconds = dtSeconds;
    return input;
}

TEST(ArcballInput, ADoubleTapInAPaneFramesTheKeysAndTurnsNothing) {
    AppState s = farKeysState();
    const Viewport vp = quatPane(s);
    const Vec2 pixel{vp.x + 0.55 * vp.width, vp.y + 0.45 * vp.height};
    applyInput(s, dragInput({pixel, pixel + Vec2{40.0, 10.0}}));  // a real drag first
    ASSERT_TRUE(s.lastDrag);
    const LastDrag realDrag = *s.lastDrag;
    const AppState before = s;
    applyInput(s, tapInput(pixel, 0.5));
    EXPECT_EQ(s.eye.t, before.eye.t) << "one tap frames nothing";
    ASSERT_TRUE(s.lastDrag);
    EXPECT_EQ(s.lastDrag->quat, Quat::identity()) << "a tap is a zero-length drag";
    applyInput(s, tapInput(pixel + Vec2{kDoubleTapPixels - 1.0, 0.0}, kDoubleTapSeconds - 0.05));
    const Rbt framed = framingEye(before);
    EXPECT_EQ(s.eye.t, framed.t);
    EXPECT_EQ(s.eye.r, before.eye.r);
    EXPECT_GT(glm::length(s.eye.t), glm::length(before.eye.t));
    for (std::size_t k = 0; k < s.keys.size(); ++k) {
        EXPECT_EQ(s.keys[k].r, before.keys[k].r);
        EXPECT_EQ(s.keys[k].t, before.keys[k].t);
    }
    EXPECT_FALSE(s.drag) << "the second press begins no drag";
    ASSERT_TRUE(s.lastDrag);
    EXPECT_EQ(s.lastDrag->quat, realDrag.quat) << "the drag before the taps is the last one again";
    EXPECT_EQ(s.lastDrag->v0, realDrag.v0);
    // A third tap right after is a first tap again, not a second double tap.
    const Rbt afterDouble = s.eye;
    applyInput(s, tapInput(pixel, 0.05));
    EXPECT_EQ(s.eye.t, afterDouble.t);
}

TEST(ArcballInput, TapsTooFarApartInTimeOrPlaceOrADragBetweenFrameNothing) {
    const AppState start = farKeysState();
    const Viewport vp = quatPane(start);
    const Vec2 pixel{vp.x + 0.55 * vp.width, vp.y + 0.45 * vp.height};
    const auto eyeAfter = [&](const std::vector<FrameInput>& inputs) {
        AppState s = start;
        for (const FrameInput& input : inputs) applyInput(s, input);
        return s.eye;
    };
    // Too late: the seconds add up over frames.
    FrameInput idle;
    idle.windowSize = kWindow;
    idle.dtSeconds = 0.2;
    EXPECT_EQ(eyeAfter({tapInput(pixel, 0.0), idle, tapInput(pixel, 0.2)}).t, start.eye.t);
    // Too far.
    EXPECT_EQ(eyeAfter({tapInput(pixel, 0.0), tapInput(pixel + Vec2{kDoubleTapPixels + 1.0, 0.0}, 0.1)}).t,
              start.eye.t);
    // The first "tap" went past the slop and came back: a drag, then a tap.
    FrameInput dragAndBack = dragInput({pixel, pixel + Vec2{3.0 * kTapSlopPixels, 0.0}, pixel});
    EXPECT_EQ(eyeAfter({dragAndBack, tapInput(pixel, 0.1)}).t, start.eye.t);
    // A release further than the slop from its press.
    EXPECT_EQ(eyeAfter({dragInput({pixel, pixel + Vec2{kTapSlopPixels + 1.0, 0.0}}), tapInput(pixel, 0.1)}).t,
              start.eye.t);
    // And the same taps close enough do frame, so the cases above are the only difference.
    EXPECT_EQ(eyeAfter({tapInput(pixel, 0.0), tapInput(pixel, 0.1)}).t, framingEye(start).t);
}

TEST(ArcballInput, ADragBackToItsPressPixelRestoresTheKeyExactly) {
    AppState s = sampleState();
    const Rbt before = s.keys[1];
    const ScreenCircle c = expectedCircle(s, before.t, kObjectSphereRadius);
    const Vec2 press = c.center + Vec2{0.1, -0.2} * c.radius;
    applyInput(s, dragInput({press, c.center + Vec2{0.5, 0.3} * c.radius,
                             c.center + Vec2{-0.4, 0.6} * c.radius, press}));
    EXPECT_EQ(s.keys[1].r, before.r);
    EXPECT_EQ(s.keys[1].t, before.t);
}

TEST(ArcballInput, WhileAKeyIsDraggedEveryPaneShowsThatKey) {
    for (const std::size_t key : {std::size_t{0}, std::size_t{1}}) {
        AppState s = sampleState();
        s.time = 0.37;
        selectKeyTarget(s, key);
        const ScreenCircle c = expectedCircle(s, s.keys[key].t, kObjectSphereRadius);
        FrameInput input = dragInput({c.center, c.center + Vec2{0.4, 0.1} * c.radius});
        input.mouse.pop_back();  // still dragging
        applyInput(s, input);
        ASSERT_TRUE(s.drag);
        EXPECT_EQ(shownTime(s), key == 0 ? 0.0 : 1.0);
        const Mat4 keyMatrix = s.keys[key].matrix();
        for (const PaneKind pane : kAllPanes) {
            const Mat4 shown = paneObjectMatrix(s, pane, shownTime(s));
            for (int col = 0; col < 4; ++col)
                for (int row = 0; row < 4; ++row)
                    EXPECT_NEAR(shown[col][row], keyMatrix[col][row], 1e-12) << paneTitle(pane);
        }
        // Released: back to α.
        FrameInput release;
        release.dtSeconds = 0.0;
        release.windowSize = kWindow;
        release.mouse.push_back(event(MouseEvent::Kind::Release, c.center));
        applyInput(s, release);
        EXPECT_EQ(shownTime(s), 0.37);
    }
    // Dragging the eye leaves α alone.
    AppState s = sampleState();
    s.time = 0.37;
    s.target = DragTarget::Eye;
    const ScreenCircle c = expectedCircle(s, Vec3{0.0}, kWorldSphereRadius);
    FrameInput input = dragInput({c.center, c.center + Vec2{0.2, 0.1} * c.radius});
    input.mouse.pop_back();
    applyInput(s, input);
    ASSERT_TRUE(s.drag);
    EXPECT_EQ(shownTime(s), 0.37);
}

TEST(ArcballInput, TheDragRecordsThePointersPathOnTheSphereBounded) {
    AppState s = sampleState();
    const ScreenCircle c = expectedCircle(s, s.keys[1].t, kObjectSphereRadius);
    // Across the hemisphere: from just outside the left rim, over the top, to just outside the
    // right rim (still in the quaternion pane).
    std::vector<Vec2> path;
    for (int i = 0; i <= 20; ++i) {
        const double t = i / 20.0;
        path.push_back(c.center + Vec2{-1.04 + 2.08 * t, -0.5 * std::sin(3.14159 * t)} * c.radius);
    }
    FrameInput input = dragInput(path);
    input.mouse.pop_back();
    applyInput(s, input);
    ASSERT_TRUE(s.drag);
    const std::vector<Vec3>& recorded = s.drag->pointerPath;
    ASSERT_GE(recorded.size(), 15u);
    EXPECT_EQ(recorded.front(), s.drag->arcball.v0());
    EXPECT_EQ(recorded.back(), s.drag->arcball.v1());
    int onTheCap = 0;  // points the pointer lifted over the hemisphere (z > 0), not the rim
    for (const Vec3& v : recorded) {
        EXPECT_NEAR(glm::length(v), 1.0, 1e-12);
        onTheCap += v.z > 0.1;
    }
    EXPECT_GE(onTheCap, 8);
    // However long the drag, the path stays bounded.
    std::vector<Vec2> wiggle{c.center};
    for (int i = 0; i < 3000; ++i) wiggle.push_back(c.center + Vec2{0.3 * std::cos(i * 0.01), 0.3 * std::sin(i * 0.013)} * c.radius);
    FrameInput longDrag = dragInput(wiggle);
    longDrag.mouse.pop_back();
    AppState t = sampleState();
    applyInput(t, longDrag);
    ASSERT_TRUE(t.drag);
    EXPECT_LE(t.drag->pointerPath.size(), kMaxPointerPathPoints);
    EXPECT_GE(t.drag->pointerPath.size(), kMaxPointerPathPoints / 2);
}

TEST(ArcballInput, LastDragNamesTheOrderThatMadeItEvenWithoutMotion) {
    // A zero drag gives the same Q in both orders; the label must still say which one applied.
    for (const DragTarget target : {DragTarget::Key, DragTarget::Eye}) {
        AppState s = sampleState();
        s.target = target;
        const Viewport vp = quatPane(s);
        const Vec2 pixel{vp.x + 0.5 * vp.width, vp.y + 0.5 * vp.height};
        applyInput(s, dragInput({pixel, pixel}));
        ASSERT_TRUE(s.lastDrag);
        EXPECT_EQ(s.lastDrag->mode, target == DragTarget::Eye ? ArcballMode::Eye : ArcballMode::Object);
    }
}

TEST(DefaultState, KeyBIsFarFromEveryXyzBranchCut) {
    // The first thing a student sees must not flip between equivalent Euler readouts: key B's
    // XYZ angles stay 20° from a1, a3 = ±180° and a2 = ±90°, and a rounding-level nudge of
    // the quaternion reads the same angles.
    const AppState s;
    const EulerAngles e = toEuler(s.keys[1].r, EulerOrder::XYZ);
    constexpr double k20 = 20.0 * 3.14159265358979323846 / 180.0;
    EXPECT_LT(std::abs(e.angles.x), 3.14159265358979323846 - k20);
    EXPECT_LT(std::abs(e.angles.z), 3.14159265358979323846 - k20);
    EXPECT_LT(std::abs(e.angles.y), 3.14159265358979323846 / 2.0 - k20);
    const Quat nudged = normalize(Quat{s.keys[1].r.w, s.keys[1].r.x - 8.75e-18, s.keys[1].r.y, s.keys[1].r.z});
    const EulerAngles n = toEuler(nudged, EulerOrder::XYZ);
    EXPECT_NEAR(n.angles.x, e.angles.x, 1e-12);
    EXPECT_NEAR(n.angles.y, e.angles.y, 1e-12);
    EXPECT_NEAR(n.angles.z, e.angles.z, 1e-12);
}

TEST(ArcballFrameChoice, AppliesOnlyToKeysTheEyeAlwaysOrbitsTheOrigin) {
    // The toolbar greys the frame radio while the eye is the target: it changes nothing then.
    AppState objectEye = sampleState(), worldEye = sampleState();
    objectEye.target = worldEye.target = DragTarget::Eye;
    objectEye.frame = ArcballFrame::ObjectEye;
    worldEye.frame = ArcballFrame::WorldEye;
    const ArcballSetup a = arcballSetup(objectEye), b = arcballSetup(worldEye);
    EXPECT_EQ(a.centerWorld, b.centerWorld);
    EXPECT_EQ(a.radius, b.radius);
    EXPECT_EQ(a.mode, b.mode);
    EXPECT_EQ(a.auxiliaryFrame.r, b.auxiliaryFrame.r);
    EXPECT_EQ(a.auxiliaryFrame.t, b.auxiliaryFrame.t);
    EXPECT_FALSE(arcballFrameApplies(objectEye));
    selectKeyTarget(objectEye, 0);
    EXPECT_TRUE(arcballFrameApplies(objectEye));
}

TEST(Playback, AdvancesBySpeedTimesDt) {
    AppState s;
    s.time = 0.2;
    s.playback.playing = true;
    s.playback.speed = 0.5;
    advancePlayback(s, 0.1);
    EXPECT_NEAR(s.time, 0.25, 1e-15);
}

TEST(Playback, PausedOrZeroDtDoesNothing) {
    AppState s;
    s.time = 0.2;
    advancePlayback(s, 1.0);
    EXPECT_EQ(s.time, 0.2);
    s.playback.playing = true;
    advancePlayback(s, 0.0);
    EXPECT_EQ(s.time, 0.2);
}

TEST(Playback, LoopWrapsPastOne) {
    AppState s;
    s.time = 0.9;
    s.playback = {true, 1.0, true, false, +1};
    advancePlayback(s, 0.3);
    EXPECT_NEAR(s.time, 0.2, 1e-12);
    EXPECT_TRUE(s.playback.playing);
}

TEST(Playback, WithoutLoopStopsAtOne) {
    AppState s;
    s.time = 0.9;
    s.playback = {true, 1.0, false, false, +1};
    advancePlayback(s, 0.3);
    EXPECT_EQ(s.time, 1.0);
    EXPECT_FALSE(s.playback.playing);
    togglePlayback(s);  // playing again from the end restarts at 0
    EXPECT_EQ(s.time, 0.0);
    EXPECT_TRUE(s.playback.playing);
}

TEST(Playback, PingPongReflectsAtOneAndComesBack) {
    AppState s;
    s.time = 0.9;
    s.playback = {true, 1.0, true, true, +1};
    advancePlayback(s, 0.3);  // 0.9 → 1 → 0.8
    EXPECT_NEAR(s.time, 0.8, 1e-12);
    EXPECT_EQ(s.playback.direction, -1);
    advancePlayback(s, 0.7);  // 0.8 → 0.1
    EXPECT_NEAR(s.time, 0.1, 1e-12);
    advancePlayback(s, 0.3);  // 0.1 → 0 → 0.2, going up again
    EXPECT_NEAR(s.time, 0.2, 1e-12);
    EXPECT_EQ(s.playback.direction, +1);
}

TEST(Playback, PingPongWithoutLoopStopsBackAtZero) {
    AppState s;
    s.time = 0.5;
    s.playback = {true, 1.0, false, true, +1};
    advancePlayback(s, 1.0);  // up to 1, down to 0.5
    EXPECT_NEAR(s.time, 0.5, 1e-12);
    EXPECT_TRUE(s.playback.playing);
    advancePlayback(s, 0.8);  // past 0: stop there
    EXPECT_EQ(s.time, 0.0);
    EXPECT_FALSE(s.playback.playing);
}

TEST(Playback, PingPongStaysInRangeForHugeSteps) {
    AppState s;
    s.playback = {true, 4.0, true, true, +1};
    for (int i = 0; i < 1000; ++i) {
        advancePlayback(s, 0.37);
        ASSERT_GE(s.time, 0.0);
        ASSERT_LE(s.time, 1.0);
    }
}

TEST(Zoom, ScrollUpMovesTheEyeTowardTheOriginAndIsClamped) {
    AppState s;
    const double d0 = glm::length(s.eye.t);
    FrameInput input;
    input.scrollY = 1.0;
    applyInput(s, input);
    EXPECT_NEAR(glm::length(s.eye.t), 0.9 * d0, 1e-12);
    zoomEye(s, 1000.0);
    EXPECT_NEAR(glm::length(s.eye.t), kMinEyeDistance, 1e-12);
    zoomEye(s, -1000.0);
    EXPECT_NEAR(glm::length(s.eye.t), kMaxEyeDistance, 1e-12);
}

TEST(Zoom, AnEyeOutsideTheRangeIsNotPulledAcrossItByAScroll) {
    // F frames a recording metres across from further than kMaxEyeDistance: a scroll out then
    // leaves it there (the clamp used to jump it in to the bound), a scroll in moves it in by 0.9.
    AppState s;
    s.keys[1].t = {200.0, 0.0, 0.0};
    s.eye = framingEye(s);
    const double framed = glm::length(s.eye.t);
    ASSERT_GT(framed, kMaxEyeDistance);
    zoomEye(s, -1.0);
    EXPECT_EQ(glm::length(s.eye.t), framed);
    zoomEye(s, 1.0);
    EXPECT_NEAR(glm::length(s.eye.t), 0.9 * framed, 1e-9 * framed);
    // Near the other bound alike: an eye closer than kMinEyeDistance stays on a scroll in.
    s.eye.t = {0.0, 0.0, 1.0};
    zoomEye(s, 1.0);
    EXPECT_EQ(glm::length(s.eye.t), 1.0);
    zoomEye(s, -1.0);
    EXPECT_NEAR(glm::length(s.eye.t), 1.0 / 0.9, 1e-12);
}

}  // namespace
}  // namespace rotlab::sandbox

namespace rotlab::sandbox {
namespace {

MouseEvent routed(MouseEvent::Kind kind) {
    MouseEvent e;
    e.kind = kind;
    return e;
}

TEST(ArcballMouseRouter, PressOnAWidgetAndItsReleaseNeverReachTheArcball) {
    ArcballMouseRouter router;
    EXPECT_FALSE(router.accept(routed(MouseEvent::Kind::Press), /*widgetWantsMouse=*/true));
    EXPECT_FALSE(router.accept(routed(MouseEvent::Kind::Move), false));
    EXPECT_FALSE(router.accept(routed(MouseEvent::Kind::Release), false));
}

TEST(ArcballMouseRouter, ADragKeepsItsMovesAndReleaseEvenOverAWidget) {
    ArcballMouseRouter router;
    EXPECT_FALSE(router.accept(routed(MouseEvent::Kind::Move), false));  // no drag yet
    EXPECT_TRUE(router.accept(routed(MouseEvent::Kind::Press), false));
    EXPECT_TRUE(router.accept(routed(MouseEvent::Kind::Move), true));
    EXPECT_TRUE(router.accept(routed(MouseEvent::Kind::Release), true));
    EXPECT_FALSE(router.accept(routed(MouseEvent::Kind::Move), false));  // drag over
}

}  // namespace
}  // namespace rotlab::sandbox
