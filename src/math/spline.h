// Keyframe splines: more than two keys. Keys c_0 … c_{N−1} (2 ≤ N ≤ 64) sit at times
// 0, 1, …, N−1; at time T ∈ [0, N−1] the segment is i = ⌊T⌋ (the last key belongs to the last
// segment, i ≤ N−2) and u = T − i ∈ [0, 1]. Three schemes on unit quaternions:
//
//   slerp        piecewise slerp(c_i, c_{i+1}, u), short way: constant speed within a
//                segment, a jump in angular velocity at every interior key.
//   catmull-rom  (CS175) the Bézier curve c_i, d_i, e_{i+1}, c_{i+1} by de Casteljau with
//                short-way slerp in place of lerp, d_i = ((c_{i+1} c_{i−1}⁻¹)^{1/6}) c_i,
//                e_i = ((c_{i+1} c_{i−1}⁻¹)^{−1/6}) c_i, phantoms c_{−1} = c_0, c_N = c_{N−1}.
//   squad        (Shoemake) on sign-aligned keys: slerp(slerp(c_i, c_{i+1}, u),
//                slerp(s_i, s_{i+1}, u), 2u(1−u)), every slerp direct (no sign flips),
//                s_i = c_i exp(−(log(c_i⁻¹ c_{i+1}) + log(c_i⁻¹ c_{i−1}))/4), s_0 = c_0,
//                s_{N−1} = c_{N−1}.
//
// Catmull-Rom and squad have continuous angular velocity at the keys; piecewise slerp does
// not. For the other panes the same keys are interpolated per channel (matrix entries, Euler
// angles, translations) by piecewise lerp or by Catmull-Rom on each channel.
// Pure C++ and GLM: no GL, no UI.
#pragma once

#include "math/interpolation.h"
#include "math/quat.h"
#include "math/rbt.h"

#include <algorithm>
#include <cstddef>
#include <optional>
#include <span>
#include <string_view>
#include <vector>

namespace rotlab {

enum class SplineScheme { Slerp, CatmullRom, Squad };
std::optional<SplineScheme> parseSplineScheme(std::string_view name);  // "slerp" | "catmull-rom" | "squad"
std::string_view toString(SplineScheme scheme);

inline constexpr std::size_t kMinSplineKeys = 2;
inline constexpr std::size_t kMaxSplineKeys = 64;

// Where time T falls: segment i and the fraction u of it.
struct SplineTime {
    std::size_t segment = 0;  // i, 0 ≤ i ≤ N−2
    double u = 0.0;           // T − i ∈ [0, 1]
};
// i = min(⌊T⌋, N−2), u = T − i. Throws MathError unless 2 ≤ N ≤ 64 and T ∈ [0, N−1].
SplineTime splineTime(std::size_t keyCount, double t);

// A quaternion spline: its keys and the scheme's control points, computed once from the keys.
struct QuatSpline {
    SplineScheme scheme = SplineScheme::Slerp;
    std::vector<Quat> keys;   // c_i normalized (squad: also sign-aligned, c_i·c_{i+1} ≥ 0)
    std::vector<Quat> outer;  // catmull-rom: d_i; squad: s_i; slerp: empty
    std::vector<Quat> inner;  // catmull-rom: e_i; otherwise empty
};

// The CS175 control points of every key: d_i = X_i^{1/6} c_i, e_i = X_i^{−1/6} c_i with
// X_i = c_{i+1} c_{i−1}⁻¹ powered the short way, phantoms c_{−1} = c_0, c_N = c_{N−1}.
struct CatmullRomControls {
    std::vector<Quat> d, e;
};
CatmullRomControls catmullRomControls(std::span<const Quat> unitKeys);
// c'_0 = c_0, c'_{i+1} = ±c_{i+1} with c'_i·c'_{i+1} ≥ 0 (each key's antipode as needed; the
// same rotations).
std::vector<Quat> alignSigns(std::span<const Quat> unitKeys);
// Shoemake's inner points on aligned keys: s_i = c_i exp(−(log(c_i⁻¹ c_{i+1}) +
// log(c_i⁻¹ c_{i−1}))/4) for 0 < i < N−1, s_0 = c_0, s_{N−1} = c_{N−1}.
std::vector<Quat> squadControls(std::span<const Quat> alignedUnitKeys);

// The spline through `keys` (each normalized first; one unit to rounding, | |q|² − 1 | ≤ 4 ε,
// is kept bit for bit). Every scheme passes exactly through its keys: evaluate(spline, k) is
// keys[k] bit for bit, up to the sign it arrives with (slerp's exact ends). Throws MathError
// unless 2 ≤ N ≤ 64 and every key is finite and non-zero (the message names the key by index).
QuatSpline makeQuatSpline(std::span<const Quat> keys, SplineScheme scheme);
// q(T) = segment i's formula at u (see the top of this file), i = ⌊T⌋ as splineTime says.
// Throws MathError for T outside [0, N−1].
Quat evaluate(const QuatSpline& spline, double t);
// Segment i's formula at any real u (u outside [0, 1] continues the same formula, which the
// one-sided derivatives at the keys use). Throws MathError unless i ≤ N−2.
Quat evaluateSegment(const QuatSpline& spline, std::size_t segment, double u);

// The motion at one time: ω⃗ = 2 vec(q' q⁻¹), the angular velocity in world coordinates
// (radians per unit of T, the time between keys), and its derivative.
struct SplineSample {
    double t = 0.0;
    Quat q;
    Vec3 angularVelocity{0.0};      // ω⃗(T)
    Vec3 angularAcceleration{0.0};  // ω⃗'(T)
    double omega = 0.0;             // ω = |ω⃗|, the angular speed
    double omegaDot = 0.0;          // ω' = ω⃗·ω⃗'/|ω⃗| (|ω⃗'| where ω⃗ = 0): the speed's rate
};
// The sample at T, derivatives taken within T's segment (at an interior key T = k: segment
// k's, the limit from the right; at T = N−1 the last segment's, from the left). With
// g(δ) = 2 log(q_i(u+δ) q_i(u)⁻¹) (short way), g = ω⃗ δ + ω⃗' δ²/2 + O(δ³); five-point
// differences of g at δ = ±h, ±2h give ω⃗ to ~1e-11 (h = 2⁻¹¹) and ω⃗' to ~1e-8 (h = 2⁻⁹),
// in rad per unit T and per unit T², for keys up to 120° apart.
SplineSample sampleAt(const QuatSpline& spline, double t);
// K samples at T_j = j (N−1)/(K−1), j = 0 … K−1. Throws MathError when K < 2.
std::vector<SplineSample> sampleEvenly(const QuatSpline& spline, std::size_t count);

// ---- per-channel interpolation, for the matrix, Euler and translation panes --------------

enum class ChannelScheme {
    Lerp,        // piecewise (1−u) p_i + u p_{i+1}
    CatmullRom,  // each channel's Catmull-Rom (below)
};
// The per-channel counterpart of a rotation scheme: slerp ↔ lerp; catmull-rom and squad ↔
// Catmull-Rom (both have continuous velocity at the keys).
ChannelScheme channelSchemeFor(SplineScheme scheme);

// p(T) = (1−u) p_i + u p_{i+1}. V: double, Vec3, Mat3 (any type with V + V, double · V).
template <class V>
V lerpPiecewise(std::span<const V> keys, double t);
// p(T) = the cubic Bézier p_i, p_i + (p_{i+1} − p_{i−1})/6, p_{i+1} − (p_{i+2} − p_i)/6, p_{i+1}
// in Bernstein form, phantoms p_{−1} = p_0, p_N = p_{N−1}: the CS175 construction on a line.
template <class V>
V catmullRomPiecewise(std::span<const V> keys, double t);
// lerpPiecewise or catmullRomPiecewise, as `scheme` says.
template <class V>
V channelSpline(std::span<const V> keys, ChannelScheme scheme, double t);

// M(T) = the channel spline of the matrices R(c_i), entrywise; with det M and ‖MᵀM − I‖_F
// (NOT a rotation in general).
MatrixLerp matrixSpline(std::span<const Quat> unitKeys, ChannelScheme scheme, double t);
// e(T) = the channel spline of euler(c_i) in `order`, each angle a channel; recomposed.
// (EulerLerp's a and b hold the decompositions of the segment's two keys.)
EulerLerp eulerSpline(std::span<const Quat> unitKeys, ChannelScheme scheme, double t,
                      EulerOrder order = EulerOrder::XYZ);
// Keyed Rbts: the rotation by `scheme`, the translation by channelSchemeFor(scheme)
// (piecewise linear with slerp, Catmull-Rom with catmull-rom and squad). Builds the
// QuatSpline on every call (O(N)); keep one QuatSpline where that matters.
Rbt rbtSpline(std::span<const Rbt> keys, SplineScheme scheme, double t);

// ---- template definitions -----------------------------------------------------------------

template <class V>
V lerpPiecewise(std::span<const V> keys, double t) {
    const SplineTime s = splineTime(keys.size(), t);
    return (1.0 - s.u) * keys[s.segment] + s.u * keys[s.segment + 1];
}

template <class V>
V catmullRomPiecewise(std::span<const V> keys, double t) {
    const SplineTime s = splineTime(keys.size(), t);
    const std::size_t i = s.segment, last = keys.size() - 1;
    const V& before = keys[i == 0 ? 0 : i - 1];
    const V& p0 = keys[i];
    const V& p3 = keys[i + 1];
    const V& after = keys[std::min(i + 2, last)];
    const V p1 = p0 + (1.0 / 6.0) * (p3 - before);
    const V p2 = p3 - (1.0 / 6.0) * (after - p0);
    const double u = s.u, v = 1.0 - u;
    return (v * v * v) * p0 + (3.0 * u * v * v) * p1 + (3.0 * u * u * v) * p2 + (u * u * u) * p3;
}

template <class V>
V channelSpline(std::span<const V> keys, ChannelScheme scheme, double t) {
    return scheme == ChannelScheme::Lerp ? lerpPiecewise(keys, t) : catmullRomPiecewise(keys, t);
}

}  // namespace rotlab
