// Quat: the unit quaternion of the rotation notes, stored as [w, x, y, z].
//
//   Q = [cos(θ/2), â sin(θ/2)]   a rotation of θ about the unit axis â.
//
// Q and −Q are the same rotation (antipodes); they differ only in which way a
// power of them turns (see power.h). Everything here is double precision, pure
// C++ and GLM vectors: no GL, no UI.
#pragma once

#include <cmath>
#include <glm/mat3x3.hpp>
#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>
#include <stdexcept>
#include <string>

namespace rotlab {

using Vec3 = glm::dvec3;
using Mat3 = glm::dmat3;  // column-major, as GLM: m[col][row]
using Mat4 = glm::dmat4;

// Thrown for inputs the notes give no meaning to (zero quaternion, zero axis,
// a matrix that is not a rotation, ...). The message names the reason.
class MathError : public std::invalid_argument {
public:
    using std::invalid_argument::invalid_argument;
};

struct Quat {
    double w = 1.0, x = 0.0, y = 0.0, z = 0.0;

    // [1, 0, 0, 0]: θ = 0, the non-rotation.
    static constexpr Quat identity() { return {1.0, 0.0, 0.0, 0.0}; }
    // The vector part v = (x, y, z).
    constexpr Vec3 vec() const { return {x, y, z}; }
    // [w, v]
    static constexpr Quat fromScalarVector(double w, const Vec3& v) { return {w, v.x, v.y, v.z}; }
    // [0, c]: a coordinate vector as a (non-unit) quaternion, for Q[0,c]Q⁻¹.
    static constexpr Quat pure(const Vec3& c) { return {0.0, c.x, c.y, c.z}; }

    friend constexpr bool operator==(const Quat&, const Quat&) = default;
};

// Q1 Q2 = [w1 w2 − v1·v2, w1 v2 + w2 v1 + v1 × v2]   (represents R1 R2)
constexpr Quat operator*(const Quat& a, const Quat& b) {
    return {a.w * b.w - a.x * b.x - a.y * b.y - a.z * b.z,
            a.w * b.x + a.x * b.w + a.y * b.z - a.z * b.y,
            a.w * b.y - a.x * b.z + a.y * b.w + a.z * b.x,
            a.w * b.z + a.x * b.y - a.y * b.x + a.z * b.w};
}
// −Q = [−w, −v]: the antipode, the same rotation.
constexpr Quat operator-(const Quat& q) { return {-q.w, -q.x, -q.y, -q.z}; }
constexpr Quat operator*(double s, const Quat& q) { return {s * q.w, s * q.x, s * q.y, s * q.z}; }
constexpr Quat operator+(const Quat& a, const Quat& b) {
    return {a.w + b.w, a.x + b.x, a.y + b.y, a.z + b.z};
}

// a·b = wa wb + xa xb + ya yb + za zb   (cos of half the angle between unit a, b)
constexpr double dot(const Quat& a, const Quat& b) {
    return a.w * b.w + a.x * b.x + a.y * b.y + a.z * b.z;
}
// |Q|² = Q·Q
constexpr double norm2(const Quat& q) { return dot(q, q); }
// |Q| = sqrt(w² + x² + y² + z²), scaled first when |Q|² would overflow or underflow (as
// vectorLength: finite for 1e200 components, non-zero for 1e-170 ones).
double norm(const Quat& q);
// conj([w, v]) = [w, −v]; the notes' inverse for a unit quaternion.
constexpr Quat conjugate(const Quat& q) { return {q.w, -q.x, -q.y, -q.z}; }
// Q⁻¹ = conj(Q) / |Q|²   (= [w, −v] when |Q| = 1). Throws MathError if Q = 0 or not finite.
Quat inverse(const Quat& q);
// Q / |Q|. Throws MathError if Q is zero or has a NaN/inf component.
Quat normalize(const Quat& q);
// True when all four components are finite.
bool isFinite(const Quat& q);
// The antipode of Q with w ≥ 0 (the one that powers the short way).
constexpr Quat shortWayRepresentative(const Quat& q) { return q.w < 0.0 ? -q : q; }

// c' from [0, c'] = Q [0, c] Q⁻¹ (Q need not be unit: Q⁻¹ is the true inverse). Throws
// MathError, as inverse() does, if Q is zero or not finite. Inline (below).
inline Vec3 rotate(const Quat& q, const Vec3& c);
// c' = R(Q) c with R the notes' matrix (unit Q). Inline (below).
inline Vec3 rotateByMatrix(const Quat& unitQ, const Vec3& c);

// The notes' matrix of unit [w, x, y, z]:
//   [1−2y²−2z²  2xy−2wz   2xz+2wy ]
//   [2xy+2wz   1−2x²−2z²  2yz−2wx ]
//   [2xz−2wy    2yz+2wx  1−2x²−2y²]
// Inline (below).
inline Mat3 toMat3(const Quat& unitQ);
// The same 3x3 block with [0 0 0 1] as last row and column.
Mat4 toMat4(const Quat& unitQ);

// Largest |MᵀM − I| entry and |det M − 1| a matrix may have and still count as a rotation.
inline constexpr double kRotationMatrixTolerance = 1e-6;
// The unit quaternion (w ≥ 0) of the rotation matrix M: Shepperd's method, picking the
// largest of {trace, M00, M11, M22} so no square root sees a small argument (every trace
// works, including θ = π). Throws MathError when M is not a rotation within
// kRotationMatrixTolerance (‖MᵀM − I‖ entrywise, det) or has NaN/inf entries.
Quat fromMat3(const Mat3& m);

// |v| = sqrt(x² + y² + z²) for every finite v: v is scaled by an exact power of two near
// its largest |component| first, so the squares neither overflow (|v| > 1e154) nor underflow
// (|v| < 1e-154). 0 for the zero vector; inf or NaN for a non-finite v.
double vectorLength(const Vec3& v);
// v / |v| for every finite non-zero v, scaled first as vectorLength does (1e300 and 1e-320
// work). Throws MathError for the zero vector or a NaN/inf component. Every direction rotlab
// normalizes (axes, arcball points, from-two-vectors) goes through here.
Vec3 unitVector(const Vec3& v);

// Axis-angle: a rotation of `angle` radians about the unit `axis`.
struct AxisAngle {
    Vec3 axis{1.0, 0.0, 0.0};  // unit; meaningless when !hasAxis
    double angle = 0.0;        // radians
    bool hasAxis = true;       // false for the identity: θ = 0 has no axis
};
// [cos(θ/2), â sin(θ/2)] with â = axis/|axis|. Throws MathError on a zero or non-finite axis
// or a non-finite angle.
Quat fromAxisAngle(const Vec3& axis, double angleRadians);
// θ ∈ [0, π] and â of unit Q (the antipode with w ≥ 0 is used, so the axis flips as needed):
// θ/2 = atan2(|v|, |w|), â = ±v/|v|. The identity has no axis: hasAxis = false, axis (1,0,0).
AxisAngle toAxisAngle(const Quat& unitQ);

// The shortest rotation taking direction u to direction v: [u·v + |u||v|, u×v] normalized,
// computed as [cos(φ/2), â sin(φ/2)], φ = atan2(|u×v|, u·v), â = u×v/|u×v| (accurate up to
// opposite). Opposite vectors: a half turn about an axis perpendicular to u. Throws MathError
// on a zero or non-finite vector.
Quat fromTwoVectors(const Vec3& u, const Vec3& v);
// The rotation angle of a⁻¹b in [0, π]: 2 atan2(|v(a⁻¹b)|, |w(a⁻¹b)|).
double angleBetween(const Quat& unitA, const Quat& unitB);

std::string toString(const Quat& q);

// ---- inline definitions (hot in the panes and the benchmark) -----------------------------

inline Vec3 rotate(const Quat& q, const Vec3& c) {
    const double n2 = norm2(q);
    if (!(n2 > 0.0) || !std::isfinite(n2))
        throw MathError("quaternion has no inverse (zero or not finite)");
    // [0, c'] = Q [0, c] conj(Q) / |Q|², the two products written out so that the zero
    // scalar of [0, c] costs nothing (IEEE arithmetic may not drop a 0·x by itself):
    //   r = Q [0, c] = [−v·c, w c + v × c],   c' = (r conj(Q)).v = −r_w v + w r_v − r_v × v.
    // (r conj(Q)).w = 0 up to rounding and is not formed.
    const Vec3 v = q.vec();
    const double rw = -(v.x * c.x + v.y * c.y + v.z * c.z);
    const Vec3 rv{q.w * c.x + (v.y * c.z - v.z * c.y), q.w * c.y + (v.z * c.x - v.x * c.z),
                  q.w * c.z + (v.x * c.y - v.y * c.x)};
    const Vec3 out{-rw * v.x + q.w * rv.x - (rv.y * v.z - rv.z * v.y),
                   -rw * v.y + q.w * rv.y - (rv.z * v.x - rv.x * v.z),
                   -rw * v.z + q.w * rv.z - (rv.x * v.y - rv.y * v.x)};
    return (1.0 / n2) * out;  // exact when |Q|² = 1
}

inline Mat3 toMat3(const Quat& q) {
    const double w = q.w, x = q.x, y = q.y, z = q.z;
    Mat3 m;  // m[column][row]
    m[0][0] = 1 - 2 * y * y - 2 * z * z;
    m[1][0] = 2 * x * y - 2 * w * z;
    m[2][0] = 2 * x * z + 2 * w * y;
    m[0][1] = 2 * x * y + 2 * w * z;
    m[1][1] = 1 - 2 * x * x - 2 * z * z;
    m[2][1] = 2 * y * z - 2 * w * x;
    m[0][2] = 2 * x * z - 2 * w * y;
    m[1][2] = 2 * y * z + 2 * w * x;
    m[2][2] = 1 - 2 * x * x - 2 * y * y;
    return m;
}

inline Vec3 rotateByMatrix(const Quat& unitQ, const Vec3& c) { return toMat3(unitQ) * c; }

}  // namespace rotlab
