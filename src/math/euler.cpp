#include "math/euler.h"
#include "math/enum_names.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <numbers>
#include <string>

namespace rotlab {
namespace {

constexpr double kPi = std::numbers::pi;
// The lock width: the middle angle within 1e-9 rad of its singular value.
constexpr double kLockWidth = 1e-9;
// 8 ulps of π (ulp(π) = 2⁻⁵¹ ≈ 4.4e-16): angles this close to −π are rounding noise around
// the cut at ±π and read π, so a rotation on the cut reads one set of angles.
constexpr double kCutNoise = 8 * 4.440892098500626e-16;

Quat aboutAxis(int axis, double angle) {
    Vec3 e{0.0};
    e[axis] = 1.0;
    return Quat::fromScalarVector(std::cos(0.5 * angle), std::sin(0.5 * angle) * e);
}

// An angle in (−π, π] with the noise at the cut folded onto π, and −0 read as 0.
double onBranch(double angle) {
    if (angle < -kPi + kCutNoise) return kPi;
    return angle + 0.0;  // −0 + 0 = +0
}

struct Decomposition {
    Vec3 angles{0.0};
    bool lock = false;
};

// R = R_i(a1) R_j(a2) R_l(a3) with l = k (Tait–Bryan, k the axis not i or j) or l = i
// (proper Euler). s = +1 when (i, j, k) is cyclic, so that e_i × e_j = s e_k and
// R_i(t) e_j = cos t e_j + s sin t e_k.
Decomposition decomposeIntrinsic(const Mat3& m, int i, int j, bool proper) {
    auto R = [&](int row, int col) { return m[col][row]; };
    const int k = 3 - i - j;
    const double s = (j == (i + 1) % 3) ? 1.0 : -1.0;
    Decomposition d;
    if (!proper) {
        // R_ik = s sin a2,  R_jk = −s sin a1 cos a2,  R_kk = cos a1 cos a2,
        // R_ij = −s cos a2 sin a3,  R_ii = cos a2 cos a3.
        // a2 from atan2 rather than asin(R_ik): accurate near ±90° too.
        const double cosA2 = std::hypot(R(i, i), R(i, j));
        d.angles[1] = std::atan2(s * R(i, k), cosA2);
        d.lock = cosA2 < kLockWidth;
        if (!d.lock) d.angles[0] = std::atan2(-s * R(j, k), R(k, k));
    } else {
        // Column i = R_i(a1) R_j(a2) e_i: R_ii = cos a2, R_ji = sin a2 sin a1,
        // R_ki = −s sin a2 cos a1.
        const double sinA2 = std::hypot(R(j, i), R(k, i));
        d.angles[1] = std::atan2(sinA2, R(i, i));
        d.lock = sinA2 < kLockWidth;
        if (!d.lock) d.angles[0] = std::atan2(R(j, i), -s * R(k, i));
    }
    if (d.lock) {
        // R = R_i(a1) R_j(a2) R_l(a3) depends on a1 ± a3 only. Put it all in a1 (a3 = 0):
        // then R e_j = R_i(a1) e_j, so R_jj = cos a1, R_kj = s sin a1.
        d.angles[0] = onBranch(std::atan2(s * R(k, j), R(j, j)));
        d.angles[2] = 0.0;
        return d;
    }
    d.angles[0] = onBranch(d.angles[0]);
    // a3 from row j of M = R_i(a1)ᵀ R = R_j(a2) R_l(a3), which is row j of R_l(a3), using
    // column j of R_i(a1) = c1 e_j + s s1 e_k: M_jc = c1 R_jc + s s1 R_kc.
    //   Tait–Bryan (l = k): M_ji = s sin a3, M_jj = cos a3.
    //   proper (l = i):     M_jk = −s sin a3, M_jj = cos a3.
    // Near the lock a1 comes from entries of size cos a2 (sin a2) and loses ε/cos a2; reading
    // a3 from entries of that size would lose as much independently, and the rebuilt rotation
    // with it (1e-10 at cos a2 = 1e-6). Read this way, a3 absorbs a1's error and the rebuilt
    // rotation stays at rounding level.
    const double c1 = std::cos(d.angles[0]), s1 = std::sin(d.angles[0]);
    const double mjj = c1 * R(j, j) + s * s1 * R(k, j);
    if (!proper) {
        const double mji = c1 * R(j, i) + s * s1 * R(k, i);
        d.angles[2] = onBranch(std::atan2(s * mji, mjj));
    } else {
        const double mjk = c1 * R(j, k) + s * s1 * R(k, k);
        d.angles[2] = onBranch(std::atan2(-s * mjk, mjj));
    }
    return d;
}

using O = EulerOrder;
constexpr EnumNames<EulerOrder, 12> kEulerOrderNames{
    {{O::XYZ, "XYZ"}, {O::XZY, "XZY"}, {O::YXZ, "YXZ"}, {O::YZX, "YZX"}, {O::ZXY, "ZXY"}, {O::ZYX, "ZYX"},
     {O::XYX, "XYX"}, {O::XZX, "XZX"}, {O::YXY, "YXY"}, {O::YZY, "YZY"}, {O::ZXZ, "ZXZ"}, {O::ZYZ, "ZYZ"}}};
}  // namespace

std::optional<EulerOrder> parseEulerOrder(std::string_view name) {
    std::string upper(name);
    for (char& c : upper) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
    return valueNamed(kEulerOrderNames, upper);
}

std::optional<EulerConvention> parseEulerSequence(std::string_view name) {
    const auto order = parseEulerOrder(name);
    if (!order) return std::nullopt;
    const auto isUpper = [](char c) { return c >= 'A' && c <= 'Z'; };
    const std::size_t upper = static_cast<std::size_t>(std::count_if(name.begin(), name.end(), isUpper));
    if (upper == name.size()) return intrinsic(*order);
    if (upper == 0) return extrinsic(*order);
    return std::nullopt;
}

std::string_view toString(EulerOrder order) { return nameOf(kEulerOrderNames, order); }

bool isProperEuler(EulerOrder order) {
    const std::string_view name = toString(order);
    return name[0] == name[2];
}

int eulerAxis(EulerOrder order, int n) {
    return toString(order)[static_cast<std::size_t>(n)] - 'X';
}

std::string toString(const EulerConvention& convention) {
    return std::string(convention.frame == EulerFrame::Intrinsic ? "intrinsic " : "extrinsic ") +
           std::string(toString(convention.order));
}

std::string eulerFormula(const EulerConvention& c) {
    const std::string_view n = toString(c.order);
    auto factor = [&](int turn) {
        const char axis = static_cast<char>(std::tolower(static_cast<unsigned char>(n[turn])));
        return std::string("R") + axis + "(a" + std::to_string(turn + 1) + ")";
    };
    if (c.frame == EulerFrame::Intrinsic) return "R = " + factor(0) + " " + factor(1) + " " + factor(2);
    return "R = " + factor(2) + " " + factor(1) + " " + factor(0);
}

double singularMiddleAngle(EulerOrder order, double a2) {
    if (isProperEuler(order)) return a2 < kPi / 2 ? 0.0 : kPi;
    return a2 >= 0.0 ? kPi / 2 : -kPi / 2;
}

Quat fromEuler(const Vec3& angles, EulerConvention c) {
    const Quat q1 = aboutAxis(eulerAxis(c.order, 0), angles[0]);
    const Quat q2 = aboutAxis(eulerAxis(c.order, 1), angles[1]);
    const Quat q3 = aboutAxis(eulerAxis(c.order, 2), angles[2]);
    return c.frame == EulerFrame::Intrinsic ? q1 * q2 * q3 : q3 * q2 * q1;
}

Quat fromEuler(const Vec3& angles, EulerOrder order) {
    return fromEuler(angles, intrinsic(order));
}

EulerAngles toEuler(const Quat& unitQ, EulerConvention c) {
    const Mat3 m = toMat3(normalize(unitQ));
    const int i = eulerAxis(c.order, 0), j = eulerAxis(c.order, 1), l = eulerAxis(c.order, 2);
    const bool proper = isProperEuler(c.order);
    EulerAngles e;
    e.order = c.order;
    e.frame = c.frame;
    if (c.frame == EulerFrame::Intrinsic) {
        const Decomposition d = decomposeIntrinsic(m, i, j, proper);
        e.angles = d.angles;
        e.gimbalLock = d.lock;
        return e;
    }
    // Extrinsic (i, j, l): R = R_l(a3) R_j(a2) R_i(a1), the intrinsic (l, j, i) with the
    // angles reversed.
    const Decomposition d = decomposeIntrinsic(m, l, j, proper);
    e.angles = {d.angles[2], d.angles[1], d.angles[0]};
    e.gimbalLock = d.lock;
    if (d.lock) {
        // a3 = 0 and all of the turn in a1: R = R_j(a2) R_i(a1), whose row j is row j of
        // R_i(a1) = (R_i(−a1) e_j)ᵀ: R_jj = cos a1, R_jk = −s sin a1 (s as in the intrinsic case).
        auto R = [&](int row, int col) { return m[col][row]; };
        const int k = 3 - i - j;
        const double s = (j == (i + 1) % 3) ? 1.0 : -1.0;
        e.angles[0] = onBranch(std::atan2(-s * R(j, k), R(j, j)));
        e.angles[2] = 0.0;
    }
    return e;
}

EulerAngles toEuler(const Quat& unitQ, EulerOrder order) {
    return toEuler(unitQ, intrinsic(order));
}

}  // namespace rotlab
