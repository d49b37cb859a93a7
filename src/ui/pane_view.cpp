#include "ui/pane_view.h"

#include "math/interpolation.h"
#include "ui/keyframes.h"

#include <algorithm>
#include <cmath>
#include <glm/ext/matrix_clip_space.hpp>
#include <glm/geometric.hpp>
#include <glm/matrix.hpp>
#include <numbers>

namespace rotlab::ui {

std::string_view paneTitle(PaneKind pane) {
    switch (pane) {
        case PaneKind::MatrixLerp: return "Matrix lerp";
        case PaneKind::EulerLerp: return "Euler lerp";
        case PaneKind::QuatPower: return "Quaternion power";
    }
    return "";
}

std::string paneShortTitle(PaneKind pane, const AppState& state) {
    switch (pane) {
        case PaneKind::MatrixLerp: return "Matrix lerp";
        case PaneKind::EulerLerp:
            return std::string(state.euler.frame == EulerFrame::Extrinsic ? "Euler (ext. " : "Euler (") +
                   std::string(toString(state.euler.order)) + ")";
        case PaneKind::QuatPower: return "Quaternion";
    }
    return "";
}

std::string paneTitle(PaneKind pane, const AppState& state) {
    // With more than two keys and a spline scheme, each pane says what it interpolates with:
    // the matrix entries and the Euler angles per channel by Catmull-Rom, the quaternion by
    // the scheme itself (piecewise slerp keeps the two-key names).
    const bool spline = state.keys.size() > 2 && state.scheme != SplineScheme::Slerp;
    switch (pane) {
        case PaneKind::MatrixLerp:
            return spline ? "Matrix entries, Catmull-Rom" : std::string(paneTitle(pane));
        case PaneKind::EulerLerp:
            return (spline ? "Euler angles, Catmull-Rom (" : "Euler lerp (") + toString(state.euler) + ")";
        case PaneKind::QuatPower:
            return spline ? "Quaternion " + std::string(toString(state.scheme)) : std::string(paneTitle(pane));
    }
    return std::string(paneTitle(pane));
}

PaneCamera paneCamera(const Rbt& eye, const Viewport& vp) {
    const double aspect = std::max(vp.width, 1.0) / std::max(vp.height, 1.0);
    // A portrait pane keeps kFieldOfViewRadians across its width: widen the vertical field of view.
    const double halfTan = std::tan(0.5 * kFieldOfViewRadians);
    const double fovy = aspect >= 1.0 ? kFieldOfViewRadians : 2.0 * std::atan(halfTan / aspect);
    PaneCamera camera;
    camera.view = inverse(eye).matrix();
    camera.projection = glm::perspective(fovy, aspect, kNearPlane, kFarPlane);
    return camera;
}

ArcballSetup arcballSetup(const AppState& state) {
    ArcballSetup setup;
    const bool movingEye = state.target == DragTarget::Eye;
    setup.mode = movingEye ? ArcballMode::Eye : ArcballMode::Object;
    if (!movingEye && state.frame == ArcballFrame::ObjectEye) {
        // Sphere on the object, A = T(O) R(E).
        const Rbt& key = currentTargetRbt(state);
        setup.centerWorld = key.t;
        setup.radius = kObjectSphereRadius;
        setup.auxiliaryFrame = makeMixedFrame(key, state.eye);
    } else {
        // World-eye, and the eye itself: sphere at the world origin, A = R(E).
        setup.centerWorld = Vec3{0.0};
        setup.radius = kWorldSphereRadius;
        setup.auxiliaryFrame = Rbt::fromRotation(state.eye.r);
    }
    return setup;
}

bool arcballFrameApplies(const AppState& state) { return state.target != DragTarget::Eye; }

Mat3 constraintFrame(const AppState& state, ConstraintAxes axes) {
    if (axes != ConstraintAxes::Object) return Mat3(1.0);
    const Quat eyeInverse = conjugate(state.eye.r);
    if (state.target == DragTarget::Eye) return toMat3(eyeInverse);
    return toMat3(normalize(eyeInverse * currentTargetRbt(state).r));
}

AxisConstraint dragConstraint(const AppState& state, bool shift, bool ctrl) {
    const ConstraintAxes axes = ctrl ? ConstraintAxes::Object : shift ? ConstraintAxes::Eye : state.constraintAxes;
    if (axes == ConstraintAxes::Free) return AxisConstraint::free();
    const Mat3 frame = constraintFrame(state, axes);
    switch (state.constraintPick) {
        case ConstraintPick::Nearest: break;
        case ConstraintPick::X: return AxisConstraint::fixed(frame[0]);
        case ConstraintPick::Y: return AxisConstraint::fixed(frame[1]);
        case ConstraintPick::Z: return AxisConstraint::fixed(frame[2]);
    }
    return AxisConstraint::nearestOf(frame);
}

std::optional<ScreenCircle> arcballCircle(const AppState& state, const Viewport& vp) {
    const ArcballSetup setup = arcballSetup(state);
    const PaneCamera camera = paneCamera(state.eye, vp);
    return screenCircle(setup.centerWorld, setup.radius, camera.view, camera.projection, vp);
}

std::vector<Vec3> dragArc(const ArcballDrag& drag, int points) {
    const Vec3 c0 = drag.constrainedV0(), c1 = drag.constrainedV1();
    const Vec3 cross = glm::cross(c0, c1);
    Vec3 axis{0.0};
    double psi = 0.0;
    if (drag.axis()) {
        axis = *drag.axis();
        psi = std::atan2(glm::dot(axis, cross), glm::dot(c0, c1));
    } else {
        const double sine = glm::length(cross);
        if (!(sine > 1e-12)) return {};
        axis = cross / sine;
        psi = std::atan2(sine, glm::dot(c0, c1));
    }
    if (!(std::abs(psi) > 1e-9) || points < 2) return {};
    std::vector<Vec3> arc;
    arc.reserve(static_cast<std::size_t>(points));
    for (int i = 0; i < points; ++i) {
        const double t = static_cast<double>(i) / (points - 1);
        arc.push_back(rotate(fromAxisAngle(axis, t * psi), c0));
    }
    return arc;
}

double shownTime(const AppState& state) {
    if (state.drag && state.drag->target == DragTarget::Key) {
        return clampTime(state, static_cast<double>(state.drag->key));
    }
    return clampTime(state, state.time);
}

Rbt& targetRbt(AppState& state, DragTarget target, std::size_t key) {
    if (target == DragTarget::Eye) return state.eye;
    return state.keys[std::min(key, state.keys.size() - 1)];
}

const Rbt& targetRbt(const AppState& state, DragTarget target, std::size_t key) {
    return targetRbt(const_cast<AppState&>(state), target, key);
}

const Rbt& currentTargetRbt(const AppState& state) {
    return targetRbt(state, state.target, state.selectedKey);
}

namespace {

bool sameKeys(const std::vector<Rbt>& a, const std::vector<Rbt>& b) {
    if (a.size() != b.size()) return false;
    for (std::size_t i = 0; i < a.size(); ++i)
        if (a[i].t != b[i].t || !(a[i].r == b[i].r)) return false;
    return true;
}

}  // namespace

const KeyCurves& keyCurves(const AppState& state) {
    KeyCurves& c = state.curves;
    const bool timed = hasKeyTimes(state);
    if (c.built && c.scheme == state.scheme && c.euler == state.euler && sameKeys(c.keys, state.keys) &&
        (timed ? c.times == state.keyTimes : c.times.empty()))
        return c;
    c = KeyCurves{};
    c.keys = state.keys;
    if (timed) c.times = state.keyTimes;
    c.scheme = state.scheme;
    c.euler = state.euler;
    std::vector<Quat> rotations;
    rotations.reserve(state.keys.size());
    for (const Rbt& key : state.keys) {
        rotations.push_back(key.r);
        c.matrices.push_back(toMat3(key.r));
        c.angles.push_back(toEuler(key.r, state.euler));
        c.eulerAngles.push_back(c.angles.back().angles);
        c.translations.push_back(key.t);
    }
    c.quat = makeQuatSpline(rotations, state.scheme, c.times);
    c.built = true;
    return c;
}

MatrixLerp paneMatrixAt(const AppState& state, double time) {
    const KeySegment s = keySegment(state, time);
    if (state.scheme == SplineScheme::Slerp) {
        return lerpMatrix(state.keys[s.index].r, state.keys[s.index + 1].r, s.u);
    }
    MatrixLerp out;
    const KeyCurves& c = keyCurves(state);
    out.m = catmullRomPiecewise<Mat3>(c.matrices, clampTime(state, time), c.times);
    out.det = glm::determinant(out.m);
    out.orthogonalityError = orthogonalityError(out.m);
    return out;
}

EulerLerp paneEulerAt(const AppState& state, double time) {
    const KeySegment s = keySegment(state, time);
    if (state.scheme == SplineScheme::Slerp) {
        return lerpEuler(state.keys[s.index].r, state.keys[s.index + 1].r, s.u, state.euler);
    }
    const KeyCurves& c = keyCurves(state);
    EulerLerp out;
    out.a = c.angles[s.index];
    out.b = c.angles[s.index + 1];
    out.angles = catmullRomPiecewise<Vec3>(c.eulerAngles, clampTime(state, time), c.times);
    out.q = fromEuler(out.angles, state.euler);
    return out;
}

Quat paneQuatAt(const AppState& state, double time) {
    if (state.scheme == SplineScheme::Slerp) {
        const KeySegment s = keySegment(state, time);
        return slerp(state.keys[s.index].r, state.keys[s.index + 1].r, s.u, state.path);
    }
    return evaluate(keyCurves(state).quat, clampTime(state, time));
}

Vec3 paneTranslationAt(const AppState& state, double time) {
    if (state.scheme == SplineScheme::Slerp) {
        const KeySegment s = keySegment(state, time);
        return (1.0 - s.u) * state.keys[s.index].t + s.u * state.keys[s.index + 1].t;
    }
    const KeyCurves& c = keyCurves(state);
    return catmullRomPiecewise<Vec3>(c.translations, clampTime(state, time), c.times);
}

Mat3 paneRotationPart(const AppState& state, PaneKind pane, double time) {
    switch (pane) {
        case PaneKind::MatrixLerp: return paneMatrixAt(state, time).m;
        case PaneKind::EulerLerp: return toMat3(paneEulerAt(state, time).q);
        case PaneKind::QuatPower: break;
    }
    return toMat3(paneQuatAt(state, time));
}

Mat4 paneObjectMatrix(const AppState& state, PaneKind pane, double time) {
    Mat4 m(paneRotationPart(state, pane, time));
    m[3] = glm::dvec4(paneTranslationAt(state, time), 1.0);
    return m;
}

AxisAngle quatPaneAxisAngle(const AppState& state, double time) {
    const Quat q = paneQuatAt(state, time);
    const Quat followed = state.keys.front().r.w < 0.0 ? -q : q;  // q(0) = R_a, started at w ≥ 0
    const double s = glm::length(followed.vec());
    AxisAngle aa;
    if (!(s > 0.0)) {
        aa.hasAxis = false;
        aa.angle = followed.w >= 0.0 ? 0.0 : 2.0 * std::numbers::pi;
        return aa;
    }
    aa.axis = followed.vec() / s;
    aa.angle = 2.0 * std::atan2(s, followed.w);
    return aa;
}

int trailAxis(const AppState& state) {
    // The transition R_a⁻¹ R_b in A's own frame turns about â; the axis e_i with the smallest
    // |e_i · â| sweeps the widest circle.
    const AxisAngle aa = toAxisAngle(normalize(inverse(state.keys.front().r) * state.keys.back().r));
    if (!aa.hasAxis) return 0;
    int best = 0;
    for (int i = 1; i < 3; ++i) {
        if (std::abs(aa.axis[i]) < std::abs(aa.axis[best])) best = i;
    }
    return best;
}

int timelineSamples(const AppState& state, int perTwoKeys) {
    // At most kMaxTimelineSamples: a recording's thousands of keys are drawn at the frame budget.
    const std::size_t segments = std::max<std::size_t>(state.keys.size(), 2) - 1;
    if (segments == 1) return perTwoKeys;
    return std::max(perTwoKeys, static_cast<int>(std::min<std::size_t>(16 * segments, kMaxTimelineSamples)));
}

std::vector<Vec3> paneTrail(const AppState& state, PaneKind pane, int samples) {
    const int n = std::max(timelineSamples(state, samples), 2);
    const double end = endTime(state);
    Vec3 tip{0.0};
    tip[trailAxis(state)] = kTrailAxisLength;
    std::vector<Vec3> points;
    points.reserve(static_cast<std::size_t>(n));
    for (int i = 0; i < n; ++i) {
        const double time = end * static_cast<double>(i) / (n - 1);
        const Mat4 m = paneObjectMatrix(state, pane, time);
        points.emplace_back(m * glm::dvec4(tip, 1.0));
    }
    return points;
}

std::vector<std::optional<double>> angularAcceleration(const SpeedCurve& curve, double step) {
    std::vector<std::optional<double>> out(curve.velocity.size() + 1);
    for (std::size_t j = 1; j < curve.velocity.size(); ++j) {
        if (curve.velocity[j] && curve.velocity[j - 1])
            out[j] = glm::length(*curve.velocity[j] - *curve.velocity[j - 1]) / step;
    }
    return out;
}

double accelerationPlotScale(double accelerationPeak, double speedPeak, double step) {
    constexpr double kNoiseFloor = 1e-6;  // of ω_peak / ΔT
    constexpr double kSmallest = 1e-12;   // rad per unit time², when ω itself is 0
    return std::max({1.1 * accelerationPeak, kNoiseFloor * speedPeak / step, kSmallest});
}

std::optional<Quat> nearestRotation(const Mat3& m) {
    if (!(glm::determinant(m) > 1e-12)) return std::nullopt;
    Mat3 r = m;
    // Newton's iteration for the polar factor converges quadratically for det > 0.
    for (int i = 0; i < 30; ++i) {
        const Mat3 next = 0.5 * (r + glm::transpose(glm::inverse(r)));
        double change = 0.0;
        for (int c = 0; c < 3; ++c)
            for (int k = 0; k < 3; ++k) change = std::max(change, std::abs(next[c][k] - r[c][k]));
        r = next;
        if (change < 1e-15) break;
    }
    try {
        return fromMat3(r);
    } catch (const MathError&) {
        return std::nullopt;
    }
}

SpeedCurve angularSpeedCurve(const AppState& state, PaneKind pane, int samples) {
    const int n = std::max(timelineSamples(state, samples), 1);
    const double step = endTime(state) / n;
    SpeedCurve curve;
    auto rotationAt = [&](double alpha) -> std::optional<Quat> {
        if (pane == PaneKind::MatrixLerp) {
            const Mat3 m = paneRotationPart(state, pane, alpha);
            std::optional<Quat> r = nearestRotation(m);
            const double det = glm::determinant(m);
            if (!r && (!curve.undefinedAlpha || det < curve.undefinedDet)) {
                curve.undefinedAlpha = alpha;
                curve.undefinedDet = det;
            }
            return r;
        }
        if (pane == PaneKind::EulerLerp) return paneEulerAt(state, alpha).q;
        return paneQuatAt(state, alpha);
    };
    curve.omega.assign(static_cast<std::size_t>(n), std::nullopt);
    curve.velocity.assign(static_cast<std::size_t>(n), std::nullopt);
    std::optional<Quat> previous = rotationAt(0.0);
    for (int i = 0; i < n; ++i) {
        const std::optional<Quat> next = rotationAt((i + 1) * step);
        if (previous && next) {
            const double omega = angleBetween(normalize(*previous), normalize(*next)) / step;
            curve.omega[static_cast<std::size_t>(i)] = omega;
            Quat d = normalize(*next) * conjugate(normalize(*previous));
            if (d.w < 0.0) d = -d;  // the short way, as angleBetween
            const double s = glm::length(d.vec());
            curve.velocity[static_cast<std::size_t>(i)] = s > 0.0 ? Vec3(d.vec() / s * omega) : Vec3{0.0};
        }
        previous = next;
    }
    return curve;
}

}  // namespace rotlab::ui
