// What each pane shows, as pure functions of the state: its eye camera, the arcball's sphere
// and screen circle, the object at α by the pane's method, the trail of one axis tip and the
// angular-speed curve. The frame draws these and the tests check them, so both agree.
#pragma once

#include "math/arcball.h"
#include "math/interpolation.h"
#include "math/rbt.h"
#include "sandbox/app_state.h"
#include "sandbox/key_curves.h"
#include "sandbox/keyframes.h"

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace rotlab::sandbox {

// The eye's perspective: a 28° field of view across the pane's shorter side (narrow, so the
// object fills a tall pane).
inline constexpr double kFieldOfViewRadians = 28.0 * 3.14159265358979323846 / 180.0;
inline constexpr double kNearPlane = 0.05;
inline constexpr double kFarPlane = 200.0;
// The arcball sphere's radius: around the object (object-eye) and around the world origin
// (world-eye, and the eye orbiting the origin).
inline constexpr double kObjectSphereRadius = 1.0;
inline constexpr double kWorldSphereRadius = 1.6;
// The trail follows the tip of this long an axis of the object's triad.
inline constexpr double kTrailAxisLength = 1.0;
inline constexpr int kTrailSamples = 65;
inline constexpr int kSpeedSamples = 64;

std::string_view paneTitle(PaneKind pane);  // "Matrix lerp", "Euler lerp", ...
// The title a pane shows: the Euler pane names its convention, "Euler lerp (intrinsic XYZ)";
// with more than two keys and a spline scheme, what each pane interpolates with
// ("Matrix entries, Catmull-Rom", "Quaternion squad").
std::string paneTitle(PaneKind pane, const AppState& state);
// The title for a pane too narrow for paneTitle even shrunk (a projector font): the method and
// the Euler convention's order, "Matrix lerp", "Euler (XYZ)", "Euler (ext. XYZ)", "Quaternion".
std::string paneShortTitle(PaneKind pane, const AppState& state);

struct PaneCamera {
    Mat4 view{1.0};        // world → eye: E⁻¹
    Mat4 projection{1.0};  // eye → clip: perspective, aspect = viewport width / height
};
// view = E⁻¹ (the eye Rbt's inverse matrix), projection = perspective(fovy, w/h) where fovy
// makes kFieldOfViewRadians span the pane's shorter side.
PaneCamera paneCamera(const Rbt& eye, const Viewport& paneViewport);

// The eye that frames the whole trajectory (key F): R(E) kept, the eye moved back along its
// own z axis from the centre c of the keys' positions' bounding box to the distance
// d = 1.15 r / sin(fov/2) at which the sphere of radius r = max_k |t_k − c| + kTrailAxisLength
// (every key's object and trail tip) fits across the pane's shorter side.
Rbt framingEye(const AppState& state);

// The arcball for the current target and frame (the notes' frames):
//   target key, object-eye:  sphere on the key's origin, A = T(O) R(E), ArcballMode::Object
//   target key, world-eye:   sphere at the world origin, A = R(E),     ArcballMode::Object
//   target eye:              sphere at the world origin, A = R(E),     ArcballMode::Eye
//                            (the swapped order: the eye orbits the origin)
struct ArcballSetup {
    Vec3 centerWorld{0.0};
    double radius = kObjectSphereRadius;
    ArcballMode mode = ArcballMode::Object;
    Rbt auxiliaryFrame;  // A in "do Q to O wrt A"
};
ArcballSetup arcballSetup(const AppState& state);
// Whether the object-eye / world-eye choice changes the drag: only when a key is the target
// (the eye always orbits the origin with the swapped order). The toolbar greys it otherwise.
bool arcballFrameApplies(const AppState& state);
// The axis constraint of a drag pressed now (Shoemake): Ctrl → the object's axes, Shift → the
// eye's, else state.constraintAxes; then state.constraintPick (nearest, or x, y, z of them).
// The axes in eye coordinates: the eye's are e_x, e_y, e_z; an object's the columns of
// R(E)⁻¹ R(O) (for the eye target, the world's: R(E)⁻¹).
AxisConstraint dragConstraint(const AppState& state, bool shift, bool ctrl);
// The axis set a drag pressed with these keys uses: Ctrl → Object, Shift → Eye, else
// state.constraintAxes; while a drag is in progress, the one it was pressed with. The axis box
// shows this, so it follows the keys.
ConstraintAxes activeConstraintAxes(const AppState& state, bool shift, bool ctrl);
// The inspector's drag readout: the ends the applied turn carries (c0, c1 when the drag was
// constrained, else v0, v1), their angle φ = acos(from·to) and θ = 2φ, the angle Q turns by.
struct DragReadout {
    Vec3 from{0.0, 0.0, 1.0}, to{0.0, 0.0, 1.0};
    double phi = 0.0, theta = 0.0;  // radians
    bool constrained = false;
};
DragReadout dragReadout(const LastDrag& drag);
// The constraint's axis set as the columns of a frame in eye coordinates (see above).
Mat3 constraintFrame(const AppState& state, ConstraintAxes axes);

// The sphere's screen circle in this pane: math's screenCircle(centre, radius, E⁻¹, P, vp).
std::optional<ScreenCircle> arcballCircle(const AppState& state, const Viewport& paneViewport);

// The great-circle arc the overlay draws for a drag, from c0 to c1, the ends its rotation
// carries (v0, v1 free; constrained, their projections onto the plane ⟂ the axis, so the arc
// runs along the constraint's circle): `points` points v(t) = R(n̂, tψ) c0, t = i/(points−1),
// with n̂ ψ the turn from c0 to c1 (constrained: about the axis, ψ = atan2(n̂·(c0×c1), c0·c1);
// free: n̂ = (c0×c1)/|c0×c1|, ψ = φ). Empty when the ends meet, or are antipodal with no
// constraint (no single arc).
std::vector<Vec3> dragArc(const ArcballDrag& drag, int points);

// The time T every pane shows: t_k (keyTime) while key k is dragged (each pane then shows the
// dragged key itself, solid, so the cube follows the mouse at any T; with two keys α = 0 for A,
// 1 for B), else state.time clamped to [0, endTime].
double shownTime(const AppState& state);

// The Rbt a drag with this target moves: keys[key] (clamped to the last key) or the eye.
Rbt& targetRbt(AppState& state, DragTarget target, std::size_t key);
const Rbt& targetRbt(const AppState& state, DragTarget target, std::size_t key);
// The Rbt a drag pressed now would move: the selected key or the eye.
const Rbt& currentTargetRbt(const AppState& state);

// The evaluators from here on read the keys' curves `curves`, which are the state's own
// (KeyCurveCache::curves or buildKeyCurves of the same state: sandbox/key_curves.h). Each has a
// form without them, which builds them for that one call (O(N) keys under Catmull-Rom and
// squad), for a caller that evaluates once; one that samples holds the curves.

// Each pane's interpolant at time T on segment i = keys i, i+1 at u = T − i (two keys: α = T).
// state.scheme == Slerp (piecewise):
//   matrix:  (1−u) R(c_i) + u R(c_{i+1});  Euler: the lerp of the Euler angles, recomposed;
//   quat:    (R_{i+1} R_i⁻¹)^u R_i along state.path;  translation: (1−u) t_i + u t_{i+1}.
// Catmull-Rom or squad: the quaternion by that spline (math/spline.h, short way: state.path
// does not apply), the matrix entries, Euler angles and translations each by Catmull-Rom
// (catmullRomPiecewise).
MatrixLerp paneMatrixAt(const AppState& state, const KeyCurves& curves, double time);
EulerLerp paneEulerAt(const AppState& state, const KeyCurves& curves, double time);
Quat paneQuatAt(const AppState& state, const KeyCurves& curves, double time);
Vec3 paneTranslationAt(const AppState& state, const KeyCurves& curves, double time);
inline MatrixLerp paneMatrixAt(const AppState& state, double time) {
    return paneMatrixAt(state, buildKeyCurves(state), time);
}
inline EulerLerp paneEulerAt(const AppState& state, double time) {
    return paneEulerAt(state, buildKeyCurves(state), time);
}
inline Quat paneQuatAt(const AppState& state, double time) { return paneQuatAt(state, buildKeyCurves(state), time); }
inline Vec3 paneTranslationAt(const AppState& state, double time) {
    return paneTranslationAt(state, buildKeyCurves(state), time);
}

// The pane's rotation part at T (a 3x3 that is not a rotation for matrix lerp):
//   MatrixLerp: paneMatrixAt;  EulerLerp: R(paneEulerAt);  QuatPower: R(paneQuatAt).
Mat3 paneRotationPart(const AppState& state, const KeyCurves& curves, PaneKind pane, double time);
// T(paneTranslationAt) with paneRotationPart as the 3x3 block.
Mat4 paneObjectMatrix(const AppState& state, const KeyCurves& curves, PaneKind pane, double time);
inline Mat3 paneRotationPart(const AppState& state, PaneKind pane, double time) {
    return paneRotationPart(state, buildKeyCurves(state), pane, time);
}
inline Mat4 paneObjectMatrix(const AppState& state, PaneKind pane, double time) {
    return paneObjectMatrix(state, buildKeyCurves(state), pane, time);
}

// The quaternion pane's q(α) = (R_b R_a⁻¹)^α R_a as an angle and axis that follow the path
// continuously: q(α) with the sign that starts it at w ≥ 0 (q(0) = ±R_a), read without folding
// to w ≥ 0, so θ = 2 atan2(|v|, w) ∈ [0, 2π] about â = v/|v|. Past θ = π the long way shows
// θ growing about the same axis (the same rotation as 2π − θ about −â) instead of a flip of the
// axis mid-motion. The identity (v = 0) has no axis.
// (With more keys, q(T) on its segment, signed as above against the first key.)
AxisAngle quatPaneAxisAngle(const AppState& state, const KeyCurves& curves, double time);
inline AxisAngle quatPaneAxisAngle(const AppState& state, double time) {
    return quatPaneAxisAngle(state, buildKeyCurves(state), time);
}

// The quaternion pane's power, written out with its live numbers (piecewise slerp: segment
// i = keys i, i+1 at u = T − i; two keys: A → B at u = α), as the pane prints it:
//   T = R_{i+1} R_i⁻¹ (normalized), the transition, and the representative `powered` the way
//   powers (T, or −T: poweredRepresentative(T, state.path));
//   θ = 2·atan2(|v|, w) of `powered`, in [0, 2π] (over 180° only the long way);
//   powered^u = [cos(uθ/2), â sin(uθ/2)], â = v/|v|;  q = powered^u R_i = paneQuatAt.
// At a key's time, when q is exactly that key's antipode (the short way to a key on the far
// hemisphere ends at −key), `antipode` says so: "q(1) = −B: the same rotation as B".
struct QuatPowerReadout {
    std::size_t segment = 0;
    double u = 0.0;
    Quat transition = Quat::identity();
    Quat powered = Quat::identity();
    bool negated = false;  // powered = −T
    double vLength = 0.0;  // |v| of powered
    double theta = 0.0;    // 2·atan2(|v|, w) of powered
    Quat power = Quat::identity();  // [cos(uθ/2), â sin(uθ/2)]
    Quat q = Quat::identity();      // power · R_i
    std::optional<std::size_t> antipodeOfKey;  // q = −keys[k] exactly, at T = t_k
    // The lines, each short and breakable at its spaces:
    std::string formula;           // "q(α) = (R_b R_a⁻¹)^α R_a"
    std::string transitionName;    // "T = R_b R_a⁻¹" (printed with T)
    std::string thetaFormula;      // "θ = 2·atan2(|v|, w)"
    std::string thetaValues;       // "= 2·atan2(0.940, 0.342) = 140.0°"
    std::string powerFormula;      // "T^α = [cos(αθ/2), â sin(αθ/2)]"
    std::string powerValues;       // "αθ 70.0°: [cos 35.0°, â sin 35.0°]"
    std::string antipode;          // "q(1) = −B: the same rotation as B", or empty
    std::string antipodeAngle;     // "θ 210.1° about â = 149.9° about −â", or empty
    // The two ways of T and what is powered, as the pane's toggles and the line under them
    // say. At the exact flip (T's w = 0: both ways turn 180°, about ±â, the axis of T):
    //   "short 180.0° +â", "long 180.0° −â (P)", "powers T (flip: about +â), short:" or
    //   "powers −T (flip: about −â), long:";
    // else "short 52.5°", "long 307.5° (P)", "powers −T (w ≥ 0), short:" and the like.
    bool flip = false;             // T's w = 0
    std::string shortWay, longWay;  // the toggles' labels
    std::string shortWayCompact, longWayCompact;  // in a pane too narrow: "short 52.5°", "long 307.5°"
    std::string poweredLine;       // the line under them (what is powered, and why)
};
QuatPowerReadout quatPowerReadout(const AppState& state, const KeyCurves& curves);
inline QuatPowerReadout quatPowerReadout(const AppState& state) { return quatPowerReadout(state, buildKeyCurves(state)); }

// ‖MᵀM − I‖ or |det M − 1| as the matrix pane prints it: "%.4f", except a deviation that
// "%.4f" would round to 0 while it is past kRotationMatrixTolerance (so NOT A ROTATION is
// beside it), which keeps two significant digits: "2.7e-05".
std::string deviationText(double deviation);
// det M as the matrix pane prints it: "% .4f", or "1 − 1.4e-05" / "1 + 1.4e-05" when
// |det M − 1| is past kRotationMatrixTolerance but "% .4f" would print 1.0000.
std::string determinantText(double det);

// The object axis (0: x, 1: y, 2: z) whose tip moves the most from the first key to the last
// (A to B): the one farthest from the axis of the transition R_b R_a⁻¹ expressed in A's frame.
int trailAxis(const AppState& state);
// The samples a trail or speed curve takes over the whole timeline: `perTwoKeys` with two keys
// (the default counts), at least 16 per segment with more, at most `cap`: kMaxTimelineSamples
// for the speed curves and |ω⃗′| (kept between frames: KeyCurveCache), kMaxTrailSamples for
// the trails (a 3D line rebuilt every frame; a recording's thousands of keys within the frame
// budget).
inline constexpr std::size_t kMaxTimelineSamples = 256;
inline constexpr std::size_t kMaxTrailSamples = 128;
int timelineSamples(const AppState& state, int perTwoKeys, std::size_t cap = kMaxTimelineSamples);
// World points p(T) = t(T) + M(T) (kTrailAxisLength e_axis) for T = i (N−1)/(n−1), n =
// timelineSamples(state, samples, kMaxTrailSamples).
std::vector<Vec3> paneTrail(const AppState& state, const KeyCurves& curves, PaneKind pane,
                            int samples = kTrailSamples);
inline std::vector<Vec3> paneTrail(const AppState& state, PaneKind pane, int samples = kTrailSamples) {
    return paneTrail(state, buildKeyCurves(state), pane, samples);
}

// More than two keys: each key's point on the trail, t_k + R(c_k) (kTrailAxisLength e_axis),
// in the pane's window pixels (keys behind the eye left out). Where keys crowd (a recording's
// thousands), one dot per cell of `cellPixels` square: the first key whose point falls in it;
// the selected key always. At most kMaxKeyDotKeys keys are projected, every m-th of more
// (m = ⌈N / kMaxKeyDotKeys⌉: a recording's neighbours m apart are a dot's width apart or less).
inline constexpr std::size_t kMaxKeyDotKeys = 4096;
struct KeyDot {
    Vec2 pixel{0.0};
    std::size_t key = 0;
    bool selected = false;
};
std::vector<KeyDot> keyDots(const AppState& state, const Viewport& paneViewport, double cellPixels);

// Angular speed ω(T) ≈ angle(R(T_i), R(T_i+1)) / ΔT in radians per unit T (per unit α with two
// keys, per second with the keys' times), at timelineSamples(state, samples) intervals of
// [0, endTime]. For matrix lerp R is the
// polar (nearest) rotation of M; an interval
// with an end where M has no nearest rotation (det M ≤ 1e-12, as a half-turn pair at α = ½)
// has no speed: nullopt, never a made-up number. Slerp's curve is constant: the transition's
// angle.
// (struct SpeedCurve: sandbox/key_curves.h, where KeyCurveCache keeps one a pane.)
SpeedCurve angularSpeedCurve(const AppState& state, const KeyCurves& curves, PaneKind pane,
                             int samples = kSpeedSamples);
inline SpeedCurve angularSpeedCurve(const AppState& state, PaneKind pane, int samples = kSpeedSamples) {
    return angularSpeedCurve(state, buildKeyCurves(state), pane, samples);
}

// The numbers panels' formula lines, subscripts braced (c_{i+1}, never the ambiguous c_i+1):
//   matrix: "M = (1−α) R_A + α R_B" (two keys), "M = (1−u) R_i + u R_{i+1}" (slerp), or
//           "M: Catmull-Rom on each entry";  Euler: the same with e;
//   quaternion spline: squad's "squad = slerp(q_c, q_s, 2u(1−u))" or Catmull-Rom's Bézier
//   "c_i, c_i⁺, c_{i+1}⁻, c_{i+1}" (its inner points are not d, e: e names the Euler angles).
std::string_view matrixFormulaText(const AppState& state);
std::string_view eulerFormulaText(const AppState& state);
std::string_view splineFormulaText(const AppState& state);
inline constexpr std::string_view kBezierAfterName = "c_i⁺";       // math/spline.h's d_i
inline constexpr std::string_view kBezierBeforeName = "c_{i+1}⁻";  // math/spline.h's e_{i+1}

// The quaternion pane's |ω⃗′| plot with more than two keys: what `rotlab calc spline
// --samples K` prints as angular_acceleration, |ω⃗′(T_j)| = |sampleAt(spline, T_j).
// angularAcceleration| at T_j = t_0 + j (t_{N−1} − t_0)/(K−1), K = accelerationSampleCount(N)
// (uniform keys: each key a sample, with the derivatives of the segment it starts), for
// state.scheme at the keys' times. One y-axis for every scheme on these keys: `axis` =
// niceAxisTop of the largest |ω⃗′| of Catmull-Rom and squad at the same times (slerp's is 0
// within a segment), so the three plots compare by height. Piecewise slerp's ω⃗ is constant on
// a segment and jumps at each interior key k by Δω = |ω⃗_k − ω⃗_{k−1}|
// (ω⃗_i = 2 log(T_i^±)/(t_{i+1} − t_i), T_i^± the segment's powered transition, state.path's
// way): an unbounded |ω⃗′| that `jumps` gives as jumps (drawn as markers), never as a height.
// Rad per unit T² (and per unit T for Δω); per second with the keys' own times.
// K = min((N−1) ⌈64/(N−1)⌉ + 1, kMaxAccelerationSamples + 1): at least 65 samples, the keys
// among them up to 257 keys; past that evenly in time (a recording's thousands of keys cost a
// bounded number of samples when they change, and its |ω⃗′|, spiking at every key, a bounded
// line to draw).
inline constexpr std::size_t kMaxAccelerationSamples = 256;
std::size_t accelerationSampleCount(std::size_t keyCount);
// The smallest 1, 2 or 5 × 10ᵏ ≥ value (1e-12 for value ≤ 1e-12).
double niceAxisTop(double value);
// The plot for `state`, computed (KeyCurveCache::accelerationPlot keeps it while the keys stay).
// Empty with two keys; while a key is dragged empty with `pending` set: shown again at the
// release.
AccelerationPlot accelerationPlot(const AppState& state);
// The plot for those two cases (two keys, a key dragged), where there is nothing to compute;
// nullptr when the plot is to be computed.
const AccelerationPlot* accelerationPlotStandIn(const AppState& state);

// The rotation of the polar decomposition M = R S (Newton iteration R ← (R + R⁻ᵀ)/2), or
// nullopt when det M ≤ 0 within 1e-12 (no rotation is nearest in the proper sense).
std::optional<Quat> nearestRotation(const Mat3& m);

}  // namespace rotlab::sandbox
