#include "math/arcball.h"

#include <cmath>
#include <glm/geometric.hpp>
#include <glm/vec4.hpp>

namespace rotlab {

std::optional<ScreenCircle> screenCircle(const Vec3& originWorld, double sphereRadius,
                                         const Mat4& view, const Mat4& projection,
                                         const Viewport& vp) {
    const glm::dvec4 eye = view * glm::dvec4(originWorld, 1.0);
    // Project a point in eye space to window pixels (origin top-left, y down).
    auto toPixel = [&](const glm::dvec4& p) -> std::optional<Vec2> {
        const glm::dvec4 clip = projection * p;
        if (!(clip.w > 0.0)) return std::nullopt;  // at or behind the eye
        const double nx = clip.x / clip.w, ny = clip.y / clip.w;
        return Vec2{vp.x + 0.5 * (nx + 1.0) * vp.width, vp.y + 0.5 * (1.0 - ny) * vp.height};
    };
    const auto c = toPixel(eye);
    // The screen-space hack: the radius is the projected length of sphereRadius held
    // upright at the centre's depth (exact for an orthographic eye, close for a perspective
    // one when the sphere is small against its distance).
    const auto top = toPixel(eye + glm::dvec4(0.0, sphereRadius, 0.0, 0.0));
    if (!c || !top) return std::nullopt;
    return ScreenCircle{*c, glm::length(*top - *c)};
}

Vec3 lift(const ScreenCircle& circle, const Vec2& p) {
    if (!(circle.radius > 0.0) || !std::isfinite(circle.radius))
        throw MathError("arcball radius must be positive and finite");
    if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(circle.center.x) ||
        !std::isfinite(circle.center.y))
        throw MathError("arcball pixel or centre has a NaN or infinite coordinate");
    // The offset from the centre in pixels (eye y up). For pixels near ±1.8e308 the
    // difference itself can overflow; then both are halved first (exact), which keeps the
    // direction, and a point that far out is on the rim whatever the radius.
    double dx = p.x - circle.center.x, dy = circle.center.y - p.y;
    if (!std::isfinite(dx) || !std::isfinite(dy)) {
        dx = 0.5 * p.x - 0.5 * circle.center.x;
        dy = 0.5 * circle.center.y - 0.5 * p.y;
        return unitVector(Vec3{dx, dy, 0.0});
    }
    // Outside the circle (|d| ≥ r): the nearest point on the rim, (dx, dy, 0)/|d|. The test
    // and the direction use the scaled length, so 1e300 pixels lift to the rim, not 0/0.
    if (vectorLength(Vec3{dx, dy, 0.0}) >= circle.radius) return unitVector(Vec3{dx, dy, 0.0});
    const double x = dx / circle.radius, y = dy / circle.radius;
    const double r2 = x * x + y * y;
    if (r2 >= 1.0) return unitVector(Vec3{x, y, 0.0});  // rounding put it just on the rim
    return unitVector(Vec3{x, y, std::sqrt(1.0 - r2)});
}

Quat arcballRotation(const Vec3& v0, const Vec3& v1, ArcballMode mode) {
    // The same point (a path back to its press pixel lifts to the very v0): no rotation,
    // exactly. [v0·v0, 0] normalized would be 1 only up to rounding.
    if (v0 == v1) return Quat::identity();
    const Vec3 axis = mode == ArcballMode::Object ? glm::cross(v0, v1) : glm::cross(v1, v0);
    // |[v0·v1, v0×v1]| = |v0||v1| = 1 up to rounding; renormalize so long drags stay unit.
    return normalize(Quat::fromScalarVector(glm::dot(v0, v1), axis));
}

void ArcballDrag::begin(const Vec2& pixel) {
    v0_ = v1_ = lift(circle_, pixel);
    active_ = true;
}

Quat ArcballDrag::drag(const Vec2& pixel) {
    const Vec3 previous = v1_;
    v1_ = lift(circle_, pixel);
    // Object mode: increments left-concatenate, inc₂ inc₁ = rotation(v0, v2).
    // Eye mode: they right-concatenate, inc₁ inc₂ = rotation(v0, v2).
    return arcballRotation(previous, v1_, mode_);
}

Quat ArcballDrag::rotation() const { return arcballRotation(v0_, v1_, mode_); }

}  // namespace rotlab
