#include "math/interpolation.h"

#include <cmath>
#include <glm/matrix.hpp>

namespace rotlab {

double orthogonalityError(const Mat3& m) {
    const Mat3 e = glm::transpose(m) * m - Mat3(1.0);
    double sum = 0.0;
    for (int c = 0; c < 3; ++c)
        for (int r = 0; r < 3; ++r) sum += e[c][r] * e[c][r];
    return std::sqrt(sum);
}

bool MatrixLerp::isRotation() const {
    return orthogonalityError <= kRotationMatrixTolerance &&
           std::abs(det - 1.0) <= kRotationMatrixTolerance;
}

MatrixLerp lerpMatrix(const Quat& a, const Quat& b, double alpha) {
    MatrixLerp out;
    out.m = (1.0 - alpha) * toMat3(a) + alpha * toMat3(b);
    out.det = glm::determinant(out.m);
    out.orthogonalityError = orthogonalityError(out.m);
    return out;
}

EulerLerp lerpEuler(const Quat& a, const Quat& b, double alpha, EulerConvention convention) {
    EulerLerp out;
    out.a = toEuler(a, convention);
    out.b = toEuler(b, convention);
    out.angles = (1.0 - alpha) * out.a.angles + alpha * out.b.angles;
    // A huge α overflows the lerped angles (or their degrees, ×180/π): there is no rotation
    // to name. 1e300 rad keeps every angle, and its value in degrees, finite.
    constexpr double kMaxAngle = 1e300;
    if (!(std::abs(out.angles.x) <= kMaxAngle && std::abs(out.angles.y) <= kMaxAngle &&
          std::abs(out.angles.z) <= kMaxAngle)) {
        throw MathError("alpha is too large: the lerped Euler angles overflow");
    }
    out.q = fromEuler(out.angles, convention);
    return out;
}

EulerLerp lerpEuler(const Quat& a, const Quat& b, double alpha, EulerOrder order) {
    return lerpEuler(a, b, alpha, intrinsic(order));
}

}  // namespace rotlab
