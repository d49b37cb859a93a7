// The drag styles, axis constraints and the S³ view through the window's own input path
// (applyInput → applyMouseEvent): the style and constraint the state names reach the arcball,
// Shift/Ctrl at the press constrain one drag, and a drag in the S³ view turns the view, not a key.
#include "sandbox/frame_input.h"
#include "sandbox/input.h"
#include "sandbox/layout.h"
#include "sandbox/pane_view.h"
#include "sandbox/s3_view.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>
#include <numbers>

namespace rotlab::sandbox {
namespace {

// Named apart from input_test.cpp's kWindow, event, dragInput and quatPane (other parameters):
// the unity build compiles both files as one.
const Vec2 kWindowSize{1600.0, 900.0};

MouseEvent mouseAt(MouseEvent::Kind kind, Vec2 position, bool shift = false, bool ctrl = false) {
    MouseEvent e;
    e.kind = kind;
    e.position = position;
    e.shift = shift;
    e.ctrl = ctrl;
    return e;
}

// Press at path[0] (with the modifiers), a move to each later point; released if `release`.
FrameInput dragPath(const std::vector<Vec2>& path, bool shift = false, bool ctrl = false, bool release = true) {
    FrameInput input;
    input.dtSeconds = 0.0;
    input.windowSize = kWindowSize;
    input.mouse.push_back(mouseAt(MouseEvent::Kind::Press, path.front(), shift, ctrl));
    for (std::size_t i = 1; i < path.size(); ++i) input.mouse.push_back(mouseAt(MouseEvent::Kind::Move, path[i]));
    if (release) input.mouse.push_back(mouseAt(MouseEvent::Kind::Release, path.back()));
    return input;
}

Viewport quatPaneOf(const AppState& s) {
    return computeLayout(kWindowSize, s.fontSize, s.inspector).panes[paneIndex(PaneKind::QuatPower)];
}

ScreenCircle circleOf(const AppState& s) { return *arcballCircle(s, quatPaneOf(s)); }

std::vector<Vec2> loopAround(const Vec2& centre, double radius, int n) {
    std::vector<Vec2> loop;
    for (int i = 0; i <= n; ++i) {
        const double t = 2.0 * std::numbers::pi * (i % n) / n;
        loop.push_back(centre + radius * Vec2{std::cos(t), -std::sin(t)});
    }
    return loop;
}

TEST(DragStyleInput, TrackballLoopInTheWindowLeavesWhatCalcComposes) {
    AppState s;
    s.frame = ArcballFrame::WorldEye;  // A = R(E): the key turns by A Q A⁻¹
    s.dragStyle = DragStyle::Trackball;
    const ScreenCircle c = circleOf(s);
    const std::vector<Vec2> loop = loopAround(c.center + Vec2{10, -5}, 0.4 * c.radius, 200);
    const Rbt before = s.keys[1];
    applyInput(s, dragPath(loop, false, false, /*release=*/false));
    ASSERT_TRUE(s.drag);
    EXPECT_TRUE(s.drag->arcball.loopClosed());
    const DragPathResult expected =
        composeDragPath(c, loop, ArcballMode::Object, DragStyle::Trackball, AxisConstraint::free());
    EXPECT_EQ(s.drag->arcball.rotation(), expected.rotation);  // one function for both
    EXPECT_GT(std::abs(expected.residualAngle), 0.05);
    // The key turned by the residual: A Q A⁻¹ applied to its rotation.
    const Quat turn = normalize(s.eye.r * expected.rotation * conjugate(s.eye.r));
    const Quat want = normalize(turn * before.r);
    EXPECT_NEAR(std::abs(dot(s.keys[1].r, want)), 1.0, 1e-12);
}

TEST(DragStyleInput, ArcballLoopInTheWindowLeavesNoTurn) {
    AppState s;
    const ScreenCircle c = circleOf(s);
    applyInput(s, dragPath(loopAround(c.center, 0.4 * c.radius, 120), false, false, false));
    ASSERT_TRUE(s.drag);
    EXPECT_EQ(s.drag->arcball.rotation(), Quat::identity());
}

TEST(DragStyleInput, ShiftAtThePressConstrainsToTheNearestEyeAxis) {
    AppState s;
    const ScreenCircle c = circleOf(s);
    // Sideways from the centre: a turn about the eye's y.
    applyInput(s, dragPath({c.center, c.center + Vec2{30, 2}, c.center + Vec2{60, 25}}, /*shift=*/true, false, false));
    ASSERT_TRUE(s.drag && s.drag->arcball.axis());
    EXPECT_EQ(*s.drag->arcball.axis(), Vec3(0, 1, 0));
    const Quat q = s.drag->arcball.rotation();
    EXPECT_LE(std::hypot(q.x, q.z), 1e-15);
    // Without Shift (and the toolbar's "free"), the same drag is unconstrained.
    AppState free;
    applyInput(free, dragPath({c.center, c.center + Vec2{30, 2}, c.center + Vec2{60, 25}}, false, false, false));
    ASSERT_TRUE(free.drag);
    EXPECT_FALSE(free.drag->arcball.axis());
}

TEST(DragStyleInput, TheOverlaysArcOfAConstrainedDragRunsOnTheConstraintCircleFromC0ToC1) {
    AppState s;
    const ScreenCircle c = circleOf(s);
    // Up and to the right, Shift: constrained to the eye's y (the nearest axis), so v0, v1 are
    // off the plane ⟂ y and the unconstrained arc v0 → v1 would leave it.
    const std::vector<Vec2> path{c.center + Vec2{-20, -50}, c.center + Vec2{10, -52}, c.center + Vec2{70, -40}};
    applyInput(s, dragPath(path, /*shift=*/true, false, false));
    ASSERT_TRUE(s.drag && s.drag->arcball.axis());
    const ArcballDrag& d = s.drag->arcball;
    const Vec3 axis = *d.axis();
    ASSERT_GT(std::abs(glm::dot(d.v0(), axis)), 0.2) << "v0 is off the constraint plane";
    const std::vector<Vec3> arc = dragArc(d, 49);
    ASSERT_EQ(arc.size(), 49u);
    EXPECT_LE(glm::length(arc.front() - d.constrainedV0()), 1e-12);
    EXPECT_LE(glm::length(arc.back() - d.constrainedV1()), 1e-12);
    for (const Vec3& v : arc) {
        EXPECT_LE(std::abs(glm::dot(v, axis)), 1e-12) << "on the constraint's great circle";
        EXPECT_NEAR(glm::length(v), 1.0, 1e-12);
    }
    // Its angle is the one the rotation turns by, halved: θ = 2 ∠(c0, c1).
    const double psi = std::acos(std::clamp(glm::dot(arc.front(), arc.back()), -1.0, 1.0));
    EXPECT_NEAR(2.0 * psi, 2.0 * std::acos(std::clamp(d.rotation().w, -1.0, 1.0)), 1e-9);
    // Free, the arc is v0 → v1 itself.
    AppState free;
    applyInput(free, dragPath(path, false, false, false));
    const std::vector<Vec3> freeArc = dragArc(free.drag->arcball, 49);
    ASSERT_EQ(freeArc.size(), 49u);
    EXPECT_LE(glm::length(freeArc.front() - free.drag->arcball.v0()), 1e-12);
    EXPECT_LE(glm::length(freeArc.back() - free.drag->arcball.v1()), 1e-12);
}

TEST(DragStyleInput, AConstrainedDragsReadoutGivesTheAppliedTurnFromC0AndC1NotTheFreeOne) {
    AppState s;
    const ScreenCircle c = circleOf(s);
    const std::vector<Vec2> path{c.center + Vec2{-20, -50}, c.center + Vec2{10, -52}, c.center + Vec2{70, -40}};
    applyInput(s, dragPath(path, /*shift=*/true, false, false));
    ASSERT_TRUE(s.drag && s.drag->arcball.axis() && s.lastDrag);
    const ArcballDrag& d = s.drag->arcball;
    const LastDrag& last = *s.lastDrag;
    ASSERT_TRUE(last.axis);
    EXPECT_EQ(*last.axis, *d.axis());
    EXPECT_EQ(last.c0, d.constrainedV0());
    EXPECT_EQ(last.c1, d.constrainedV1());
    const DragReadout r = dragReadout(last);
    EXPECT_TRUE(r.constrained);
    // θ = 2φ is the angle of the Q applied: 2 acos(w) of the constrained rotation.
    const double applied = 2.0 * std::acos(std::clamp(d.rotation().w, -1.0, 1.0));
    EXPECT_NEAR(r.theta, applied, 1e-9);
    const double freeTheta = 2.0 * std::acos(std::clamp(glm::dot(d.v0(), d.v1()), -1.0, 1.0));
    EXPECT_GT(std::abs(freeTheta - applied), 0.5 / 180.0 * std::numbers::pi) << "the free v0, v1 would misread it";
    // Free: v0, v1 themselves.
    AppState free;
    applyInput(free, dragPath(path, false, false, false));
    const DragReadout f = dragReadout(*free.lastDrag);
    EXPECT_FALSE(f.constrained);
    EXPECT_EQ(f.from, free.drag->arcball.v0());
    EXPECT_NEAR(f.theta, 2.0 * std::acos(std::clamp(free.drag->arcball.rotation().w, -1.0, 1.0)), 1e-9);
}

TEST(DragStyleInput, TheAxisBoxFollowsShiftAndCtrlAndTheDragInProgress) {
    AppState s;
    EXPECT_EQ(activeConstraintAxes(s, false, false), ConstraintAxes::Free);
    EXPECT_EQ(activeConstraintAxes(s, true, false), ConstraintAxes::Eye);
    EXPECT_EQ(activeConstraintAxes(s, false, true), ConstraintAxes::Object);
    s.constraintAxes = ConstraintAxes::Object;
    EXPECT_EQ(activeConstraintAxes(s, false, false), ConstraintAxes::Object);
    s.constraintAxes = ConstraintAxes::Free;
    // Pressed with Shift, the drag keeps its axes after Shift is let go.
    const ScreenCircle c = circleOf(s);
    applyInput(s, dragPath({c.center, c.center + Vec2{30, 2}, c.center + Vec2{60, 25}}, /*shift=*/true, false, false));
    ASSERT_TRUE(s.drag);
    EXPECT_EQ(activeConstraintAxes(s, false, false), ConstraintAxes::Eye);
}

TEST(DragStyleInput, CtrlConstrainsToTheObjectsOwnAxesInEyeCoordinates) {
    AppState s;
    s.constraintPick = ConstraintPick::Y;
    const ScreenCircle c = circleOf(s);
    applyInput(s, dragPath({c.center, c.center + Vec2{40, 0}}, false, /*ctrl=*/true, false));
    ASSERT_TRUE(s.drag && s.drag->arcball.axis());
    // Key B's y axis, in eye coordinates: R(E)⁻¹ R(B) ŷ.
    const Vec3 expected = rotate(conjugate(s.eye.r) * s.keys[1].r, {0, 1, 0});
    EXPECT_LE(glm::length(*s.drag->arcball.axis() - expected), 1e-12);
}

TEST(DragStyleInput, DragInTheS3ViewTurnsTheViewNotAKey) {
    AppState s;
    s.showS3 = true;
    const Rbt before = s.keys[1];
    const Quat view0 = s.s3View;
    const ScreenCircle c = s3Circle(quatPaneOf(s), s.fontSize);
    applyInput(s, dragPath({c.center, c.center + Vec2{0.5 * c.radius, 0}}));
    EXPECT_EQ(s.keys[1].r, before.r);
    EXPECT_FALSE(s.drag);
    EXPECT_FALSE(s.s3Drag);
    // Half the radius sideways: φ = 30°, the view turned 60° about the eye's y, on the left.
    const Quat turn{std::cos(std::numbers::pi / 6), 0.0, std::sin(std::numbers::pi / 6), 0.0};
    const Quat expected = turn * view0;
    EXPECT_NEAR(s.s3View.w, expected.w, 1e-12);
    EXPECT_NEAR(s.s3View.x, expected.x, 1e-12);
    EXPECT_NEAR(s.s3View.y, expected.y, 1e-12);
    EXPECT_NEAR(s.s3View.z, expected.z, 1e-12);
}

TEST(S3View, DragAcrossTheHemisphereCarriesTheKeyToItsAntipode) {
    // Key B dragged in the matrix pane from its circle's left rim to its right rim through the
    // centre: φ = π, θ = 2φ = 360°, the rotation is B again but the quaternion is −B. The S³
    // view's drag path runs from B to −B, through the outside of the ball.
    AppState s;
    s.showS3 = true;
    const Layout layout = computeLayout(kWindowSize, s.fontSize, s.inspector);
    const ScreenCircle c = *arcballCircle(s, layout.panes[paneIndex(PaneKind::MatrixLerp)]);
    const Quat b0 = s.keys[1].r;
    std::vector<Vec2> path;
    for (int i = 0; i <= 40; ++i) path.push_back(c.center + Vec2{c.radius * (-1.0 + i / 20.0), 0.0});
    applyInput(s, dragPath(path, false, false, /*release=*/false));
    ASSERT_TRUE(s.drag);
    EXPECT_LE(std::abs(dot(s.keys[1].r, -b0) - 1.0), 1e-12);  // −B: the same rotation
    const S3View scene = buildS3View(s);
    ASSERT_EQ(scene.dragPath.size(), static_cast<std::size_t>(kS3ArcSamples));
    // Compared as quaternions (the projection stretches errors by 1/(1 + w)² near −1).
    const Quat first = inverseStereographic(*scene.dragPath.front());
    const Quat last = inverseStereographic(*scene.dragPath.back());
    EXPECT_NEAR(dot(first, b0), 1.0, 1e-12);
    EXPECT_NEAR(dot(last, -b0), 1.0, 1e-12);
    double farthest = 0.0;
    for (const auto& p : scene.dragPath) farthest = std::max(farthest, p ? glm::length(*p) : 1e9);
    EXPECT_GT(farthest, 1.0);
}

TEST(S3View, CurrentQuaternionIsTheDraggedKeyWhileAKeyIsDragged) {
    // While key B is dragged every pane shows it at T = 1 (shownTime): so does the S³ view's
    // Q, not slerp at state.time = ½; key A's drag shows T = 0.
    for (const std::size_t key : {std::size_t{1}, std::size_t{0}}) {
        AppState s;
        s.target = DragTarget::Key;
        s.selectedKey = key;
        s.time = 0.5;
        const Layout layout = computeLayout(kWindowSize, s.fontSize, s.inspector);
        const ScreenCircle c = *arcballCircle(s, layout.panes[paneIndex(PaneKind::MatrixLerp)]);
        applyInput(s, dragPath({c.center, c.center + Vec2{0.4 * c.radius, 0.1 * c.radius}}, false, false,
                                /*release=*/false));
        ASSERT_TRUE(s.drag);
        const Quat dragged = s.keys[key].r;
        const Quat shown = inverseStereographic(*buildS3View(s).current);
        EXPECT_NEAR(std::abs(dot(shown, dragged)), 1.0, 1e-12) << "Q is the dragged key";
        // Released, the view is back at T.
        FrameInput release;
        release.dtSeconds = 0.0;
        release.mouse.push_back(mouseAt(MouseEvent::Kind::Release, c.center));
        applyInput(s, release);
        ASSERT_FALSE(s.drag);
        const Quat atTime = slerp(s.keys[0].r, s.keys[1].r, 0.5, s.path);
        EXPECT_NEAR(dot(inverseStereographic(*buildS3View(s).current), atTime), 1.0, 1e-12);
    }
}

TEST(S3View, NamesTheSegmentsOwnKeysAndQOfTWithMoreThanTwoKeys) {
    AppState s;  // two keys: A, B and Q(α), as the notes write them
    EXPECT_EQ(buildS3View(s).nameA, "A");
    EXPECT_EQ(buildS3View(s).nameB, "B");
    EXPECT_EQ(buildS3View(s).nameQ, "Q(α)");
    for (int i = 0; i < 3; ++i) {
        s.keys.push_back(Rbt::fromRotation(fromAxisAngle({0.0, 1.0, 0.0}, 0.4 * (i + 1))));
    }
    s.time = 2.5;  // the third segment, keys C and D: its arcs are drawn between them
    const S3View scene = buildS3View(s);
    EXPECT_EQ(scene.nameA, "C");
    EXPECT_EQ(scene.nameB, "D");
    EXPECT_EQ(scene.nameQ, "Q(T)");
    EXPECT_NEAR(std::abs(dot(inverseStereographic(*scene.keyA), s.keys[2].r)), 1.0, 1e-12);
}

TEST(S3View, WithASplineSchemeTheDrawnQuaternionCurveIsThePanesAndQOfTIsOnIt) {
    AppState s;
    for (int i = 0; i < 3; ++i) {
        s.keys.push_back(Rbt::fromRotation(fromAxisAngle({0.3 * i, 1.0, -0.5}, 0.7 * (i + 1))));
    }
    s.time = 2.25;  // sample 24 of 96 on the third segment
    EXPECT_TRUE(buildS3View(s).splinePath.empty()) << "piecewise slerp's way is the short arc";
    for (const SplineScheme scheme : {SplineScheme::CatmullRom, SplineScheme::Squad}) {
        s.scheme = scheme;
        const S3View scene = buildS3View(s);
        ASSERT_EQ(scene.splinePath.size(), static_cast<std::size_t>(kS3ArcSamples));
        EXPECT_NEAR(glm::length(*scene.splinePath[24] - *scene.current), 0.0, 1e-12) << "Q(T) is on it";
        EXPECT_NEAR(glm::length(*scene.splinePath[0] - *scene.keyA), 0.0, 1e-12) << "from key C";
        // The matrix and Euler curves follow their panes' Catmull-Rom channels too.
        const Quat m = *nearestRotation(paneMatrixAt(s, 2.25).m);
        EXPECT_NEAR(std::abs(dot(inverseStereographic(*scene.matrixPath[24]), m)), 1.0, 1e-12);
        const Quat e = paneEulerAt(s, 2.25).q;
        EXPECT_NEAR(std::abs(dot(inverseStereographic(*scene.eulerPath[24]), e)), 1.0, 1e-12);
        // It is the pane's curve, not the slerp arc between the keys: they part in between.
        double apart = 0.0;
        for (std::size_t k = 0; k < scene.splinePath.size(); ++k) {
            apart = std::max(apart, glm::length(*scene.splinePath[k] - *scene.shortArc[k]));
        }
        EXPECT_GT(apart, 1e-3);
    }
}

TEST(S3View, WithTwoKeysThePanesPathsAreTheLerpsBetweenTheKeys) {
    AppState s;  // the default keys: the matrix and Euler curves as the notes define them
    const S3View scene = buildS3View(s);
    const Quat a = s.keys[0].r, b = s.keys[1].r;
    for (const std::size_t k : {std::size_t{10}, std::size_t{48}, std::size_t{80}}) {
        const double t = static_cast<double>(k) / (kS3ArcSamples - 1);
        const Quat m = *nearestRotation(lerpMatrix(a, b, t).m);
        const Quat e = lerpEuler(a, b, t, s.euler).q;
        EXPECT_NEAR(std::abs(dot(inverseStereographic(*scene.matrixPath[k]), m)), 1.0, 1e-12);
        EXPECT_NEAR(std::abs(dot(inverseStereographic(*scene.eulerPath[k]), e)), 1.0, 1e-12);
    }
}

TEST(S3View, ShortArcInsideTheBallLongArcThroughTheOutside) {
    AppState s;
    s.keys[0].r = Quat::identity();
    s.keys[1].r = fromAxisAngle({0, 1, 0}, 170.0 * std::numbers::pi / 180.0);
    const S3View scene = buildS3View(s);
    double shortMax = 0.0, longMax = 0.0;
    for (const auto& p : scene.shortArc) shortMax = std::max(shortMax, glm::length(*p));
    for (const auto& p : scene.longArc) longMax = std::max(longMax, glm::length(*p));
    EXPECT_LT(shortMax, 1.0);
    EXPECT_GT(longMax, 1.0);
    EXPECT_FALSE(scene.longHighlighted);
    s.path = PowerPath::Long;
    EXPECT_TRUE(buildS3View(s).longHighlighted);
    // Q(α) and −Q(α) are inversions of each other.
    const Vec3 p = *scene.current, m = *scene.minusCurrent;
    EXPECT_LE(glm::length(m + p / glm::dot(p, p)), 1e-12);
    // Every path starts at A's image (the centre) and the short arc ends at B's.
    EXPECT_LE(glm::length(*scene.matrixPath.front()), 1e-15);
    EXPECT_LE(glm::length(*scene.eulerPath.front()), 1e-15);
    EXPECT_LE(glm::length(*scene.shortArc.back() - *scene.keyB), 1e-12);
}

}  // namespace
}  // namespace rotlab::sandbox
