// Euler angles: 12 axis sequences × intrinsic/extrinsic = 24 conventions. Angles in radians.
//   intrinsic "XYZ": R = Rx(a1) Ry(a2) Rz(a3) — a1 about x, then a2 about the moved y, then a3
//                    about the twice-moved z;
//   extrinsic "XYZ": R = Rz(a3) Ry(a2) Rx(a1) — a1 about the fixed x, then a2 about the fixed
//                    y, then a3 about the fixed z.
// Extrinsic (i, j, k) with (a1, a2, a3) is intrinsic (k, j, i) with (a3, a2, a1): the same
// matrices, multiplied in the other order.
#pragma once

#include "math/quat.h"

#include <array>
#include <optional>
#include <string>
#include <string_view>

namespace rotlab {

// The axis sequence: six Tait–Bryan (three distinct axes) and six proper Euler (first = last).
enum class EulerOrder { XYZ, XZY, YXZ, YZX, ZXY, ZYX, XYX, XZX, YXY, YZY, ZXZ, ZYZ };
std::optional<EulerOrder> parseEulerOrder(std::string_view name);  // "XYZ", ... (case-insensitive)
std::string_view toString(EulerOrder order);
inline constexpr std::array<EulerOrder, 12> kAllEulerOrders = {
    EulerOrder::XYZ, EulerOrder::XZY, EulerOrder::YXZ, EulerOrder::YZX,
    EulerOrder::ZXY, EulerOrder::ZYX, EulerOrder::XYX, EulerOrder::XZX,
    EulerOrder::YXY, EulerOrder::YZY, EulerOrder::ZXZ, EulerOrder::ZYZ};
// Proper Euler: the first and third axis are the same (XYX, ..., ZYZ).
bool isProperEuler(EulerOrder order);
// The coordinate axis (0 = x, 1 = y, 2 = z) of the n-th turn, n = 0, 1, 2.
int eulerAxis(EulerOrder order, int n);

// Whether the turns are about the moving (intrinsic) or the fixed (extrinsic) axes.
enum class EulerFrame { Intrinsic, Extrinsic };

// A convention: the sequence and the frame. "XYZ" alone means intrinsic, as before.
struct EulerConvention {
    EulerOrder order = EulerOrder::XYZ;
    EulerFrame frame = EulerFrame::Intrinsic;
    friend bool operator==(const EulerConvention&, const EulerConvention&) = default;
};
inline constexpr EulerConvention intrinsic(EulerOrder order) { return {order, EulerFrame::Intrinsic}; }
inline constexpr EulerConvention extrinsic(EulerOrder order) { return {order, EulerFrame::Extrinsic}; }
// SciPy's sequence names (Rotation.from_euler): "XYZ" (upper case) is intrinsic XYZ, "xyz"
// (lower case) extrinsic XYZ; mixed case ("xYz") or an unknown order: nullopt.
std::optional<EulerConvention> parseEulerSequence(std::string_view name);
// "intrinsic XYZ", "extrinsic ZYZ".
std::string toString(const EulerConvention& convention);
// "R = Rx(a1) Ry(a2) Rz(a3)" (intrinsic) or "R = Rz(a3) Ry(a2) Rx(a1)" (extrinsic XYZ).
std::string eulerFormula(const EulerConvention& convention);
// The singular value of the middle angle nearest a2: ±π/2 (Tait–Bryan) or 0 / π (proper).
double singularMiddleAngle(EulerOrder order, double a2);

struct EulerAngles {
    Vec3 angles{0.0};  // (a1, a2, a3): a1 the first turn (about the order's first letter)
    EulerOrder order = EulerOrder::XYZ;
    EulerFrame frame = EulerFrame::Intrinsic;
    // The middle angle is singular (±90° Tait–Bryan, 0° or 180° proper; within 1e-9 rad):
    // the first and third turn are about one axis, so only their sum (or difference) is
    // determined; we return a3 = 0 and put it all in a1 (intrinsic and extrinsic alike).
    bool gimbalLock = false;
    EulerConvention convention() const { return {order, frame}; }
};

// Intrinsic: R = R_first(a1) R_second(a2) R_third(a3); extrinsic: R = R_third(a3)
// R_second(a2) R_first(a1); as a quaternion, the same product of Q_axis(angle) = [cos ½a, sin ½a e].
Quat fromEuler(const Vec3& angles, EulerConvention convention);
Quat fromEuler(const Vec3& angles, EulerOrder order = EulerOrder::XYZ);  // intrinsic
// The angles that rebuild unit Q: a1, a3 ∈ (−π, π]; a2 ∈ [−π/2, π/2] (Tait–Bryan) or [0, π]
// (proper Euler). Rounding noise never moves an angle across its branch cut: an angle within
// 8 ulps of −π reads π, and −0 reads 0.
EulerAngles toEuler(const Quat& unitQ, EulerConvention convention);
EulerAngles toEuler(const Quat& unitQ, EulerOrder order = EulerOrder::XYZ);  // intrinsic

}  // namespace rotlab
