// The power operator of the notes and the interpolations built on it.
//
//   [cos(θ/2), â sin(θ/2)]^α = [cos(αθ/2), â sin(αθ/2)],   θ/2 = atan2(|v|, w)
//
// Q and −Q are the same rotation but power different ways: the one with w ≥ 0 turns the
// short way (|θ| ≤ π), the one with w ≤ 0 the long way. The three paths are named:
#pragma once

#include "math/quat.h"

#include <cmath>

#include <optional>
#include <string_view>

namespace rotlab {

enum class PowerPath {
    Direct,  // power Q exactly as given: w < 0 goes the long way
    Short,   // first pick the antipode with w ≥ 0
    Long,    // first pick the antipode with w ≤ 0
};
std::optional<PowerPath> parsePowerPath(std::string_view name);  // "direct" | "short" | "long"
std::string_view toString(PowerPath path);

// Q^α = [cos(αθ/2), v̂ sin(αθ/2)], θ/2 = atan2(|v|, w), Q as given (unit).
// θ → 0 uses the limit sin(αθ/2)/|v| → α/|Q|; at w = 0 (a flip, θ = π) the power turns ccw
// about v̂ (the given sign of v). w = −1 (a full 2π turn with no axis) turns about x.
Quat pow(const Quat& unitQ, double alpha);
// Q^α along the short way: (Q or −Q, whichever has w ≥ 0)^α. A flip (w = 0) keeps v's sign.
Quat powShortWay(const Quat& unitQ, double alpha);
// Q^α along the long way: (Q or −Q, whichever has w ≤ 0)^α. A flip (w = 0) keeps v's sign.
Quat powLongWay(const Quat& unitQ, double alpha);
// Dispatch on a PowerPath chosen at run time (the CLI, the UI's toggle).
Quat pow(const Quat& unitQ, double alpha, PowerPath path);

// slerp(a, b, α) = (b a⁻¹)^α a, short way (the default of the notes' moral). Inline: the hot
// path of the panes and the benchmark (see below).
inline Quat slerp(const Quat& unitA, const Quat& unitB, double alpha);
// slerp along the transition b a⁻¹ exactly as given (the long way when (b a⁻¹).w < 0).
Quat slerpDirect(const Quat& unitA, const Quat& unitB, double alpha);
// slerp the long way round: (b a⁻¹ with w ≤ 0)^α a.
Quat slerpLongWay(const Quat& unitA, const Quat& unitB, double alpha);
Quat slerp(const Quat& unitA, const Quat& unitB, double alpha, PowerPath path);

// nlerp(a, b, α) = normalize((1−α) a + α b'), b' = ±b picked as the path says (short:
// a·b' ≥ 0). Not constant speed; for comparison. Throws MathError if the blend is zero.
Quat nlerp(const Quat& unitA, const Quat& unitB, double alpha, PowerPath path = PowerPath::Short);

// ---- inline definitions -------------------------------------------------------------------

inline Quat slerp(const Quat& unitA, const Quat& unitB, double alpha) {
    // (b a⁻¹)^α a with pow's w ≥ 0 branch written out, so the short way costs no call and no
    // branch but the antipode's sign: one atan2 and one sincos, like glm::slerp's acos and
    // three sines.
    Quat t = unitB * conjugate(unitA);  // b a⁻¹
    if (t.w < 0.0) t = -t;              // short way: the antipode with w ≥ 0
    const double s2 = t.x * t.x + t.y * t.y + t.z * t.z;
    if (!(s2 >= 0x1p-1000)) return pow(t, alpha) * unitA;  // no axis, or |v|² near underflow
    const double s = std::sqrt(s2);                        // |v| = sin(θ/2)
    const double halfAngle = std::atan2(s, t.w);           // θ/2 ∈ (0, π/2], as in pow
    const double k = std::sin(alpha * halfAngle) / s;      // sin(αθ/2)/|v|
    return Quat{std::cos(alpha * halfAngle), k * t.x, k * t.y, k * t.z} * unitA;
}

}  // namespace rotlab
