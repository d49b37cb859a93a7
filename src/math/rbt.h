// Rbt: a rigid-body transform stored as (translation t, rotation quaternion r), the notes'
// "RBT data type": matrix = T(t) R(r).
#pragma once

#include "math/quat.h"

namespace rotlab {

struct Rbt {
    Vec3 t{0.0, 0.0, 0.0};
    Quat r = Quat::identity();

    static Rbt identity() { return {}; }
    static Rbt fromTranslation(const Vec3& t) { return {t, Quat::identity()}; }
    static Rbt fromRotation(const Quat& r) { return {Vec3{0.0}, r}; }

    // T(t) R(r) as a 4x4 matrix.
    Mat4 matrix() const;
};

// (t1, r1)(t2, r2) = (t1 + r1 t2, r1 r2)
Rbt operator*(const Rbt& a, const Rbt& b);
// (t, r)⁻¹ = (−(r⁻¹ t), r⁻¹)   from M⁻¹ = R⁻¹ T⁻¹ = T(−r⁻¹t) R(r⁻¹)
Rbt inverse(const Rbt& m);
// M p̃ = t + r p   (a point, w = 1)
Vec3 transformPoint(const Rbt& m, const Vec3& p);
// M v = r v   (a vector, w = 0: translation does not apply)
Vec3 transformVector(const Rbt& m, const Vec3& v);

// "Do Q to O with respect to A":  O' = A Q A⁻¹ O   (Q = I gives O bit for bit)
Rbt doQtoOwrtA(const Rbt& q, const Rbt& o, const Rbt& a);
// The auxiliary frame A = T(O) R(E): O's origin, E's axes (for moving O relative to the eye).
Rbt makeMixedFrame(const Rbt& o, const Rbt& e);

}  // namespace rotlab
