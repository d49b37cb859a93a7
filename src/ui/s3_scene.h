// The S³ view's content as pure functions of the state (the frame draws it, the tests check
// it): the stereographic images (math/stereographic.h) of key A, key B, Q(α) and their
// (with more keys: the segment at T, its two keys as A and B, u as α)
// antipodes; the quaternion pane's short and long arcs; the rotations of the matrix lerp
// (its nearest rotation) and of the Euler lerp, lifted to S³ sign-continuously from A; and
// the view's own arcball, which turns the projected ball (it is a 3D picture of S³).
#pragma once

#include "math/arcball.h"
#include "math/stereographic.h"
#include "ui/app_state.h"

#include <optional>
#include <string>
#include <vector>

namespace rotlab::ui {

inline constexpr int kS3ArcSamples = 97;

using S3Polyline = std::vector<std::optional<Vec3>>;  // nullopt: the curve passes infinity

struct S3Scene {
    // The names the view gives them: the segment's keys (A and B with two keys, C and D in
    // the third segment of more) and the shown rotation (Q(α) with two keys, Q(T) with more).
    std::string nameA = "A", nameB = "B", nameQ = "Q(α)";
    std::optional<Vec3> keyA, keyB, minusA, minusB;  // images of A, B, −A, −B
    std::optional<Vec3> current, minusCurrent;       // Q(α) along state.path at T = shownTime, and −Q
    S3Polyline shortArc, longArc;  // slerp(A, B, t, Short / Long), t ∈ [0, 1]
    // Each pane's own rotation over the segment, T = i + t (two keys: T = α = t):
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
S3Scene s3Scene(const AppState& state, int samples = kS3ArcSamples);

// Where the view sits in its pane: the unit sphere's circle, between the legend (the top
// 13 font sizes) and the caption (the bottom 2): centred there, radius 0.45 × the height
// between them, at most 0.42 × the pane's width.
ScreenCircle s3Circle(const Viewport& pane, double fontSize);
// A point of the projected ball to pixels: q = R(view) p, pixel = c + r (q.x, −q.y)
// (orthographic; q.z is depth, toward the viewer).
Vec2 s3Pixel(const ScreenCircle& circle, const Quat& view, const Vec3& p);

// The view's arcball (object mode on s3Circle): press starts, moves set view = Q view₀.
void beginS3Drag(AppState& state, const Viewport& pane, const Vec2& pixel);  // on s3Circle(pane, state.fontSize)
void moveS3Drag(AppState& state, const Vec2& pixel);
void endS3Drag(AppState& state);

}  // namespace rotlab::ui
