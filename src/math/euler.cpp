#include "math/euler.h"

#include <cctype>
#include <cmath>
#include <string>

namespace rotlab {
namespace {

// The axis indices (first, second, third) of an order; X = 0, Y = 1, Z = 2.
struct Axes {
    int i, j, k;
};

Axes axesOf(EulerOrder order) {
    switch (order) {
        case EulerOrder::XYZ: return {0, 1, 2};
        case EulerOrder::XZY: return {0, 2, 1};
        case EulerOrder::YXZ: return {1, 0, 2};
        case EulerOrder::YZX: return {1, 2, 0};
        case EulerOrder::ZXY: return {2, 0, 1};
        case EulerOrder::ZYX: return {2, 1, 0};
    }
    return {0, 1, 2};
}

Quat aboutAxis(int axis, double angle) {
    Vec3 e{0.0};
    e[axis] = 1.0;
    return Quat::fromScalarVector(std::cos(0.5 * angle), std::sin(0.5 * angle) * e);
}

}  // namespace

std::optional<EulerOrder> parseEulerOrder(std::string_view name) {
    std::string upper(name);
    for (char& c : upper) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
    for (EulerOrder o : kAllEulerOrders)
        if (toString(o) == upper) return o;
    return std::nullopt;
}

std::string_view toString(EulerOrder order) {
    switch (order) {
        case EulerOrder::XYZ: return "XYZ";
        case EulerOrder::XZY: return "XZY";
        case EulerOrder::YXZ: return "YXZ";
        case EulerOrder::YZX: return "YZX";
        case EulerOrder::ZXY: return "ZXY";
        case EulerOrder::ZYX: return "ZYX";
    }
    return "?";
}

Quat fromEuler(const Vec3& angles, EulerOrder order) {
    const Axes ax = axesOf(order);
    return aboutAxis(ax.i, angles[0]) * aboutAxis(ax.j, angles[1]) * aboutAxis(ax.k, angles[2]);
}

EulerAngles toEuler(const Quat& unitQ, EulerOrder order) {
    const Axes ax = axesOf(order);
    const Mat3 m = toMat3(normalize(unitQ));
    auto R = [&](int row, int col) { return m[col][row]; };
    // s = +1 for the cyclic orders (XYZ, YZX, ZXY), −1 for the others. With
    // R = R_i(a1) R_j(a2) R_k(a3):  R_ik = s sin a2,  R_jk = −s sin a1 cos a2,
    // R_kk = cos a1 cos a2,  R_ij = −s cos a2 sin a3,  R_ii = cos a2 cos a3.
    const bool cyclic = (ax.j == (ax.i + 1) % 3);
    const double s = cyclic ? 1.0 : -1.0;
    const int i = ax.i, j = ax.j, k = ax.k;
    // a2 from atan2 rather than asin(R_ik): accurate near ±90° too.
    const double cosA2 = std::sqrt(R(i, i) * R(i, i) + R(i, j) * R(i, j));
    EulerAngles e;
    e.order = order;
    e.angles[1] = std::atan2(s * R(i, k), cosA2);
    if (cosA2 < 1e-9) {
        // Gimbal lock: R = R_i(a1) R_j(±π/2) R_k(a3) depends on a1 ± a3 only. Put it all in
        // a1 (a3 = 0): then R e_j = R_i(a1) e_j, so R_jj = cos a1, R_kj = s sin a1.
        e.gimbalLock = true;
        e.angles[0] = std::atan2(s * R(k, j), R(j, j));
        e.angles[2] = 0.0;
    } else {
        e.angles[0] = std::atan2(-s * R(j, k), R(k, k));
        // a3 from M = R_i(a1)ᵀ R = R_j(a2) R_k(a3), whose row j is row j of R_k(a3):
        // M_ji = s sin a3, M_jj = cos a3, with column j of R_i(a1) = c1 e_j + s s1 e_k.
        // Near the lock a1 comes from entries of size cos a2 and loses ε/cos a2; reading a3
        // from R_ij, R_ii (also of size cos a2) would lose as much independently, and the
        // rebuilt rotation with it (1e-10 at cos a2 = 1e-6). Read this way, a3 absorbs a1's
        // error and the rebuilt rotation stays at rounding level.
        const double c1 = std::cos(e.angles[0]), s1 = std::sin(e.angles[0]);
        e.angles[2] = std::atan2(s * c1 * R(j, i) + s1 * R(k, i), c1 * R(j, j) + s * s1 * R(k, j));
    }
    return e;
}

}  // namespace rotlab
