#include "sandbox/formulas.h"

#include "sandbox/pane_view.h"

#include <cmath>
#include <cstdio>
#include <glm/geometric.hpp>
#include <numbers>

namespace rotlab::sandbox {

namespace {

constexpr double kDegrees = 180.0 / std::numbers::pi;

// What "%.3f" would print as "-0.000" is 0.
double noNegativeZero(double v) { return std::abs(v) < 5e-4 ? 0.0 : v; }

DragProductTerms productOf(const Rbt& a, bool objectEye, const Quat& q, const Rbt& o) {
    DragProductTerms t;
    t.a = a;
    t.rule = objectEye ? "T(O) R(E)" : "R(E)";
    t.q = Rbt::fromRotation(q);
    t.aInverse = inverse(t.a);
    t.o = o;
    t.aq = t.a * t.q;
    t.aqaInverse = t.aq * t.aInverse;
    t.result = t.aqaInverse * t.o;
    return t;
}

}  // namespace

ProductTerms productTerms(const Quat& q1, const Quat& q2) {
    ProductTerms p;
    p.q1 = q1;
    p.q2 = q2;
    const Vec3 v1 = q1.vec(), v2 = q2.vec();
    p.w1w2 = q1.w * q2.w;
    p.v1DotV2 = glm::dot(v1, v2);
    p.w1v2 = q1.w * v2;
    p.w2v1 = q2.w * v1;
    p.v1CrossV2 = glm::cross(v1, v2);
    p.product = q1 * q2;
    return p;
}

FormulaTerms formulaTerms(const AppState& state, const KeyCurves& curves) {
    FormulaTerms f;
    f.q = paneQuatAt(state, curves, shownTime(state));
    f.qMatrix = toMat3(f.q);
    f.keyProduct = productTerms(state.keys[0].r, state.keys[1].r);
    f.qInverse = inverse(f.q);
    f.c[trailAxis(state)] = kTrailAxisLength;
    f.cBySandwich = rotate(f.q, f.c);
    f.cByMatrix = rotateByMatrix(f.q, f.c);
    f.keyShown = state.target;
    f.keyIndex = state.selectedKey;
    f.key = currentTargetRbt(state);
    f.keyMatrix = f.key.matrix();
    f.keyInverse = inverse(f.key);
    f.keysComposed = state.keys[0] * state.keys[1];
    if (state.drag) {
        const ActiveDrag& d = *state.drag;
        f.drag = productOf(d.auxiliaryFrame, d.target != DragTarget::Eye && d.frame == ArcballFrame::ObjectEye,
                           d.arcball.rotation(), d.targetAtPress);
        f.dragInProgress = true;
    } else if (state.lastDrag && state.lastDrag->frames) {
        const LastDrag::Frames& frames = *state.lastDrag->frames;
        f.drag = productOf(frames.auxiliaryFrame, frames.objectEye, state.lastDrag->quat, frames.targetAtPress);
    }
    return f;
}

void toggleFormulas(AppState& state, const Layout& layout) {
    const bool inspectorOnScreen =
        state.inspector == InspectorVisibility::Shown && (!layout.inspectorDrawer || state.drawerOpen);
    if (state.showFormulas && inspectorOnScreen) {
        state.showFormulas = false;
        return;
    }
    state.showFormulas = true;
    state.scrollToFormulas = true;
    state.inspector = InspectorVisibility::Shown;
    state.drawerOpen = true;  // where the inspector is a drawer, open it
}

UnitQuatReading unitQuatReading(const Quat& q) {
    UnitQuatReading r;
    const double s = vectorLength(q.vec());
    r.hasAxis = s > 0.0;
    if (r.hasAxis) r.axis = q.vec() / s;
    r.theta = 2.0 * std::atan2(s, q.w);
    r.norm = norm(q);
    const double half = 0.5 * r.theta * kDegrees;
    char text[96];
    r.formula = "q = [cos θ/2, â sin θ/2], |q| = 1";
    std::snprintf(text, sizeof text, "θ %.1f°: [cos %.1f°, â sin %.1f°]", 2.0 * half, half, half);
    r.values = text;
    std::snprintf(text, sizeof text, "|q| = %.6f", r.norm);
    r.normText = text;
    return r;
}

LiftReading liftReading(const ScreenCircle& circle, const Vec2& pixel) {
    LiftReading r;
    r.pixel = pixel;
    r.center = circle.center;
    r.radius = circle.radius;
    r.v = lift(circle, pixel);
    r.x = (pixel.x - circle.center.x) / circle.radius;
    r.y = (circle.center.y - pixel.y) / circle.radius;
    const double r2 = r.x * r.x + r.y * r.y;
    r.onRim = !(r2 < 1.0) || r.v.z == 0.0;
    r.z = r.onRim ? 0.0 : std::sqrt(1.0 - r2);
    char text[96];
    std::snprintf(text, sizeof text, "p (%.0f, %.0f) px", pixel.x, pixel.y);
    r.pixelText = text;
    if (r.onRim) {
        std::snprintf(text, sizeof text, "x %.3f y %.3f: the rim, z 0", noNegativeZero(r.x), noNegativeZero(r.y));
    } else {
        std::snprintf(text, sizeof text, "x %.3f y %.3f z %.3f", noNegativeZero(r.x), noNegativeZero(r.y), r.z);
    }
    r.liftText = text;
    return r;
}

}  // namespace rotlab::sandbox
