#include "math/quat.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <glm/geometric.hpp>
#include <glm/matrix.hpp>

namespace rotlab {
namespace {

// v · 2^−e with 2^e near v's largest |component| (exact: a power of two), so the largest
// scaled component is in [1, 2) and the sum of squares is in [1, 12). A component 2^1000
// smaller than the largest may underflow to 0 here; it is below the sum's rounding anyway.
// `e` is returned for scaling back. Precondition: v finite and non-zero.
Vec3 scaledNearOne(const Vec3& v, int& e) {
    const double m = std::max({std::abs(v.x), std::abs(v.y), std::abs(v.z)});
    e = std::ilogb(m);
    return {std::scalbn(v.x, -e), std::scalbn(v.y, -e), std::scalbn(v.z, -e)};
}

}  // namespace

double vectorLength(const Vec3& v) {
    const double m = std::max({std::abs(v.x), std::abs(v.y), std::abs(v.z)});
    if (m == 0.0 || !std::isfinite(m)) return std::isnan(v.x + v.y + v.z) ? NAN : m;
    int e = 0;
    const Vec3 u = scaledNearOne(v, e);
    return std::scalbn(std::sqrt(u.x * u.x + u.y * u.y + u.z * u.z), e);
}

Vec3 unitVector(const Vec3& v) {
    if (!std::isfinite(v.x) || !std::isfinite(v.y) || !std::isfinite(v.z))
        throw MathError("vector has a NaN or infinite component");
    if (v == Vec3{0.0}) throw MathError("vector is the zero vector");
    int e = 0;
    const Vec3 u = scaledNearOne(v, e);
    return u / std::sqrt(u.x * u.x + u.y * u.y + u.z * u.z);
}

double norm(const Quat& q) {
    const double n2 = norm2(q);
    if (n2 >= 0x1p-900 && n2 <= 0x1p1000) return std::sqrt(n2);
    // |Q|² overflowed, or underflowed to too few digits: scale by an exact power of two first
    // (as normalize does), so 1e200 and 1e-170 components give their true length.
    const double m = std::max({std::abs(q.w), std::abs(q.x), std::abs(q.y), std::abs(q.z)});
    if (!isFinite(q) || m == 0.0) return std::sqrt(n2);  // inf, NaN or 0 as they are
    const int e = std::ilogb(m);
    const Quat u{std::scalbn(q.w, -e), std::scalbn(q.x, -e), std::scalbn(q.y, -e), std::scalbn(q.z, -e)};
    return std::scalbn(std::sqrt(norm2(u)), e);
}

bool isFinite(const Quat& q) {
    return std::isfinite(q.w) && std::isfinite(q.x) && std::isfinite(q.y) && std::isfinite(q.z);
}

Quat inverse(const Quat& q) {
    const double n2 = norm2(q);
    if (!isFinite(q) || !(n2 > 0.0) || !std::isfinite(n2)) {
        throw MathError("quaternion has no inverse (zero or not finite)");
    }
    return (1.0 / n2) * conjugate(q);
}

Quat normalize(const Quat& q) {
    if (!isFinite(q)) throw MathError("quaternion has a NaN or infinite component");
    if (q.w == 0.0 && q.x == 0.0 && q.y == 0.0 && q.z == 0.0)
        throw MathError("zero quaternion cannot be normalized");
    const double n2 = norm2(q);
    if (!std::isfinite(n2)) {
        // |Q|² overflowed: scale down by an exact power of two first.
        return normalize(std::ldexp(1.0, -600) * q);
    }
    if (n2 < 0x1p-900) {
        // |Q|² underflowed to zero or to a subnormal (too few digits): scale up exactly first.
        return normalize(std::ldexp(1.0, 600) * q);
    }
    return (1.0 / std::sqrt(n2)) * q;
}

Mat4 toMat4(const Quat& q) { return Mat4(toMat3(q)); }

Quat fromMat3(const Mat3& m) {
    auto at = [&](int row, int col) { return m[col][row]; };
    for (int c = 0; c < 3; ++c)
        for (int r = 0; r < 3; ++r)
            if (!std::isfinite(at(r, c))) throw MathError("matrix has a NaN or infinite entry");
    const Mat3 mtm = glm::transpose(m) * m;
    double worst = 0.0;
    for (int c = 0; c < 3; ++c)
        for (int r = 0; r < 3; ++r)
            worst = std::max(worst, std::abs(mtm[c][r] - (r == c ? 1.0 : 0.0)));
    const double det = glm::determinant(m);
    if (worst > kRotationMatrixTolerance || std::abs(det - 1.0) > kRotationMatrixTolerance) {
        char msg[160];
        std::snprintf(msg, sizeof msg,
                      "matrix is not a rotation: max |MtM - I| = %.3g, det = %.6g (tolerance %.0e)",
                      worst, det, kRotationMatrixTolerance);
        throw MathError(msg);
    }
    // Shepperd: divide by the largest of 4w², 4x², 4y², 4z² so nothing cancels badly; this
    // covers every trace, including θ = π where w = 0.
    const double m00 = at(0, 0), m11 = at(1, 1), m22 = at(2, 2);
    const double trace = m00 + m11 + m22;
    Quat q;
    if (trace >= m00 && trace >= m11 && trace >= m22) {
        const double w4 = 2.0 * std::sqrt(1.0 + trace);  // 4w
        q = {0.25 * w4, (at(2, 1) - at(1, 2)) / w4, (at(0, 2) - at(2, 0)) / w4,
             (at(1, 0) - at(0, 1)) / w4};
    } else if (m00 >= m11 && m00 >= m22) {
        const double x4 = 2.0 * std::sqrt(1.0 + m00 - m11 - m22);  // 4x
        q = {(at(2, 1) - at(1, 2)) / x4, 0.25 * x4, (at(0, 1) + at(1, 0)) / x4,
             (at(0, 2) + at(2, 0)) / x4};
    } else if (m11 >= m22) {
        const double y4 = 2.0 * std::sqrt(1.0 - m00 + m11 - m22);  // 4y
        q = {(at(0, 2) - at(2, 0)) / y4, (at(0, 1) + at(1, 0)) / y4, 0.25 * y4,
             (at(1, 2) + at(2, 1)) / y4};
    } else {
        const double z4 = 2.0 * std::sqrt(1.0 - m00 - m11 + m22);  // 4z
        q = {(at(1, 0) - at(0, 1)) / z4, (at(0, 2) + at(2, 0)) / z4, (at(1, 2) + at(2, 1)) / z4,
             0.25 * z4};
    }
    return shortWayRepresentative(normalize(q));
}

Quat fromAxisAngle(const Vec3& axis, double angle) {
    if (!std::isfinite(axis.x) || !std::isfinite(axis.y) || !std::isfinite(axis.z))
        throw MathError("axis has a NaN or infinite component");
    if (!std::isfinite(angle)) throw MathError("angle is NaN or infinite");
    if (axis == Vec3{0.0}) throw MathError("axis is the zero vector");
    const Vec3 unitAxis = unitVector(axis);  // any finite length: 1e200 and 1e-160 too
    const double s = std::sin(0.5 * angle);
    return {std::cos(0.5 * angle), s * unitAxis.x, s * unitAxis.y, s * unitAxis.z};
}

AxisAngle toAxisAngle(const Quat& unitQ) {
    const Quat q = shortWayRepresentative(unitQ);
    const double s = vectorLength(q.vec());  // sin(θ/2), exact even for |v| < 1e-154
    if (s == 0.0) return {Vec3{1.0, 0.0, 0.0}, 0.0, false};  // identity: no axis
    return {q.vec() / s, 2.0 * std::atan2(s, q.w), true};
}

Quat fromTwoVectors(const Vec3& u, const Vec3& v) {
    const auto finite = [](const Vec3& a) {
        return std::isfinite(a.x) && std::isfinite(a.y) && std::isfinite(a.z);
    };
    if (!finite(u) || !finite(v)) throw MathError("vector has a NaN or infinite component");
    if (u == Vec3{0.0} || v == Vec3{0.0}) throw MathError("vector is the zero vector");
    const Vec3 a = unitVector(u), b = unitVector(v);  // no overflow at 1e200
    const double d = glm::dot(a, b);  // cos φ
    // The axis a×b. Its rounding (~ε absolute) may lean it toward a by ε/|a×b|, which for
    // nearly opposite vectors tips the image of a off by ~2ε/|a×b|; removing the component
    // along a leaves only a lean within a's normal plane, which costs ~ε. Twice: when a×b is
    // itself at rounding level, one pass leaves ε of the (larger) original along a.
    Vec3 c = glm::cross(a, b);
    c -= glm::dot(c, a) * a;
    c -= glm::dot(c, a) * a;
    const double s = glm::length(c);  // sin φ
    if (s < 1e-150) {
        // No axis (|a×b| = 0, or so small that 1/|a×b| could overflow; the vectors are then
        // within 1e-150 rad of parallel). Same direction: the identity. Opposite: 0/0, so take
        // the half turn about an axis perpendicular to a (each one is shortest).
        if (d > 0.0) return Quat::identity();
        const Vec3 absA = glm::abs(a);
        const Vec3 other = (absA.x <= absA.y && absA.x <= absA.z) ? Vec3{1, 0, 0}
                           : (absA.y <= absA.z)                    ? Vec3{0, 1, 0}
                                                                   : Vec3{0, 0, 1};
        return Quat::pure(unitVector(glm::cross(a, other)));
    }
    // [cos(φ/2), â sin(φ/2)] with φ = atan2(|a×b|, a·b): the same quaternion as
    // [1 + a·b, a×b] normalized, without that form's cancellation in 1 + a·b as φ → π
    // (it loses ε/(π − φ): at 1e-9 rad short of opposite it returned a flip).
    const double half = 0.5 * std::atan2(s, d);
    return Quat::fromScalarVector(std::cos(half), (std::sin(half) / s) * c);
}

double angleBetween(const Quat& unitA, const Quat& unitB) {
    const Quat r = conjugate(unitA) * unitB;  // a⁻¹ b
    return 2.0 * std::atan2(vectorLength(r.vec()), std::abs(r.w));
}

std::string toString(const Quat& q) {
    char buf[128];
    std::snprintf(buf, sizeof buf, "[%.6f, %.6f, %.6f, %.6f]", q.w, q.x, q.y, q.z);
    return buf;
}

}  // namespace rotlab
