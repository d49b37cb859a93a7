#include "math/arcball.h"

#include <cmath>
#include <glm/geometric.hpp>
#include <glm/vec4.hpp>
#include <numbers>

namespace rotlab {

std::optional<Vec2> windowPixel(const glm::dvec4& eyePoint, const Mat4& projection, const Viewport& vp) {
    const glm::dvec4 clip = projection * eyePoint;
    if (!(clip.w > 0.0)) return std::nullopt;  // at or behind the eye
    const double nx = clip.x / clip.w, ny = clip.y / clip.w;
    return Vec2{vp.x + 0.5 * (nx + 1.0) * vp.width, vp.y + 0.5 * (1.0 - ny) * vp.height};
}

std::optional<ScreenCircle> screenCircle(const Vec3& originWorld, double sphereRadius,
                                         const Mat4& view, const Mat4& projection,
                                         const Viewport& vp) {
    const glm::dvec4 eye = view * glm::dvec4(originWorld, 1.0);
    const auto c = windowPixel(eye, projection, vp);
    // The screen-space hack: the radius is the projected length of sphereRadius held
    // upright at the centre's depth (exact for an orthographic eye, close for a perspective
    // one when the sphere is small against its distance).
    const auto top = windowPixel(eye + glm::dvec4(0.0, sphereRadius, 0.0, 0.0), projection, vp);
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

Vec3 perpendicularTo(const Vec3& a) {
    // Crossing with the coordinate axis of a's smallest component keeps |a × e| ≥ √(2/3).
    const Vec3 m = glm::abs(a);
    const Vec3 e = m.x <= m.y && m.x <= m.z ? Vec3{1, 0, 0} : (m.y <= m.z ? Vec3{0, 1, 0} : Vec3{0, 0, 1});
    return glm::normalize(glm::cross(a, e));
}

Quat trackballRotation(const Vec3& a, const Vec3& b) {
    // [1 + a·b, a×b] = 2 cos(φ/2) [cos(φ/2), sin(φ/2) n̂]: the half-way vector's quaternion,
    // accurate down to φ = 0 (no acos). Near φ = π its norm 2cos(φ/2) vanishes and the
    // direction of a×b is noise: below 1e-12 the axis is any perpendicular (a half turn).
    const Quat q = Quat::fromScalarVector(1.0 + glm::dot(a, b), glm::cross(a, b));
    if (!(norm2(q) > 1e-24)) return Quat::pure(perpendicularTo(a));
    return normalize(q);
}

Vec3 projectOntoPlane(const Vec3& v, const Vec3& axis, const Vec3& fallback) {
    const Vec3 p = v - glm::dot(v, axis) * axis;
    const double n = glm::length(p);
    // On the axis the projection has no direction: keep the caller's (no NaN, no jump).
    if (!(n > 1e-12)) return fallback;
    return p / n;
}

Vec3 nearestAxis(std::span<const Vec3> candidates, const Vec3& wanted) {
    Vec3 best = candidates.front();
    double bestDot = -1.0;
    for (const Vec3& c : candidates) {
        const double d = std::abs(glm::dot(c, wanted));
        if (d > bestDot) {
            bestDot = d;
            best = c;
        }
    }
    return glm::dot(best, wanted) < 0.0 ? -best : best;
}

double sphericalTriangleArea(const Vec3& a, const Vec3& b, const Vec3& c) {
    return 2.0 * std::atan2(glm::dot(a, glm::cross(b, c)),
                            1.0 + glm::dot(a, b) + glm::dot(b, c) + glm::dot(c, a));
}

double signedAngleAbout(const Quat& q, const Vec3& axis) {
    double angle = 2.0 * std::atan2(glm::dot(q.vec(), axis), q.w);  // (−2π, 2π]
    if (angle > std::numbers::pi) angle -= 2.0 * std::numbers::pi;
    if (angle <= -std::numbers::pi) angle += 2.0 * std::numbers::pi;
    return angle;
}

AxisConstraint AxisConstraint::fixed(const Vec3& axis) {
    // unitVector scales first, so 1e200 or 1e-170 components neither overflow nor vanish.
    const bool finite = std::isfinite(axis.x) && std::isfinite(axis.y) && std::isfinite(axis.z);
    if (!finite || axis == Vec3{0.0}) throw MathError("constraint axis must be a non-zero vector");
    AxisConstraint c;
    c.candidates[0] = unitVector(axis);
    c.count = 1;
    return c;
}

AxisConstraint AxisConstraint::nearestOf(const Mat3& frame) {
    AxisConstraint c;
    for (int i = 0; i < 3; ++i) c.candidates[static_cast<std::size_t>(i)] = glm::normalize(frame[i]);
    c.count = 3;
    return c;
}

void ArcballDrag::begin(const Vec2& pixel) {
    v0_ = v1_ = lift(circle_, pixel);
    pressPixel_ = pixel_ = pixel;
    trackball_ = Quat::identity();
    area_ = 0.0;
    moved_ = false;
    axis_.reset();
    if (constraint_.count == 1) {
        axis_ = constraint_.candidates[0];
        c0_ = c1_ = projectOntoPlane(v0_, *axis_, perpendicularTo(*axis_));
    }
    active_ = true;
}

double ArcballDrag::distanceFromPress() const { return glm::length(pixel_ - pressPixel_); }

Quat ArcballDrag::drag(const Vec2& pixel) {
    const Vec3 previous = v1_;
    v1_ = lift(circle_, pixel);
    pixel_ = pixel;
    moved_ = true;
    area_ += sphericalTriangleArea(v0_, previous, v1_);
    if (constraint_.isFree()) {
        if (style_ == DragStyle::Arcball) {
            // Object mode: increments left-concatenate, inc₂ inc₁ = rotation(v0, v2).
            // Eye mode: they right-concatenate, inc₁ inc₂ = rotation(v0, v2).
            return arcballRotation(previous, v1_, mode_);
        }
        const Quat step = trackballRotation(previous, v1_);
        trackball_ = normalize(step * trackball_);
        return mode_ == ArcballMode::Object ? step : conjugate(step);
    }
    if (!axis_) {
        // Pick the candidate nearest the rotation the initial motion asks for, v0 × v1.
        const Vec3 wanted = glm::cross(v0_, v1_);
        if (distanceFromPress() < kConstraintPickPixels || !(glm::length(wanted) > 1e-12)) {
            return Quat::identity();
        }
        axis_ = nearestAxis(constraint_.axes(), glm::normalize(wanted));
        c0_ = c1_ = projectOntoPlane(v0_, *axis_, perpendicularTo(*axis_));
    }
    const Vec3 previousOnPlane = c1_;
    c1_ = projectOntoPlane(v1_, *axis_, previousOnPlane);
    if (style_ == DragStyle::Arcball) return arcballRotation(previousOnPlane, c1_, mode_);
    const Quat step = trackballRotation(previousOnPlane, c1_);
    trackball_ = normalize(step * trackball_);
    return mode_ == ArcballMode::Object ? step : conjugate(step);
}

Quat ArcballDrag::rotation() const {
    if (style_ == DragStyle::Trackball) {
        return mode_ == ArcballMode::Object ? trackball_ : conjugate(trackball_);
    }
    if (constraint_.isFree()) return arcballRotation(v0_, v1_, mode_);
    if (!axis_) return Quat::identity();
    return arcballRotation(c0_, c1_, mode_);
}

DragPathResult composeDragPath(const ScreenCircle& circle, std::span<const Vec2> pixels,
                               ArcballMode mode, DragStyle style, const AxisConstraint& constraint) {
    if (pixels.empty()) throw MathError("a drag path needs at least one point");
    if (!(circle.radius > 0.0)) throw MathError("arcball radius must be positive");
    ArcballDrag drag(circle, mode, style, constraint);
    drag.begin(pixels.front());
    for (std::size_t i = 1; i < pixels.size(); ++i) drag.drag(pixels[i]);
    DragPathResult r;
    r.rotation = drag.rotation();
    r.angle = 2.0 * std::atan2(glm::length(r.rotation.vec()), r.rotation.w);
    r.v0 = drag.v0();
    r.v1 = drag.v1();
    r.axis = drag.axis();
    r.closed = pixels.size() > 1 && glm::length(pixels.back() - pixels.front()) <= kLoopClosedPixels;
    r.residualAngle = r.closed ? signedAngleAbout(r.rotation, drag.v0()) : 0.0;
    r.enclosedArea = drag.enclosedArea();
    return r;
}

}  // namespace rotlab
