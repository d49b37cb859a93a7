// The three interpolations the panes compare, each a function of (A, B, α):
//   lerpMatrix  — entrywise lerp of the 3x3 matrices (NOT a rotation in general)
//   lerpEuler   — lerp of the three Euler angles, recomposed
//   slerp       — the notes' power form (R_b R_a⁻¹)^α R_a, in power.h
#pragma once

#include "math/euler.h"
#include "math/power.h"
#include "math/quat.h"

namespace rotlab {

struct MatrixLerp {
    Mat3 m{1.0};                      // (1−α) R(A) + α R(B)
    double det = 1.0;                 // det M: 1 for a rotation
    double orthogonalityError = 0.0;  // ‖MᵀM − I‖_F: 0 for a rotation
    // True when M is a rotation within kRotationMatrixTolerance.
    bool isRotation() const;
};
// M(α) = (1−α) R(A) + α R(B), entrywise; with det M and ‖MᵀM − I‖_F.
MatrixLerp lerpMatrix(const Quat& unitA, const Quat& unitB, double alpha);

struct EulerLerp {
    Quat q;           // the recomposed rotation
    EulerAngles a;    // the decomposition of A
    EulerAngles b;    // the decomposition of B
    Vec3 angles;      // (1−α) a + α b
};
// e(α) = (1−α) euler(A) + α euler(B);  R(α) = R_first(e1) R_second(e2) R_third(e3)
// Throws MathError when α is so large that an angle of e(α) exceeds 1e300 rad.
EulerLerp lerpEuler(const Quat& unitA, const Quat& unitB, double alpha, EulerConvention convention);
EulerLerp lerpEuler(const Quat& unitA, const Quat& unitB, double alpha,
                    EulerOrder order = EulerOrder::XYZ);  // intrinsic

// ‖MᵀM − I‖_F
double orthogonalityError(const Mat3& m);

}  // namespace rotlab
