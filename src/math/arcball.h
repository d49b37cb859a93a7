// The arcball of the notes, as a pure state machine over pixel coordinates.
//
// Pixels are the window's: origin top-left, y down. The sphere is seen through the notes'
// screen-space hack: its screen circle (centre, radius in pixels) stands for a hemisphere over
// the screen; a pixel is lifted onto it, giving a unit vector in eye coordinates (x right,
// y up, z toward the viewer). A drag from v0 to v1 asks for a rotation of θ = 2φ about
// v0 × v1, where cos φ = v0·v1:
//   object mode:  [v0·v1, v0×v1]   (= −[0,v1][0,v0]: the notes' "=" holds up to sign)
//   eye mode:     [v0·v1, v1×v0]   (the swapped order, = −[0,v0][0,v1])
//
// Two drag styles (DragStyle) and Shoemake's axis constraints (AxisConstraint) compose a
// pointer path into one rotation; ArcballDrag is the one state machine that does it for the
// window, the --input replays and `rotlab calc arcball-path` (composeDragPath) alike.
#pragma once

#include "math/quat.h"

#include <array>
#include <glm/vec2.hpp>
#include <optional>
#include <span>
#include <vector>

namespace rotlab {

using Vec2 = glm::dvec2;

// A viewport in window pixels: top-left corner (x, y), y down.
struct Viewport {
    double x = 0.0, y = 0.0, width = 1.0, height = 1.0;
};

// The sphere's circle on the screen, in window pixels.
struct ScreenCircle {
    Vec2 center{0.0};
    double radius = 1.0;
};

// The window pixel (origin top-left, y down) of a point in eye coordinates seen through
// `projection` (eye → clip) in `viewport`: (x + (n_x + 1) w/2, y + (1 − n_y) h/2) of its
// normalized device coordinates n; nullopt at or behind the eye (clip w ≤ 0).
std::optional<Vec2> windowPixel(const glm::dvec4& eyePoint, const Mat4& projection, const Viewport& viewport);

// The screen circle of a sphere of `sphereRadius` centred at `originWorld`, seen through
// `view` (world → eye) and `projection` (eye → clip), in `viewport`. The centre is the
// projected origin; the radius is the projected size of sphereRadius at the origin's depth
// (the notes' screen-space approximation). nullopt when the origin is behind the eye.
std::optional<ScreenCircle> screenCircle(const Vec3& originWorld, double sphereRadius,
                                         const Mat4& view, const Mat4& projection,
                                         const Viewport& viewport);

// Lift pixel p onto the hemisphere over `circle`: x = (px − cx)/r, y = (cy − py)/r,
// z = sqrt(1 − x² − y²); outside the circle, the nearest rim point (x, y, 0)/|(x, y)|.
// Exactly at the centre: (0, 0, 1). Any finite pixel outside (1e300 too) lifts to the rim: the
// offset is measured with vectorLength, never squared raw. Throws MathError for a
// non-positive or infinite radius, or a NaN/inf pixel.
Vec3 lift(const ScreenCircle& circle, const Vec2& pixel);

enum class ArcballMode {
    Object,  // moving an object relative to the eye: [v0·v1, v0×v1], left-concatenated
    Eye,     // moving the eye: the order swapped, [v0·v1, v1×v0], right-concatenated
};

// The rotation a drag from unit v0 to unit v1 asks for, [v0·v1, v0×v1] (object) or
// [v0·v1, v1×v0] (eye); renormalized. v0 == v1 gives the identity exactly.
Quat arcballRotation(const Vec3& v0, const Vec3& v1, ArcballMode mode);

// How a pointer path becomes a rotation.
enum class DragStyle {
    // The notes': Q = [v0·v1, v0×v1] from the press point to the current one, θ = 2φ. Path
    // independent: only the two end points count, a closed loop does nothing.
    Arcball,
    // What many programs do: move k applies the rotation carrying p_k to p_{k+1} (axis
    // p_k × p_{k+1}, angle φ_k, θ = φ), composed Q = Q_{n−1} ⋯ Q_1 Q_0. Path dependent: a
    // closed loop leaves a turn about the start point equal to the loop's enclosed area
    // (right-handed about v0 for a loop counter-clockwise seen from outside the sphere).
    Trackball,
};

// The rotation carrying unit a to unit b about a × b by their angle φ (θ = φ):
// normalize([1 + a·b, a×b]) = [cos(φ/2), sin(φ/2) â×b̂]. For b = −a (no unique axis) the
// half turn [0, u] about a unit u ⟂ a (perpendicularTo(a)).
Quat trackballRotation(const Vec3& a, const Vec3& b);

// A unit vector perpendicular to unit a: a × e for the coordinate axis e least parallel to
// a, normalized. Deterministic, never zero.
Vec3 perpendicularTo(const Vec3& a);

// Shoemake's constraint: v projected onto the plane ⟂ unit `axis` and normalized,
// (v − (v·axis) axis) / |…|. When v lies on the axis (|…| ≤ 1e-12, no direction) `fallback`.
Vec3 projectOntoPlane(const Vec3& v, const Vec3& axis, const Vec3& fallback);

// Among unit `candidates`, the one whose line is nearest the unit rotation axis `wanted`
// (largest |wanted·c|), signed to point the way of `wanted`. Precondition: non-empty.
Vec3 nearestAxis(std::span<const Vec3> candidates, const Vec3& wanted);

// The signed area of the spherical triangle (a, b, c) of unit vectors (Van Oosterom &
// Strackee): E = 2 atan2(a·(b×c), 1 + a·b + b·c + c·a); positive when a, b, c turn
// counter-clockwise seen from outside the sphere.
double sphericalTriangleArea(const Vec3& a, const Vec3& b, const Vec3& c);

// The signed turn of unit Q about unit `axis`: 2 atan2(v·axis, w) for Q = [w, v], in (−π, π].
// For a Q whose axis is ±axis this is its angle, signed right-handed about `axis`.
double signedAngleAbout(const Quat& q, const Vec3& axis);

// What a drag is constrained to (Shoemake): nothing, one axis, or the candidate axis
// nearest the drag's initial motion. Axes are unit vectors in eye coordinates.
struct AxisConstraint {
    std::array<Vec3, 3> candidates{};
    int count = 0;  // 0: free; 1: that axis; 3: the one nearest the initial motion

    static AxisConstraint free() { return {}; }
    // One axis, normalized; throws MathError for the zero vector.
    static AxisConstraint fixed(const Vec3& axis);
    // The columns of `frame` (eye x, y, z for the identity; an object's own axes in eye
    // coordinates for R(E)⁻¹ R(O)), normalized.
    static AxisConstraint nearestOf(const Mat3& frame);
    bool isFree() const { return count == 0; }
    std::span<const Vec3> axes() const { return {candidates.data(), static_cast<std::size_t>(count)}; }
};

// A constrained drag picks its axis once the pointer is this far from its press pixel, so
// the initial motion has a direction (before that, Q = identity).
inline constexpr double kConstraintPickPixels = 3.0;
// The loop readout: the pointer is "back at its press point" within this many pixels.
inline constexpr double kLoopClosedPixels = 1.0;

// One drag: begin(px) on press, drag(px) on every move, rotation() at any time.
//   Arcball, free:         rotation() = arcballRotation(v0, v1, mode)
//   Arcball, constrained:  arcballRotation(c0, c1, mode), c = projectOntoPlane(v, axis, ·)
//   Trackball:             Q = Q_{n−1} ⋯ Q_0, Q_k = trackballRotation(p_k, p_{k+1}) with p the
//                          lifted (constrained: projected) points; eye mode: its conjugate,
//                          the swapped order [·, p_{k+1}×p_k] right-concatenated.
// Renormalized after every step, so |Q| = 1 however long the drag.
class ArcballDrag {
public:
    ArcballDrag() = default;
    ArcballDrag(ScreenCircle circle, ArcballMode mode, DragStyle style = DragStyle::Arcball,
                AxisConstraint constraint = AxisConstraint::free())
        : circle_(circle), mode_(mode), style_(style), constraint_(constraint) {}

    // Press at pixel p: v0 = v1 = lift(p).
    void begin(const Vec2& pixel);
    // Move to pixel p: v1 = lift(p). Returns the increment since the previous event: for the
    // free arcball [v_prev·v1, v_prev×v1] (object mode; increments compose to rotation(),
    // path independence), for the trackball Q_k.
    Quat drag(const Vec2& pixel);
    // The start-to-current rotation (see the class comment).
    Quat rotation() const;
    void end() { active_ = false; }

    bool active() const { return active_; }
    const Vec3& v0() const { return v0_; }
    const Vec3& v1() const { return v1_; }
    const ScreenCircle& circle() const { return circle_; }
    ArcballMode mode() const { return mode_; }
    DragStyle style() const { return style_; }
    const AxisConstraint& constraint() const { return constraint_; }
    // The constraint axis (eye coordinates) once picked; nullopt when free or not yet picked.
    const std::optional<Vec3>& axis() const { return axis_; }
    // The constrained end points c0, c1 (= v0, v1 when free).
    const Vec3& constrainedV0() const { return axis_ ? c0_ : v0_; }
    const Vec3& constrainedV1() const { return axis_ ? c1_ : v1_; }
    // The pixels v0 and v1 were lifted from: the press, and the pointer now.
    const Vec2& pressPixel() const { return pressPixel_; }
    const Vec2& pixel() const { return pixel_; }
    // |pointer − press pixel|, in pixels.
    double distanceFromPress() const;
    // True when the pointer has moved and is back within kLoopClosedPixels of its press pixel.
    bool loopClosed() const { return moved_ && distanceFromPress() <= kLoopClosedPixels; }
    // The signed area (steradians) of the lifted pointer path closed back to v0: the sum of
    // sphericalTriangleArea(v0, p_k, p_{k+1}) over the moves (a fan from v0).
    double enclosedArea() const { return area_; }

private:
    ScreenCircle circle_{};
    ArcballMode mode_ = ArcballMode::Object;
    DragStyle style_ = DragStyle::Arcball;
    AxisConstraint constraint_{};
    std::optional<Vec3> axis_;
    Vec2 pressPixel_{0.0};
    Vec2 pixel_{0.0};
    Vec3 v0_{0.0, 0.0, 1.0};
    Vec3 v1_{0.0, 0.0, 1.0};
    Vec3 c0_{0.0, 0.0, 1.0};
    Vec3 c1_{0.0, 0.0, 1.0};
    Quat trackball_ = Quat::identity();  // object order: Q_{n−1} ⋯ Q_0
    double area_ = 0.0;
    bool moved_ = false;
    bool active_ = false;
};

// A whole pointer path (press at pixels[0], a move to each later pixel) through ArcballDrag,
// exactly as the window composes it.
struct DragPathResult {
    Quat rotation = Quat::identity();
    double angle = 0.0;  // θ of rotation: 2 atan2(|v|, w), in [0, 2π]
    Vec3 v0{0.0, 0.0, 1.0}, v1{0.0, 0.0, 1.0};
    std::optional<Vec3> axis;  // the constraint axis used (eye coordinates)
    bool closed = false;       // last pixel within kLoopClosedPixels of the first
    double residualAngle = 0.0;  // closed: signedAngleAbout(rotation, v0); else 0
    double enclosedArea = 0.0;   // ArcballDrag::enclosedArea
};
// Throws MathError for an empty path or a non-positive radius.
DragPathResult composeDragPath(const ScreenCircle& circle, std::span<const Vec2> pixels,
                               ArcballMode mode, DragStyle style, const AxisConstraint& constraint);

}  // namespace rotlab
