#include "math/rbt.h"

#include <glm/ext/matrix_transform.hpp>

namespace rotlab {

Mat4 Rbt::matrix() const { return glm::translate(Mat4(1.0), t) * toMat4(r); }

Rbt operator*(const Rbt& a, const Rbt& b) { return {a.t + rotate(a.r, b.t), a.r * b.r}; }

Rbt inverse(const Rbt& m) {
    const Quat rInv = inverse(m.r);
    return {-rotate(rInv, m.t), rInv};
}

Vec3 transformPoint(const Rbt& m, const Vec3& p) { return m.t + rotate(m.r, p); }

Vec3 transformVector(const Rbt& m, const Vec3& v) { return rotate(m.r, v); }

Rbt doQtoOwrtA(const Rbt& q, const Rbt& o, const Rbt& a) {
    // Q = I (a drag back at its press pixel): A I A⁻¹ O = O exactly; the products would round.
    if (q.t == Vec3{0.0} && q.r == Quat::identity()) return o;
    return a * q * inverse(a) * o;
}

Rbt makeMixedFrame(const Rbt& o, const Rbt& e) { return {o.t, e.r}; }

}  // namespace rotlab
