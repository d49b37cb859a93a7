#include "math/power.h"

#include <cmath>
#include <numbers>

namespace rotlab {

std::optional<PowerPath> parsePowerPath(std::string_view name) {
    if (name == "direct") return PowerPath::Direct;
    if (name == "short") return PowerPath::Short;
    if (name == "long") return PowerPath::Long;
    return std::nullopt;
}

std::string_view toString(PowerPath path) {
    switch (path) {
        case PowerPath::Direct: return "direct";
        case PowerPath::Short: return "short";
        case PowerPath::Long: return "long";
    }
    return "?";
}

Quat pow(const Quat& q, double alpha) {
    double s = std::sqrt(q.x * q.x + q.y * q.y + q.z * q.z);  // |v| = sin(θ/2)·|Q|
    if (s < 0x1p-500) {
        // |v|² may have underflowed (|v| < 1e-154): measure |v| at an exact scale of 2^600.
        const double x = 0x1p600 * q.x, y = 0x1p600 * q.y, z = 0x1p600 * q.z;
        s = 0x1p-600 * std::sqrt(x * x + y * y + z * z);
    }
    if (s == 0.0) {
        // No axis. w > 0: the identity, every power of it is itself. w < 0: −1, a full turn
        // (θ = 2π) about an axis nobody chose; we turn about x so the path is still a rotation.
        if (q.w >= 0.0) return Quat::identity();
        const double a = alpha * std::numbers::pi;
        return {std::cos(a), std::sin(a), 0.0, 0.0};
    }
    // θ/2 = atan2(|v|, w) ∈ (0, π]: well conditioned at every angle, unlike acos(w) near 0.
    const double halfAngle = alpha * std::atan2(s, q.w);  // αθ/2
    // â sin(αθ/2) = v · sin(αθ/2)/|v|. As θ → 0 both shrink together; the quotient stays
    // accurate for every s > 0 (it tends to α/|Q|), so no small-angle branch is needed.
    const double k = std::sin(halfAngle) / s;
    return {std::cos(halfAngle), k * q.x, k * q.y, k * q.z};
}

Quat powShortWay(const Quat& q, double alpha) { return pow(q.w < 0.0 ? -q : q, alpha); }

Quat powLongWay(const Quat& q, double alpha) { return pow(q.w > 0.0 ? -q : q, alpha); }

Quat pow(const Quat& q, double alpha, PowerPath path) {
    switch (path) {
        case PowerPath::Direct: return pow(q, alpha);
        case PowerPath::Short: return powShortWay(q, alpha);
        case PowerPath::Long: return powLongWay(q, alpha);
    }
    return pow(q, alpha);
}

Quat slerp(const Quat& a, const Quat& b, double alpha) {
    return powShortWay(b * conjugate(a), alpha) * a;
}

Quat slerpDirect(const Quat& a, const Quat& b, double alpha) {
    return pow(b * conjugate(a), alpha) * a;
}

Quat slerpLongWay(const Quat& a, const Quat& b, double alpha) {
    return powLongWay(b * conjugate(a), alpha) * a;
}

Quat slerp(const Quat& a, const Quat& b, double alpha, PowerPath path) {
    return pow(b * conjugate(a), alpha, path) * a;
}

Quat nlerp(const Quat& a, const Quat& b, double alpha, PowerPath path) {
    // The sign of b decides the way, as the sign of the transition's w does for slerp
    // ((b a⁻¹).w = a·b for unit quaternions).
    const double d = dot(a, b);
    Quat bb = b;
    if ((path == PowerPath::Short && d < 0.0) || (path == PowerPath::Long && d > 0.0)) bb = -b;
    return normalize((1.0 - alpha) * a + alpha * bb);
}

}  // namespace rotlab
