#include "sandbox/euler_view.h"

#include "sandbox/keyframes.h"
#include "sandbox/pane_view.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <glm/geometric.hpp>
#include <numbers>

namespace rotlab::sandbox {
namespace {

Quat aboutAxis(int axis, double angle) {
    Vec3 e{0.0};
    e[axis] = 1.0;
    return fromAxisAngle(e, angle);
}

Vec3 unit(int axis) {
    Vec3 e{0.0};
    e[axis] = 1.0;
    return e;
}

}  // namespace

EulerReadout eulerReadout(const AppState& state, const KeyCurves& curves) {
    EulerReadout r;
    const double time = shownTime(state);
    r.lerp = paneEulerAt(state, curves, time);
    const double a2 = r.lerp.angles[1];
    r.singular = singularMiddleAngle(state.euler.order, a2);
    r.distance = std::abs(a2 - r.singular);
    r.locked = toEuler(r.lerp.q, state.euler).gimbalLock;
    r.nearLock = r.distance < kNearLockDegrees * std::numbers::pi / 180.0;
    // Within T's segment [t_i, t_{i+1}] (the readout's rate is the segment's): e is linear in
    // u = (T − t_i)/(t_{i+1} − t_i), so ‖de/dT‖ = ‖e_{i+1} − e_i‖ / (t_{i+1} − t_i).
    const std::size_t segment = keySegment(state, time).index;
    const double segmentStart = keyTime(state, segment), segmentEnd = keyTime(state, segment + 1);
    r.angleRate = glm::length(r.lerp.b.angles - r.lerp.a.angles) / (segmentEnd - segmentStart);
    // [t_i, t_{i+1}] ∩ [T − h, T + h]: h a small fraction of the segment (a recording's are ms).
    const double h = 1e-4 * (segmentEnd - segmentStart);
    const double lo = std::max(segmentStart, time - h), hi = std::min(segmentEnd, time + h);
    if (hi > lo) {
        const EulerLerp eLo = paneEulerAt(state, curves, lo), eHi = paneEulerAt(state, curves, hi);
        r.omega = angleBetween(normalize(eLo.q), normalize(eHi.q)) / (hi - lo);
        // Catmull-Rom's angles do not move at a constant rate: ‖de/dT‖ by the same difference.
        if (state.scheme != SplineScheme::Slerp) r.angleRate = glm::length(eHi.angles - eLo.angles) / (hi - lo);
    }
    if (r.omega > 1e-9) r.ratio = r.angleRate / r.omega;
    return r;
}

std::array<GimbalRing, 3> gimbalRings(EulerConvention c, const Vec3& angles, bool nearLock) {
    // Outermost first: (turn index) in the gimbal's nesting.
    const std::array<int, 3> turns = c.frame == EulerFrame::Intrinsic ? std::array<int, 3>{0, 1, 2}
                                                                        : std::array<int, 3>{2, 1, 0};
    std::array<GimbalRing, 3> rings;
    Quat frame{1, 0, 0, 0};
    for (int n = 0; n < 3; ++n) {
        const int turn = turns[static_cast<std::size_t>(n)];
        const int axis = eulerAxis(c.order, turn);
        frame = frame * aboutAxis(axis, angles[turn]);
        GimbalRing& ring = rings[static_cast<std::size_t>(n)];
        ring.frame = toMat3(frame);
        ring.turn = turn;
        ring.axis = axis;
        ring.highlighted = nearLock && turn != 1;
    }
    return rings;
}

Vec3 ringAxis(const GimbalRing& ring) { return ring.frame * unit(ring.axis); }

Vec3 lostAxis(EulerConvention c, const Vec3& angles) {
    const std::array<GimbalRing, 3> rings = gimbalRings(c, angles, false);
    // The outer and middle ring's axes span the turns still available at the lock (the inner
    // one's axis falls onto the outer's); their normal is the lost one.
    const Vec3 n = glm::cross(ringAxis(rings[0]), ringAxis(rings[1]));
    const double len = glm::length(n);
    return len > 0.0 ? n / len : Vec3{0.0};
}

std::string lostAxisText(EulerConvention c, const Vec3& angles) {
    const Vec3 n = lostAxis(c, angles);
    char text[64];
    auto z = [](double v) { return std::abs(v) < 5e-3 ? 0.0 : v; };
    std::snprintf(text, sizeof text, "lost axis (%.2f, %.2f, %.2f)", z(n.x), z(n.y), z(n.z));
    return text;
}

TurnStep turnsOneByOne(EulerConvention c, const Vec3& angles, double step) {
    TurnStep t;
    step = std::clamp(step, 0.0, 3.0);
    t.current = std::min(3, static_cast<int>(std::floor(step)));
    Quat q{1, 0, 0, 0};
    for (int turn = 0; turn < 3; ++turn) {
        const int axis = eulerAxis(c.order, turn);
        // Intrinsic: turn about the moving axis, q ← q R(e); extrinsic: about the fixed
        // axis, q ← R(e) q.
        const Vec3 worldAxis = c.frame == EulerFrame::Intrinsic ? rotate(q, unit(axis)) : unit(axis);
        const double fraction = std::clamp(step - turn, 0.0, 1.0);
        const Quat part = aboutAxis(axis, fraction * angles[turn]);
        const Quat full = aboutAxis(axis, angles[turn]);
        if (turn == t.current) {
            t.axis = worldAxis;
            t.rotation = c.frame == EulerFrame::Intrinsic ? q * part : part * q;
        }
        q = c.frame == EulerFrame::Intrinsic ? q * full : full * q;
        t.after[static_cast<std::size_t>(turn)] = q;
    }
    if (t.current == 3) t.rotation = q;
    return t;
}

}  // namespace rotlab::sandbox
