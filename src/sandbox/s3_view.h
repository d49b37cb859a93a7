// The S³ view's content as pure functions of the state (the frame draws it, the tests check
// it): the stereographic images (math/stereographic.h) of key A, key B, Q(α) and their
// (with more keys: the segment at T, its two keys as A and B, u as α)
// antipodes; the quaternion pane's short and long arcs; the rotations of the matrix lerp
// (its nearest rotation) and of the Euler lerp, lifted to S³ sign-continuously from A; and
// the view's own arcball, which turns the projected ball (it is a 3D picture of S³).
#pragma once

#include "math/arcball.h"
#include "math/stereographic.h"
#include "sandbox/app_state.h"
#include "sandbox/key_curves.h"

#include <optional>
#include <string>
#include <vector>

namespace rotlab::sandbox {

inline constexpr int kS3ArcSamples = 97;

using S3Polyline = std::vector<std::optional<Vec3>>;  // nullopt: the curve passes infinity

struct S3View {
    // The names the view gives them: the segment's keys (A and B with two keys, C and D in
    // the third segment of more) and the shown rotation (Q(α) with two keys, Q(T) with more).
    std::string nameA = "A", nameB = "B", nameQ = "Q(α)";
    std::optional<Vec3> keyA, keyB, minusA, minusB;  // images of A, B, −A, −B
    std::optional<Vec3> current, minusCurrent;       // Q(α) along state.path at T = shownTime, and −Q
    S3Polyline shortArc, longArc;  // slerp(A, B, t, Short / Long), t ∈ [0, 1]
    // Each pane's own rotation over the segment, T = t_i + t (t_{i+1} − t_i) (two keys: T = α = t):
    S3Polyline matrixPath;         // nearestRotation(paneMatrixAt(T)), signs aligned from A
    S3Polyline eulerPath;          // paneEulerAt(T), signs aligned from A
    // More than two keys and a spline scheme: the quaternion pane's curve paneQuatAt(T), the
    // way its Q(T) goes (not a slerp arc); empty with slerp, whose way is an arc.
    S3Polyline splinePath;
    bool longHighlighted = false;  // state.path == Long: the long arc is the pane's
    // While an arcball drag moves a key: the key's quaternion along the drag so far,
    // R(E) Q(s) R(E)⁻¹ key₀ with Q(s) = [cos sφ, sin sφ n̂], the arcball's rotation at the
    // point s ∈ [0, 1] of the arc from c0 to c1 (the constrained ends; v0, v1 when free). Crossing the
    // hemisphere (φ → π) carries the key to −key₀: the notes' 360°. Empty otherwise.
    S3Polyline dragPath;
};
// `curves` are the state's (sandbox/pane_view.h); the form without them builds them.
S3View buildS3View(const AppState& state, const KeyCurves& curves, int samples = kS3ArcSamples);
inline S3View buildS3View(const AppState& state, int samples = kS3ArcSamples) {
    return buildS3View(state, buildKeyCurves(state), samples);
}

// Where the view sits in its pane: the unit sphere's circle, between the legend (the top
// 13 font sizes) and the caption (the bottom 2): centred there, radius 0.45 × the height
// between them, at most 0.42 × the pane's width.
ScreenCircle s3Circle(const Viewport& pane, double fontSize);
// A point of the projected ball to pixels: q = R(view) p, pixel = c + r (q.x, −q.y)
// (orthographic; q.z is depth, toward the viewer). Only the ball's silhouette, the great
// circle q.z = 0 of the sphere |p| = 1, is drawn on the outline: a point of the sphere
// (w = 0) on its front or back, and a point outside it (w < 0) near the line of sight, land
// inside the outline. Their depth and w say where they are (s3Depth, s3WTag).
Vec2 s3Pixel(const ScreenCircle& circle, const Quat& view, const Vec3& p);
// The depth of p toward the viewer, (R(view) p).z: > 0 in front of the ball's centre.
double s3Depth(const Quat& view, const Vec3& p);
// w of the unit quaternion whose image is p: w = (1 − |p|²)/(1 + |p|²) (p = v/(1+w)).
double s3W(const Vec3& p);
// A marker's tag for its w: " w<0" outside the ball, " w=0" on the sphere (|w| < 5e-4),
// "" inside (w > 0).
std::string s3WTag(const Vec3& p);
// A marker's radius scaled by its depth d = s3Depth: r (1 + 0.35 d) within [0.55 r, 1.6 r],
// so the sphere's front reads larger than its back.
float s3MarkerRadius(float radius, double depth);

// The view that lays the quaternion pane's path across the screen: the stereographic images
// of its keys, Q and its arcs (the spline with a spline scheme; points with |p| ≤ 4) spread
// along the screen's x (A left of B) with their plane's normal toward the viewer. When they
// lie on a line (key A the identity: the great circle through 1 is the line along B's axis)
// the normal is `current`'s line of sight made perpendicular to it. `current` when fewer than
// two points are finite.
Quat s3ViewFacing(const S3View& scene, const Quat& current);

// The legend's lines, only for what the view draws: each curve with its swatch; "outside
// the ball" only when a drawn curve or marker has w < 0; the drag's path while it is drawn;
// the dots and rings that are on screen (|p| ≤ the draw radius: the identity's −1 is at
// infinity), and the −Q line only when −Q is drawn.
struct S3LegendEntry {
    enum class Swatch { PaneWay, OtherWay, Matrix, Euler, Sphere, Outside, Drag, None };
    Swatch swatch = Swatch::None;
    std::string text;
};
std::vector<S3LegendEntry> s3Legend(const S3View& scene, const AppState& state);
// Beyond this |p| a curve or marker is off any pane: it is not drawn.
inline constexpr double kS3DrawRadius = 40.0;

// The view's arcball (object mode on s3Circle): press starts, moves set view = Q view₀.
void beginS3Drag(AppState& state, const Viewport& pane, const Vec2& pixel);  // on s3Circle(pane, state.fontSize)
void moveS3Drag(AppState& state, const Vec2& pixel);
void endS3Drag(AppState& state);

}  // namespace rotlab::sandbox
