// Keyframe splines: more than two keys. Keys c_0 … c_{N−1} (2 ≤ N ≤ kMaxSplineKeys) sit at
// times t_0 < t_1 < … < t_{N−1}: 0, 1, …, N−1 unless given (a recording's seconds). At time
// T ∈ [t_0, t_{N−1}] the segment i is the one with t_i ≤ T < t_{i+1} (found by binary search,
// O(log N); the last key belongs to the last segment, i ≤ N−2) and u = (T − t_i)/h_i ∈ [0, 1]
// with h_i = t_{i+1} − t_i (uniform times: u = T − i). Three schemes on unit quaternions:
//
//   slerp        piecewise slerp(c_i, c_{i+1}, u), short way: constant speed within a
//                segment, a jump in angular velocity at every interior key.
//   catmull-rom  (CS175) the Bézier curve c_i, d_i, e_{i+1}, c_{i+1} by de Casteljau with
//                short-way slerp in place of lerp, X_i = c_{i+1} c_{i−1}⁻¹ (powers the short
//                way), phantoms c_{−1} = c_0, c_N = c_{N−1} (h_{−1} = h_0, h_{N−1} = h_{N−2}):
//                  d_i = X_i^{a_i} c_i,   e_i = X_i^{−b_i} c_i,
//                  a_i = h_i/(3(h_{i−1} + h_i)),   b_i = h_{i−1}/(3(h_{i−1} + h_i)),
//                1/6 and 1/6 for uniform times. Why: a Bézier segment leaves c_i with angular
//                velocity 3·2 log(d_i c_i⁻¹)/h_i per unit of time and arrives at c_{i+1} with
//                3·2 log(c_{i+1} e_{i+1}⁻¹)/h_i; both are then 2 log(X_i)/(h_{i−1} + h_i) at
//                key i (the chord's rotation over the time it spans), so ω⃗ is continuous in
//                rad/s at every key whatever the spacing.
//   squad        (Shoemake) on sign-aligned keys: slerp(slerp(c_i, c_{i+1}, u),
//                slerp(s⁺_i, s⁻_{i+1}, u), 2u(1−u)), every slerp direct (no sign flips). With
//                L⁺_i = log(c_i⁻¹ c_{i+1}), L⁻_i = log(c_i⁻¹ c_{i−1}) and the key's velocity
//                V_i = (L⁺_i − L⁻_i)/(h_{i−1} + h_i) (body frame, per unit of time):
//                  s⁺_i = c_i exp((h_i V_i − L⁺_i)/2),   s⁻_i = c_i exp(−(h_{i−1} V_i + L⁻_i)/2),
//                s^±_0 = c_0, s^±_{N−1} = c_{N−1}. For uniform times both are Shoemake's
//                s_i = c_i exp(−(L⁺_i + L⁻_i)/4). Why: segment i leaves c_i with body
//                velocity (L⁺_i + 2 log(c_i⁻¹ s⁺_i))/h_i and segment i−1 arrives with
//                −(L⁻_i + 2 log(c_i⁻¹ s⁻_i))/h_{i−1} (the outer weight 2u(1−u) has slope ±2
//                at the ends); both are V_i, so ω⃗ is continuous in rad/s at every key.
//
// Catmull-Rom and squad have continuous angular velocity at the keys; piecewise slerp does
// not. For the other panes the same keys are interpolated per channel (matrix entries, Euler
// angles, translations) by piecewise lerp or by Catmull-Rom on each channel (the same
// construction on a line: p_i + h_i v_i/3, p_{i+1} − h_i v_{i+1}/3 with v_i = (p_{i+1} −
// p_{i−1})/(h_{i−1} + h_i)).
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
inline constexpr std::size_t kMaxSplineKeys = 100000;

// Where time T falls: segment i and the fraction u of it.
struct SplineTime {
    std::size_t segment = 0;  // i, 0 ≤ i ≤ N−2
    double u = 0.0;           // (T − t_i)/(t_{i+1} − t_i) ∈ [0, 1]
};
// Uniform times: i = min(⌊T⌋, N−2), u = T − i. Throws MathError unless 2 ≤ N ≤
// kMaxSplineKeys and T ∈ [0, N−1].
SplineTime splineTime(std::size_t keyCount, double t);
// Times t_0 < … < t_{N−1} (empty: uniform, as above): i the last with t_i ≤ T (binary search,
// at most N−2), u = (T − t_i)/(t_{i+1} − t_i). Throws MathError for T outside [t_0, t_{N−1}].
SplineTime splineTime(std::span<const double> times, std::size_t keyCount, double t);
// MathError unless `times` is empty or holds keyCount finite, strictly increasing times.
void checkSplineTimes(std::span<const double> times, std::size_t keyCount);

// A quaternion spline: its keys and the scheme's control points, computed once from the keys.
struct QuatSpline {
    SplineScheme scheme = SplineScheme::Slerp;
    std::vector<Quat> keys;   // c_i normalized (squad: also sign-aligned, c_i·c_{i+1} ≥ 0)
    std::vector<Quat> outer;  // catmull-rom: d_i; squad: s⁺_i; slerp: empty
    std::vector<Quat> inner;  // catmull-rom: e_i; squad: s⁻_i; slerp: empty
    std::vector<double> times;  // t_i as given; empty: 0 … N−1
};
// t_0 and t_{N−1}: 0 and N−1 for uniform times.
double startTime(const QuatSpline& spline);
double endTime(const QuatSpline& spline);

// The CS175 control points of every key: d_i = X_i^{1/6} c_i, e_i = X_i^{−1/6} c_i with
// X_i = c_{i+1} c_{i−1}⁻¹ powered the short way, phantoms c_{−1} = c_0, c_N = c_{N−1}.
struct CatmullRomControls {
    std::vector<Quat> d, e;
};
CatmullRomControls catmullRomControls(std::span<const Quat> unitKeys);
// The same at times t_i (the exponents a_i, −b_i at the top of this file; empty: uniform).
CatmullRomControls catmullRomControls(std::span<const Quat> unitKeys, std::span<const double> times);
// c'_0 = c_0, c'_{i+1} = ±c_{i+1} with c'_i·c'_{i+1} ≥ 0 (each key's antipode as needed; the
// same rotations).
std::vector<Quat> alignSigns(std::span<const Quat> unitKeys);
// Shoemake's inner points on aligned keys: s_i = c_i exp(−(log(c_i⁻¹ c_{i+1}) +
// log(c_i⁻¹ c_{i−1}))/4) for 0 < i < N−1, s_0 = c_0, s_{N−1} = c_{N−1}.
std::vector<Quat> squadControls(std::span<const Quat> alignedUnitKeys);
// s⁺_i and s⁻_i at times t_i (the top of this file; equal, and squadControls', for uniform times).
struct SquadControls {
    std::vector<Quat> out, in;  // s⁺_i, s⁻_i
};
SquadControls squadControls(std::span<const Quat> alignedUnitKeys, std::span<const double> times);

// The spline through `keys` (each normalized first; one unit to rounding, | |q|² − 1 | ≤ 4 ε,
// is kept bit for bit). Every scheme passes exactly through its keys: evaluate(spline, k) is
// keys[k] bit for bit, up to the sign it arrives with (slerp's exact ends). Throws MathError
// unless 2 ≤ N ≤ kMaxSplineKeys and every key is finite and non-zero (the message names the key
// by index). `times` (empty: 0 … N−1) as checkSplineTimes requires.
QuatSpline makeQuatSpline(std::span<const Quat> keys, SplineScheme scheme, std::span<const double> times = {});
// Key k replaced by `key` in place, as makeQuatSpline of the changed keys would hold it, bit for
// bit: the key and the control points of keys k−1 … k+1 (each depends on its neighbours only),
// O(1). False, and the spline unchanged, where the change is not local: under squad a key whose
// successor would then need the other sign (alignSigns would flip every later key); build anew
// then. Throws MathError for a zero or non-finite key, or k ≥ N.
bool replaceSplineKey(QuatSpline& spline, std::size_t k, const Quat& key);
// q(T) = segment i's formula at u (see the top of this file), i and u as splineTime says.
// Throws MathError for T outside [t_0, t_{N−1}].
Quat evaluate(const QuatSpline& spline, double t);
// Segment i's formula at any real u (u outside [0, 1] continues the same formula, which the
// one-sided derivatives at the keys use). Throws MathError unless i ≤ N−2.
Quat evaluateSegment(const QuatSpline& spline, std::size_t segment, double u);

// The motion at one time: ω⃗ = 2 vec(q' q⁻¹), the angular velocity in world coordinates
// (radians per unit of T: per second for a recording's times, per key spacing for uniform
// ones), and its derivative.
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
// in rad per unit u and per unit u², for keys up to 120° apart; divided by h_i and h_i², per
// unit T.
SplineSample sampleAt(const QuatSpline& spline, double t);
// K samples at T_j = t_0 + j (t_{N−1} − t_0)/(K−1), j = 0 … K−1. Throws MathError when K < 2.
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
// `times` as splineTime's (empty: uniform).
template <class V>
V lerpPiecewise(std::span<const V> keys, double t, std::span<const double> times = {});
// p(T) = the cubic Bézier p_i, p_i + h_i v_i/3, p_{i+1} − h_i v_{i+1}/3, p_{i+1} in Bernstein
// form, v_i = (p_{i+1} − p_{i−1})/(h_{i−1} + h_i), phantoms p_{−1} = p_0, p_N = p_{N−1}
// (h_{−1} = h_0, h_{N−1} = h_{N−2}): the CS175 construction on a line; for uniform times
// p_i + (p_{i+1} − p_{i−1})/6, p_{i+1} − (p_{i+2} − p_i)/6. Velocity continuous at the keys.
template <class V>
V catmullRomPiecewise(std::span<const V> keys, double t, std::span<const double> times = {});
// lerpPiecewise or catmullRomPiecewise, as `scheme` says.
template <class V>
V channelSpline(std::span<const V> keys, ChannelScheme scheme, double t, std::span<const double> times = {});

// M(T) = the channel spline of the matrices R(c_i), entrywise; with det M and ‖MᵀM − I‖_F
// (NOT a rotation in general).
MatrixLerp matrixSpline(std::span<const Quat> unitKeys, ChannelScheme scheme, double t,
                        std::span<const double> times = {});
// e(T) = the channel spline of euler(c_i) in `order`, each angle a channel; recomposed.
// (EulerLerp's a and b hold the decompositions of the segment's two keys.)
EulerLerp eulerSpline(std::span<const Quat> unitKeys, ChannelScheme scheme, double t,
                      EulerOrder order = EulerOrder::XYZ, std::span<const double> times = {});
// Keyed Rbts: the rotation by `scheme`, the translation by channelSchemeFor(scheme)
// (piecewise linear with slerp, Catmull-Rom with catmull-rom and squad). Builds the
// QuatSpline on every call (O(N)); keep one QuatSpline where that matters.
Rbt rbtSpline(std::span<const Rbt> keys, SplineScheme scheme, double t, std::span<const double> times = {});

// ---- template definitions -----------------------------------------------------------------

template <class V>
V lerpPiecewise(std::span<const V> keys, double t, std::span<const double> times) {
    const SplineTime s = splineTime(times, keys.size(), t);
    return (1.0 - s.u) * keys[s.segment] + s.u * keys[s.segment + 1];
}

template <class V>
V catmullRomPiecewise(std::span<const V> keys, double t, std::span<const double> times) {
    const SplineTime s = splineTime(times, keys.size(), t);
    const std::size_t i = s.segment, last = keys.size() - 1;
    const V& before = keys[i == 0 ? 0 : i - 1];
    const V& p0 = keys[i];
    const V& p3 = keys[i + 1];
    const V& after = keys[std::min(i + 2, last)];
    V p1 = p0 + (1.0 / 6.0) * (p3 - before);
    V p2 = p3 - (1.0 / 6.0) * (after - p0);
    if (!times.empty()) {
        const double h = times[i + 1] - times[i];
        const double hBefore = i == 0 ? h : times[i] - times[i - 1];
        const double hAfter = i + 2 > last ? h : times[i + 2] - times[i + 1];
        if (hBefore != h || hAfter != h) {  // equal spacings: exactly the uniform points
            p1 = p0 + (h / (3.0 * (hBefore + h))) * (p3 - before);
            p2 = p3 - (h / (3.0 * (h + hAfter))) * (after - p0);
        }
    }
    const double u = s.u, v = 1.0 - u;
    return (v * v * v) * p0 + (3.0 * u * v * v) * p1 + (3.0 * u * u * v) * p2 + (u * u * u) * p3;
}

template <class V>
V channelSpline(std::span<const V> keys, ChannelScheme scheme, double t, std::span<const double> times) {
    return scheme == ChannelScheme::Lerp ? lerpPiecewise(keys, t, times) : catmullRomPiecewise(keys, t, times);
}

}  // namespace rotlab
