// Euler angles, intrinsic, in all six orders. Order "XYZ" means R = Rx(a1) Ry(a2) Rz(a3):
// a1 about the first letter's axis. Angles in radians.
#pragma once

#include "math/quat.h"

#include <array>
#include <optional>
#include <string_view>

namespace rotlab {

enum class EulerOrder { XYZ, XZY, YXZ, YZX, ZXY, ZYX };
std::optional<EulerOrder> parseEulerOrder(std::string_view name);  // "XYZ", ... (case-insensitive)
std::string_view toString(EulerOrder order);
inline constexpr std::array<EulerOrder, 6> kAllEulerOrders = {
    EulerOrder::XYZ, EulerOrder::XZY, EulerOrder::YXZ,
    EulerOrder::YZX, EulerOrder::ZXY, EulerOrder::ZYX};

struct EulerAngles {
    Vec3 angles{0.0};  // (a1, a2, a3) about the order's first, second, third axis
    EulerOrder order = EulerOrder::XYZ;
    // The middle angle is ±90° (within 1e-9 rad): a1 and a3 turn about the same axis, so only
    // their sum (or difference) is determined; we return a3 = 0 and put it all in a1.
    bool gimbalLock = false;
};

// R = R_first(a1) R_second(a2) R_third(a3) as a quaternion: Q_first(a1) Q_second(a2) Q_third(a3).
Quat fromEuler(const Vec3& angles, EulerOrder order = EulerOrder::XYZ);
// The angles (a1, a3 ∈ (−π, π], a2 ∈ [−π/2, π/2]) that rebuild unit Q in this order.
EulerAngles toEuler(const Quat& unitQ, EulerOrder order = EulerOrder::XYZ);

}  // namespace rotlab
