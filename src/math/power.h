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
// The antipode a path powers: Direct → Q; Short → ±Q with w ≥ 0; Long → ±Q with w ≤ 0.
// At an exact flip (w = ±0) both antipodes qualify: short keeps Q (turns about v̂) and long
// takes −Q (turns about −v̂), so the two ways always turn opposite ways, as the notes say
// Q and −Q do; only θ = 0 (no axis) has one way.
Quat poweredRepresentative(const Quat& unitQ, PowerPath path);
// Q^α along the short way: poweredRepresentative(Q, Short)^α. A flip keeps v's sign.
Quat powShortWay(const Quat& unitQ, double alpha);
// Q^α along the long way: poweredRepresentative(Q, Long)^α. A flip takes −Q: about −v̂.
Quat powLongWay(const Quat& unitQ, double alpha);
// Dispatch on a PowerPath chosen at run time (the CLI, the UI's toggle).
Quat pow(const Quat& unitQ, double alpha, PowerPath path);

// log Q = [0, v̂ θ/2], θ/2 = atan2(|v|, w), Q as given (unit): the direct path, as pow takes it
// (Q^α = exp(α log Q)). θ → 0: (θ/2)/|v| → 1/w, no branch. No axis: log [1, 0] = 0 and
// log [−1, 0] = [0, π x̂] (pow's axis for a full turn).
Quat quatLog(const Quat& unitQ);
// exp [w, u] = e^w [cos|u|, û sin|u|]; exp [w, 0] = [e^w, 0]. exp(log Q) = Q for unit Q.
Quat quatExp(const Quat& q);

// slerp(a, b, α) = (b a⁻¹)^α a, short way (the default of the notes' moral). Inline: the hot
// path of the panes and the benchmark (see below). Every slerp below ends exactly on its keys:
// α = 0 gives a and α = 1 gives b, bit for bit (−b where the path takes b's antipode: the
// short way when a·b < 0, the long way when a·b ≥ 0).
inline Quat slerp(const Quat& unitA, const Quat& unitB, double alpha);
// slerp along the transition b a⁻¹ exactly as given (the long way when (b a⁻¹).w < 0).
Quat slerpDirect(const Quat& unitA, const Quat& unitB, double alpha);
// slerp the long way round: (b a⁻¹ with w ≤ 0)^α a.
Quat slerpLongWay(const Quat& unitA, const Quat& unitB, double alpha);
Quat slerp(const Quat& unitA, const Quat& unitB, double alpha, PowerPath path);

// nlerp(a, b, α) = normalize((1−α) a + α b'), b' = ±b picked as the path says (short: a·b' ≥ 0
// keeping b at a·b = 0; long: a·b' ≤ 0 negating b at a·b = 0). Not constant speed; for
// comparison. Throws MathError if the blend is zero.
Quat nlerp(const Quat& unitA, const Quat& unitB, double alpha, PowerPath path = PowerPath::Short);

// ---- inline definitions -------------------------------------------------------------------

inline Quat slerp(const Quat& unitA, const Quat& unitB, double alpha) {
    // (b a⁻¹)^α a, short way, with the last product folded in by an identity of unit a:
    //   (b a⁻¹)^α a = [cos(αθ/2), v̂ sin(αθ/2)] a = cos(αθ/2) a + sin(αθ/2)/|v| · [0, v] a,
    //   [0, v] a = (b a⁻¹ − [w, 0]) a = b − w a,   w = (b a⁻¹).w = a·b,   |v| = |b − w a|.
    // So the transition b a⁻¹ is never multiplied out: one dot product, one atan2 and one
    // sincos, against glm::slerp's acos and three sines; and one rounded product fewer.
    // Short way: the antipode of b a⁻¹ with w ≥ 0, i.e. b' = ±b with a·b' ≥ 0 (w = 0 keeps
    // b, as pow keeps a flip's sign). A multiplication by ±1, not a branch: random data
    // would mispredict it half the time.
    const double d = dot(unitA, unitB);
    const double sign = d < 0.0 ? -1.0 : 1.0;
    const double w = sign * d;  // cos(θ/2) ≥ 0
    const Quat b = sign * unitB;
    // The ends exactly: at α = 1 the short way arrives at b' itself (cos(atan2(s, w)) would
    // round); at α = 0 the formula below gives a exactly (c = 1, k = 0).
    if (alpha == 1.0) return b;
    const Quat u{b.w - w * unitA.w, b.x - w * unitA.x, b.y - w * unitA.y, b.z - w * unitA.z};
    const double s2 = norm2(u);  // |v|² = sin²(θ/2)
    if (!(s2 >= 0x1p-1000) || !(std::abs(alpha) <= 2.0)) {
        // No axis (b = ±a), or |v|² near underflow: pow's general code has the limits. So
        // does a large |α|: here u's rounding (~ε absolute) is scaled by sin(αθ/2)/|v|, which
        // is ~α ε for |α| ≤ 2 but up to ε/|v| beyond (not unit); pow divides v by its own
        // length and reduces αθ/2 exactly, so every finite α stays unit.
        return powShortWay(unitB * conjugate(unitA), alpha) * unitA;
    }
    const double s = std::sqrt(s2);
    const double halfAngle = alpha * std::atan2(s, w);  // αθ/2, θ/2 ∈ (0, π/2] as in pow
    const double c = std::cos(halfAngle), k = std::sin(halfAngle) / s;
    return {c * unitA.w + k * u.w, c * unitA.x + k * u.x, c * unitA.y + k * u.y,
            c * unitA.z + k * u.z};
}

}  // namespace rotlab
