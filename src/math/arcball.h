// The arcball of the notes, as a pure state machine over pixel coordinates.
//
// Pixels are the window's: origin top-left, y down. The sphere is seen through the notes'
// screen-space hack: its screen circle (centre, radius in pixels) stands for a hemisphere over
// the screen; a pixel is lifted onto it, giving a unit vector in eye coordinates (x right,
// y up, z toward the viewer). A drag from v0 to v1 asks for a rotation of θ = 2φ about
// v0 × v1, where cos φ = v0·v1:
//   object mode:  [v0·v1, v0×v1]   (= −[0,v1][0,v0]: the notes' "=" holds up to sign)
//   eye mode:     [v0·v1, v1×v0]   (the swapped order, = −[0,v0][0,v1])
#pragma once

#include "math/quat.h"

#include <glm/vec2.hpp>
#include <optional>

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

// One drag: begin(px) on press, drag(px) on every move, rotation() at any time.
class ArcballDrag {
public:
    ArcballDrag() = default;
    ArcballDrag(ScreenCircle circle, ArcballMode mode) : circle_(circle), mode_(mode) {}

    // Press at pixel p: v0 = v1 = lift(p).
    void begin(const Vec2& pixel);
    // Move to pixel p: v1 = lift(p). Returns the increment since the previous event,
    // [v_prev·v1, v_prev×v1] (object mode); increments compose to rotation() (path independence).
    Quat drag(const Vec2& pixel);
    // The start-to-current rotation, arcballRotation(v0, v1, mode).
    Quat rotation() const;
    void end() { active_ = false; }

    bool active() const { return active_; }
    const Vec3& v0() const { return v0_; }
    const Vec3& v1() const { return v1_; }
    const ScreenCircle& circle() const { return circle_; }
    ArcballMode mode() const { return mode_; }

private:
    ScreenCircle circle_{};
    ArcballMode mode_ = ArcballMode::Object;
    Vec3 v0_{0.0, 0.0, 1.0};
    Vec3 v1_{0.0, 0.0, 1.0};
    bool active_ = false;
};

}  // namespace rotlab
