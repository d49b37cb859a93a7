#include "sandbox/pane_view.h"

#include "math/enum_names.h"
#include "math/interpolation.h"
#include "math/power.h"
#include "sandbox/keyframes.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <glm/common.hpp>
#include <glm/ext/matrix_clip_space.hpp>
#include <glm/geometric.hpp>
#include <glm/matrix.hpp>
#include <numbers>

namespace rotlab::sandbox {

namespace {
constexpr EnumNames<PaneKind, 3> kPaneTitles{
    {{PaneKind::MatrixLerp, "Matrix lerp"}, {PaneKind::EulerLerp, "Euler lerp"}, {PaneKind::QuatPower, "Quaternion power"}}};
}  // namespace

std::string_view paneTitle(PaneKind pane) { return nameOf(kPaneTitles, pane, ""); }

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

ConstraintAxes activeConstraintAxes(const AppState& state, bool shift, bool ctrl) {
    if (state.drag) return state.drag->constraintAxes;
    return ctrl ? ConstraintAxes::Object : shift ? ConstraintAxes::Eye : state.constraintAxes;
}

DragReadout dragReadout(const LastDrag& d) {
    DragReadout r;
    r.constrained = d.axis.has_value();
    r.from = r.constrained ? d.c0 : d.v0;
    r.to = r.constrained ? d.c1 : d.v1;
    r.phi = std::acos(std::clamp(glm::dot(r.from, r.to), -1.0, 1.0));
    r.theta = 2.0 * r.phi;
    return r;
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

Rbt framingEye(const AppState& state) {
    Vec3 lo = state.keys.front().t, hi = lo;  // a state holds at least two keys
    for (const Rbt& key : state.keys) {
        lo = glm::min(lo, key.t);
        hi = glm::max(hi, key.t);
    }
    const Vec3 centre = 0.5 * (lo + hi);
    double radius = 0.0;
    for (const Rbt& key : state.keys) radius = std::max(radius, glm::length(key.t - centre));
    radius += kTrailAxisLength;
    const double distance = 1.15 * radius / std::sin(0.5 * kFieldOfViewRadians);
    const Vec3 back = rotate(state.eye.r, Vec3{0.0, 0.0, 1.0});  // the eye looks down its −z
    return Rbt{centre + distance * back, state.eye.r};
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
        return keyTime(state, std::min(state.drag->key, state.keys.size() - 1));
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

MatrixLerp paneMatrixAt(const AppState& state, const KeyCurves& c, double time) {
    const KeySegment s = keySegment(state, time);
    if (state.scheme == SplineScheme::Slerp) {
        return lerpMatrix(state.keys[s.index].r, state.keys[s.index + 1].r, s.u);
    }
    MatrixLerp out;
    out.m = catmullRomPiecewise<Mat3>(c.matrices, clampTime(state, time), c.times);
    out.det = glm::determinant(out.m);
    out.orthogonalityError = orthogonalityError(out.m);
    return out;
}

EulerLerp paneEulerAt(const AppState& state, const KeyCurves& c, double time) {
    const KeySegment s = keySegment(state, time);
    if (state.scheme == SplineScheme::Slerp) {
        return lerpEuler(state.keys[s.index].r, state.keys[s.index + 1].r, s.u, state.euler);
    }
    EulerLerp out;
    out.a = c.angles[s.index];
    out.b = c.angles[s.index + 1];
    out.angles = catmullRomPiecewise<Vec3>(c.eulerAngles, clampTime(state, time), c.times);
    out.q = fromEuler(out.angles, state.euler);
    return out;
}

Quat paneQuatAt(const AppState& state, const KeyCurves& c, double time) {
    if (state.scheme == SplineScheme::Slerp) {
        const KeySegment s = keySegment(state, time);
        return slerp(state.keys[s.index].r, state.keys[s.index + 1].r, s.u, state.path);
    }
    return evaluate(c.quat, clampTime(state, time));
}

Vec3 paneTranslationAt(const AppState& state, const KeyCurves& c, double time) {
    if (state.scheme == SplineScheme::Slerp) {
        const KeySegment s = keySegment(state, time);
        return (1.0 - s.u) * state.keys[s.index].t + s.u * state.keys[s.index + 1].t;
    }
    return catmullRomPiecewise<Vec3>(c.translations, clampTime(state, time), c.times);
}

Mat3 paneRotationPart(const AppState& state, const KeyCurves& curves, PaneKind pane, double time) {
    switch (pane) {
        case PaneKind::MatrixLerp: return paneMatrixAt(state, curves, time).m;
        case PaneKind::EulerLerp: return toMat3(paneEulerAt(state, curves, time).q);
        case PaneKind::QuatPower: break;
    }
    return toMat3(paneQuatAt(state, curves, time));
}

Mat4 paneObjectMatrix(const AppState& state, const KeyCurves& curves, PaneKind pane, double time) {
    Mat4 m(paneRotationPart(state, curves, pane, time));
    m[3] = glm::dvec4(paneTranslationAt(state, curves, time), 1.0);
    return m;
}

AxisAngle quatPaneAxisAngle(const AppState& state, const KeyCurves& curves, double time) {
    const Quat q = paneQuatAt(state, curves, time);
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

namespace {

constexpr double kDegrees = 180.0 / std::numbers::pi;

// printf into a std::string (the readouts' lines are short).
template <typename... Args>
std::string format(const char* pattern, Args... args) {
    char text[160];
    std::snprintf(text, sizeof text, pattern, args...);
    return text;
}

// What "%.3f" would print as "-0.000" is 0: signs shown are signs that matter.
double noNegativeZero(double v, double halfUlp) { return std::abs(v) < halfUlp ? 0.0 : v; }

}  // namespace

QuatPowerReadout quatPowerReadout(const AppState& state, const KeyCurves& curves) {
    QuatPowerReadout r;
    const double time = shownTime(state);
    const KeySegment segment = keySegment(state, time);
    r.segment = segment.index;
    r.u = segment.u;
    const Quat& from = state.keys[segment.index].r;
    const Quat& to = state.keys[segment.index + 1].r;
    r.transition = normalize(to * inverse(from));
    r.powered = poweredRepresentative(r.transition, state.path);
    r.negated = r.powered != r.transition;
    r.vLength = glm::length(r.powered.vec());
    r.theta = 2.0 * std::atan2(r.vLength, r.powered.w);
    r.power = pow(r.powered, r.u);
    r.q = paneQuatAt(state, curves, time);
    // At a key's time, q is that key or its antipode bit for bit (math/power.h's slerp).
    if (const std::size_t k = keyAtOrBefore(state, time); time == keyTime(state, k)) {
        if (r.q == -state.keys[k].r && !(r.q == state.keys[k].r)) r.antipodeOfKey = k;
    }

    const bool two = state.keys.size() == 2;
    const char* t = two ? "α" : "u";
    const std::string from_ = two ? "R_a" : "c_" + std::to_string(segment.index);
    const std::string to_ = two ? "R_b" : "c_" + std::to_string(segment.index + 1);
    if (two) {
        r.formula = "q(α) = (R_b R_a⁻¹)^α R_a";
    } else {
        r.formula = hasKeyTimes(state) ? "q(T) = (c_{i+1} c_i⁻¹)^u c_i, u = (T − t_i)/(t_{i+1} − t_i)"
                                       : "q(T) = (c_{i+1} c_i⁻¹)^u c_i, u = T − i";
    }
    r.transitionName = "T = " + to_ + " " + from_ + "⁻¹";
    r.thetaFormula = r.negated ? "θ of −T = 2·atan2(|v|, w)" : "θ = 2·atan2(|v|, w)";
    r.thetaValues = format("= 2·atan2(%.3f, %.3f) = %.1f°", r.vLength, noNegativeZero(r.powered.w, 5e-4),
                           r.theta * kDegrees);
    const std::string base = r.negated ? "(−T)" : "T";
    r.powerFormula = format("%s^%s = [cos(%sθ/2), â sin(%sθ/2)]", base.c_str(), t, t, t);
    const double half = 0.5 * r.u * r.theta * kDegrees;
    r.powerValues = format("%sθ %.1f°: [cos %.1f°, â sin %.1f°]", t, 2.0 * half, half, half);
    // The two ways: the short one turns θ ≤ 180°, the long one 360° − θ the other way; at
    // the exact flip both turn 180°, about +â and −â.
    const Quat shortWay = poweredRepresentative(r.transition, PowerPath::Short);
    const double shortAngle = 2.0 * std::atan2(glm::length(shortWay.vec()), shortWay.w) * kDegrees;
    r.flip = r.transition.w == 0.0;
    r.shortWay = format(r.flip ? "short %.1f° +â" : "short %.1f°", shortAngle);
    r.longWay = format(r.flip ? "long %.1f° −â (P)" : "long %.1f° (P)", 360.0 - shortAngle);
    r.shortWayCompact = format("short %.1f°", shortAngle);
    r.longWayCompact = format("long %.1f°", 360.0 - shortAngle);
    if (state.path == PowerPath::Long) {
        r.poweredLine = r.flip      ? "powers −T (flip: about −â), long:"
                        : r.negated ? "powers −T (w ≤ 0), long:"
                                    : "powers T (w ≤ 0), long:";
    } else {
        r.poweredLine = r.flip      ? "powers T (flip: about +â), short:"
                        : r.negated ? "powers −T (w ≥ 0), short:"
                                    : "powers T (w ≥ 0), short:";
    }
    if (r.antipodeOfKey) {
        const std::size_t k = *r.antipodeOfKey;
        const std::string name = keyName(k);
        const std::string at = hasKeyTimes(state) ? format("%.6g s", keyTime(state, k)) : format("%zu", k);
        r.antipode = "q(" + at + ") = −" + name + ": the same rotation as " + name;
        // The pane reads q's angle along the path (quatPaneAxisAngle); the key's own reading
        // (the inspector's) is the same rotation about the opposite axis when they differ.
        const double paneAngle = quatPaneAxisAngle(state, curves, time).angle * kDegrees;
        const double keyAngle = toAxisAngle(state.keys[k].r).angle * kDegrees;
        r.antipodeAngle = std::abs(paneAngle - keyAngle) < 0.05
                              ? format("θ %.1f°, as %s's", paneAngle, name.c_str())
                              : format("θ %.1f° about â = %s's %.1f° about −â", paneAngle, name.c_str(), keyAngle);
    }
    return r;
}

std::string deviationText(double deviation) {
    if (deviation > kRotationMatrixTolerance && deviation < 5e-5) return format("%.1e", deviation);
    return format("%.4f", deviation);
}

std::string determinantText(double det) {
    const double off = det - 1.0;
    if (std::abs(off) > kRotationMatrixTolerance && std::abs(off) < 5e-5)
        return format(off < 0.0 ? "1 − %.1e" : "1 + %.1e", std::abs(off));
    return format("% .4f", noNegativeZero(det, 5e-5));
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

int timelineSamples(const AppState& state, int perTwoKeys, std::size_t cap) {
    const std::size_t segments = std::max<std::size_t>(state.keys.size(), 2) - 1;
    if (segments == 1) return perTwoKeys;
    return std::max(perTwoKeys, static_cast<int>(std::min<std::size_t>(16 * segments, cap)));
}

std::vector<Vec3> paneTrail(const AppState& state, const KeyCurves& curves, PaneKind pane, int samples) {
    const int n = std::max(timelineSamples(state, samples, kMaxTrailSamples), 2);
    const double end = endTime(state);
    Vec3 tip{0.0};
    tip[trailAxis(state)] = kTrailAxisLength;
    std::vector<Vec3> points;
    points.reserve(static_cast<std::size_t>(n));
    for (int i = 0; i < n; ++i) {
        const double time = end * static_cast<double>(i) / (n - 1);
        const Mat4 m = paneObjectMatrix(state, curves, pane, time);
        points.emplace_back(m * glm::dvec4(tip, 1.0));
    }
    return points;
}

std::vector<KeyDot> keyDots(const AppState& state, const Viewport& vp, double cellPixels) {
    std::vector<KeyDot> dots;
    const std::size_t n = state.keys.size();
    if (n <= 2) return dots;
    const PaneCamera camera = paneCamera(state.eye, vp);
    Vec3 tip{0.0};
    tip[trailAxis(state)] = kTrailAxisLength;
    const double cell = std::max(cellPixels, 1.0);
    const auto columns = static_cast<std::size_t>(std::ceil(vp.width / cell)) + 1;
    const auto rows = static_cast<std::size_t>(std::ceil(vp.height / cell)) + 1;
    std::vector<bool> taken(columns * rows, false);
    const std::size_t selected = std::min(state.selectedKey, n - 1);
    const std::size_t stride = (n + kMaxKeyDotKeys - 1) / kMaxKeyDotKeys;
    const auto dotOf = [&](std::size_t k) {
        const Rbt& key = state.keys[k];
        const std::optional<Vec2> seen =
            windowPixel(camera.view * glm::dvec4(key.t + rotate(key.r, tip), 1.0), camera.projection, vp);
        if (!seen) return;  // at or behind the eye
        const Vec2 pixel = *seen;
        const double cx = (pixel.x - vp.x) / cell, cy = (pixel.y - vp.y) / cell;
        if (k != selected) {
            if (!(cx >= 0.0 && cy >= 0.0 && cx < static_cast<double>(columns) && cy < static_cast<double>(rows))) {
                return;  // off the pane: nothing drawn there
            }
            const std::size_t index = static_cast<std::size_t>(cy) * columns + static_cast<std::size_t>(cx);
            if (taken[index]) return;
            taken[index] = true;
        }
        dots.push_back({pixel, k, k == selected});
    };
    for (std::size_t k = 0; k < n; k += stride) dotOf(k);
    if (selected % stride != 0) dotOf(selected);
    return dots;
}

std::string_view matrixFormulaText(const AppState& state) {
    if (state.keys.size() == 2) return "M = (1−α) R_A + α R_B";
    return state.scheme == SplineScheme::Slerp ? "M = (1−u) R_i + u R_{i+1}" : "M: Catmull-Rom on each entry";
}

std::string_view eulerFormulaText(const AppState& state) {
    if (state.keys.size() == 2) return "e = (1−α) e_A + α e_B  (deg)";
    return state.scheme == SplineScheme::Slerp ? "e = (1−u) e_i + u e_{i+1}  (deg)" : "e: Catmull-Rom on each angle (deg)";
}

std::string_view splineFormulaText(const AppState& state) {
    return state.scheme == SplineScheme::Squad ? "squad = slerp(q_c, q_s, 2u(1−u))"
                                               : "Bézier c_i, c_i⁺, c_{i+1}⁻, c_{i+1} (slerps)";
}

std::size_t accelerationSampleCount(std::size_t keyCount) {
    const std::size_t segments = std::max<std::size_t>(keyCount, 2) - 1;
    return std::min(segments * ((64 + segments - 1) / segments) + 1, kMaxAccelerationSamples + 1);
}

double niceAxisTop(double value) {
    if (!(value > 1e-12)) return 1e-12;
    const double decade = std::pow(10.0, std::floor(std::log10(value)));
    for (const double step : {1.0, 2.0, 5.0, 10.0}) {
        if (step * decade >= value * (1.0 - 1e-12)) return step * decade;
    }
    return 10.0 * decade;
}

namespace {

double largestAcceleration(const QuatSpline& spline, std::size_t count, std::vector<double>* times,
                           std::vector<double>* magnitude) {
    double peak = 0.0;
    for (const SplineSample& s : sampleEvenly(spline, count)) {
        const double a = glm::length(s.angularAcceleration);
        peak = std::max(peak, a);
        if (times) times->push_back(s.t);
        if (magnitude) magnitude->push_back(a);
    }
    return peak;
}

}  // namespace

const AccelerationPlot* accelerationPlotStandIn(const AppState& state) {
    static const AccelerationPlot kNone{};
    if (state.keys.size() < 3) return &kNone;
    // While a key is dragged the keys change every frame: no |ω⃗′| (three splines' samples a
    // frame would not fit the frame budget); it returns at the release.
    static const AccelerationPlot kDragging = [] {
        AccelerationPlot p;
        p.pending = true;
        return p;
    }();
    if (state.drag && state.drag->target != DragTarget::Eye) return &kDragging;
    return nullptr;
}

AccelerationPlot accelerationPlot(const AppState& state) {
    if (const AccelerationPlot* standIn = accelerationPlotStandIn(state)) return *standIn;
    AccelerationPlot plot;
    const std::size_t count = accelerationSampleCount(state.keys.size());
    std::vector<Quat> rotations;
    for (const Rbt& key : state.keys) rotations.push_back(key.r);
    // The state's own scheme at the keys' times (the quaternion pane's spline, paneQuatAt).
    const std::vector<double> times = hasKeyTimes(state) ? state.keyTimes : std::vector<double>{};
    const QuatSpline spline = makeQuatSpline(rotations, state.scheme, times);
    plot.peak = largestAcceleration(spline, count, &plot.times, &plot.magnitude);
    // The shared axis: the two schemes whose |ω⃗′| is finite, on the same keys.
    double finitePeak = 0.0;
    for (const SplineScheme scheme : {SplineScheme::CatmullRom, SplineScheme::Squad}) {
        finitePeak = std::max(finitePeak, scheme == state.scheme
                                              ? plot.peak
                                              : largestAcceleration(makeQuatSpline(rotations, scheme, times), count,
                                                                    nullptr, nullptr));
    }
    plot.axis = niceAxisTop(finitePeak);
    if (state.scheme == SplineScheme::Slerp) {
        // ω⃗_i = 2 log(T_i^±) / (t_{i+1} − t_i): segment i turns by it at a constant rate.
        const auto velocity = [&](std::size_t i) {
            const Quat t = normalize(state.keys[i + 1].r * conjugate(state.keys[i].r));
            return 2.0 * quatLog(poweredRepresentative(t, state.path)).vec() / (keyTime(state, i + 1) - keyTime(state, i));
        };
        plot.shortestSegment = shortestKeySpacing(state);
        for (std::size_t k = 1; k + 1 < state.keys.size(); ++k) {
            plot.jumps.push_back({k, glm::length(velocity(k) - velocity(k - 1))});
            if (plot.jumps.back().jump > plot.jumps[plot.largestJump].jump) plot.largestJump = plot.jumps.size() - 1;
        }
    }
    return plot;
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

SpeedCurve angularSpeedCurve(const AppState& state, const KeyCurves& curves, PaneKind pane, int samples) {
    const int n = std::max(timelineSamples(state, samples), 1);
    const double step = endTime(state) / n;
    SpeedCurve curve;
    auto rotationAt = [&](double alpha) -> std::optional<Quat> {
        if (pane == PaneKind::MatrixLerp) {
            const Mat3 m = paneRotationPart(state, curves, pane, alpha);
            std::optional<Quat> r = nearestRotation(m);
            const double det = glm::determinant(m);
            if (!r && (!curve.undefinedAlpha || det < curve.undefinedDet)) {
                curve.undefinedAlpha = alpha;
                curve.undefinedDet = det;
            }
            return r;
        }
        if (pane == PaneKind::EulerLerp) return paneEulerAt(state, curves, alpha).q;
        return paneQuatAt(state, curves, alpha);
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

}  // namespace rotlab::sandbox
