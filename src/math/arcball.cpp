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
    if (!(circle.radius > 0.0)) throw MathError("arcball radius must be positive");
    const double x = (p.x - circle.center.x) / circle.radius;
    const double y = (circle.center.y - p.y) / circle.radius;  // pixels grow down, eye y up
    const double r2 = x * x + y * y;
    if (r2 >= 1.0) {
        const double r = std::sqrt(r2);
        return {x / r, y / r, 0.0};  // outside the circle: the nearest point on the rim
    }
    return glm::normalize(Vec3{x, y, std::sqrt(1.0 - r2)});
}

Quat arcballRotation(const Vec3& v0, const Vec3& v1, ArcballMode mode) {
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
