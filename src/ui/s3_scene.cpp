#include "ui/s3_scene.h"

#include "math/interpolation.h"
#include "math/spline.h"
#include "ui/keyframes.h"
#include "ui/pane_view.h"

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>

namespace rotlab::ui {

namespace {

S3Polyline projected(const std::vector<Quat>& path) {
    S3Polyline out;
    out.reserve(path.size());
    for (const Quat& q : path) out.push_back(stereographic(q));
    return out;
}

}  // namespace

S3Scene s3Scene(const AppState& state, int samples) {
    // The segment at T (with two keys, A and B): its keys, arcs and the other panes' paths.
    const KeySegment segment = keySegment(state, shownTime(state));
    const Quat a = state.keys[segment.index].r, b = state.keys[segment.index + 1].r;
    const int n = std::max(samples, 2);
    S3Scene s;
    s.nameA = keyName(segment.index);
    s.nameB = keyName(segment.index + 1);
    if (state.keys.size() > 2) s.nameQ = "Q(T)";
    s.keyA = stereographic(a);
    s.keyB = stereographic(b);
    s.minusA = stereographic(-a);
    s.minusB = stereographic(-b);
    // The time the panes show (a dragged key's own while it is dragged), so Q is the panes' object.
    const Quat q = paneQuatAt(state, shownTime(state));
    s.current = stereographic(q);
    s.minusCurrent = stereographic(-q);
    s.shortArc = projectedSlerpArc(a, b, PowerPath::Short, n);
    s.longArc = projectedSlerpArc(a, b, PowerPath::Long, n);
    s.longHighlighted = state.path == PowerPath::Long;
    // The panes' own rotations at T = i + t (with a spline scheme their channels follow it,
    // so the curves are not lerps between A and B), lifted to S³ starting at A's sign.
    const bool spline = state.keys.size() > 2 && state.scheme != SplineScheme::Slerp;
    const double start = static_cast<double>(segment.index);
    std::vector<Quat> matrix{a}, euler{a}, quat{a};
    for (int i = 1; i < n; ++i) {
        const double time = start + static_cast<double>(i) / (n - 1);
        // Where M(T) is singular (no nearest rotation) the path breaks: keep the previous.
        const std::optional<Quat> m = nearestRotation(paneMatrixAt(state, time).m);
        matrix.push_back(m ? *m : matrix.back());
        euler.push_back(paneEulerAt(state, time).q);
        if (spline) quat.push_back(paneQuatAt(state, time));
    }
    alignSigns(matrix);
    alignSigns(euler);
    s.matrixPath = projected(matrix);
    s.eulerPath = projected(euler);
    if (spline) s.splinePath = projected(quat);  // as paneQuatAt gives it: Q(T) is on it
    if (state.drag && state.drag->target != DragTarget::Eye &&
        state.drag->arcball.style() == DragStyle::Arcball) {
        const ArcballDrag& d = state.drag->arcball;
        const Vec3 c0 = d.constrainedV0(), c1 = d.constrainedV1();
        // Q(t) = [cos tφ, sin tφ n̂] with n̂ = ±(c0 × c1)/|…| (the mode's order): the
        // arcball's rotation at the point t of the arc from c0 to c1. At φ = π (c1 = −c0, the
        // hemisphere crossed exactly) the cross product has no direction: any n̂ ⟂ c0 is an
        // arc from c0 to c1, perpendicularTo(c0) is taken.
        const Vec3 cross = glm::cross(c0, c1);
        const double phi = std::atan2(glm::length(cross), glm::dot(c0, c1));
        Vec3 axis = glm::length(cross) > 1e-12 ? glm::normalize(cross) : perpendicularTo(c0);
        if (d.mode() == ArcballMode::Eye) axis = -axis;
        const Quat e = state.eye.r, key0 = state.drag->targetAtPress.r;
        std::vector<Quat> path;
        for (int i = 0; i < n; ++i) {
            const double t = static_cast<double>(i) / (n - 1);
            const Quat turn = Quat::fromScalarVector(std::cos(t * phi), std::sin(t * phi) * axis);
            path.push_back(normalize(e * turn * conjugate(e) * key0));
        }
        s.dragPath = projected(path);
    }
    return s;
}

ScreenCircle s3Circle(const Viewport& pane, double fontSize) {
    const double top = pane.y + std::min(13.0 * fontSize, 0.4 * pane.height);
    const double bottom = pane.y + pane.height - std::min(2.0 * fontSize, 0.1 * pane.height);
    const double radius = std::min(0.45 * (bottom - top), 0.42 * pane.width);
    return {{pane.x + 0.5 * pane.width, 0.5 * (top + bottom)}, std::max(radius, 1.0)};
}

Vec2 s3Pixel(const ScreenCircle& c, const Quat& view, const Vec3& p) {
    const Vec3 q = rotate(view, p);
    return c.center + c.radius * Vec2{q.x, -q.y};
}

void beginS3Drag(AppState& state, const Viewport& pane, const Vec2& pixel) {
    state.s3Drag = ArcballDrag(s3Circle(pane, state.fontSize), ArcballMode::Object);
    state.s3Drag->begin(pixel);
    state.s3ViewAtPress = state.s3View;
}

void moveS3Drag(AppState& state, const Vec2& pixel) {
    if (!state.s3Drag) return;
    state.s3Drag->drag(pixel);
    state.s3View = normalize(state.s3Drag->rotation() * state.s3ViewAtPress);
}

void endS3Drag(AppState& state) { state.s3Drag.reset(); }

}  // namespace rotlab::ui
