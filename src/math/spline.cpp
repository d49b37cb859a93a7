#include "math/spline.h"
#include "math/enum_names.h"

#include "math/power.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <glm/geometric.hpp>
#include <glm/matrix.hpp>
#include <string>

namespace rotlab {

namespace {
constexpr EnumNames<SplineScheme, 3> kSplineSchemeNames{
    {{SplineScheme::Slerp, "slerp"}, {SplineScheme::CatmullRom, "catmull-rom"}, {SplineScheme::Squad, "squad"}}};
}  // namespace

std::optional<SplineScheme> parseSplineScheme(std::string_view name) {
    return valueNamed(kSplineSchemeNames, name);
}

std::string_view toString(SplineScheme scheme) { return nameOf(kSplineSchemeNames, scheme); }

namespace {

void checkKeyCount(std::size_t n) {
    if (n < kMinSplineKeys || n > kMaxSplineKeys) {
        throw MathError("a spline needs 2 to " + std::to_string(kMaxSplineKeys) + " keys, got " + std::to_string(n));
    }
}

std::string numberText(double value) {
    char buf[40];
    std::snprintf(buf, sizeof buf, "%.17g", value);
    return buf;
}

}  // namespace

SplineTime splineTime(std::size_t keyCount, double t) {
    checkKeyCount(keyCount);
    const double last = static_cast<double>(keyCount - 1);
    if (!(t >= 0.0 && t <= last)) {
        throw MathError("time " + numberText(t) + " is outside [0, " + numberText(last) + "]");
    }
    const auto segment = std::min(static_cast<std::size_t>(std::floor(t)), keyCount - 2);
    return {segment, t - static_cast<double>(segment)};
}

void checkSplineTimes(std::span<const double> times, std::size_t keyCount) {
    if (times.empty()) return;
    if (times.size() != keyCount)
        throw MathError(std::to_string(times.size()) + " times for " + std::to_string(keyCount) + " keys");
    for (std::size_t i = 0; i < times.size(); ++i) {
        if (!std::isfinite(times[i])) throw MathError("time " + std::to_string(i) + " is not finite");
        if (i > 0 && !(times[i] > times[i - 1]))
            throw MathError("time " + std::to_string(i) + " (" + numberText(times[i]) + ") is not after time " +
                            std::to_string(i - 1) + " (" + numberText(times[i - 1]) + ")");
    }
}

SplineTime splineTime(std::span<const double> times, std::size_t keyCount, double t) {
    if (times.empty()) return splineTime(keyCount, t);
    checkKeyCount(keyCount);
    if (times.size() != keyCount) throw MathError(std::to_string(times.size()) + " times for " + std::to_string(keyCount) + " keys");
    if (!(t >= times.front() && t <= times.back())) {
        throw MathError("time " + numberText(t) + " is outside [" + numberText(times.front()) + ", " +
                        numberText(times.back()) + "]");
    }
    // The last i with t_i ≤ T, at most N−2: O(log N).
    const auto above = std::upper_bound(times.begin() + 1, times.end() - 1, t);
    const auto segment = static_cast<std::size_t>(above - times.begin()) - 1;
    const double u = (t - times[segment]) / (times[segment + 1] - times[segment]);
    return {segment, std::min(u, 1.0)};
}

double startTime(const QuatSpline& spline) { return spline.times.empty() ? 0.0 : spline.times.front(); }

double endTime(const QuatSpline& spline) {
    if (!spline.times.empty()) return spline.times.back();
    return spline.keys.empty() ? 0.0 : static_cast<double>(spline.keys.size() - 1);
}

namespace {

// Key i's Catmull-Rom points d_i, e_i (the exponents at the top of this file; uniform where the
// spacings on both sides are equal or there are no times). Keys unit, times checked.
void catmullRomControlAt(std::span<const Quat> c, std::span<const double> times, std::size_t i, Quat& d, Quat& e) {
    const std::size_t n = c.size();
    const Quat& before = c[i == 0 ? 0 : i - 1];   // c_{−1} = c_0
    const Quat& after = c[i + 1 == n ? i : i + 1];  // c_N = c_{N−1}
    const Quat x = after * conjugate(before);      // c_{i+1} c_{i−1}⁻¹
    if (!times.empty()) {
        const double hBefore = i == 0 ? times[1] - times[0] : times[i] - times[i - 1];
        const double hAfter = i + 1 == n ? times[n - 1] - times[n - 2] : times[i + 1] - times[i];
        if (hBefore != hAfter) {
            const double span = 3.0 * (hBefore + hAfter);
            d = powShortWay(x, hAfter / span) * c[i];
            e = powShortWay(x, -hBefore / span) * c[i];
            return;
        }
    }
    d = powShortWay(x, 1.0 / 6.0) * c[i];  // a_i = b_i = 1/6 exactly: the uniform points
    e = powShortWay(x, -1.0 / 6.0) * c[i];
}

// Key i's squad points s⁺_i, s⁻_i on aligned unit keys (the ends: the keys themselves).
void squadControlAt(std::span<const Quat> c, std::span<const double> times, std::size_t i, Quat& out, Quat& in) {
    if (i == 0 || i + 1 == c.size()) {
        out = in = c[i];
        return;
    }
    const Quat inv = conjugate(c[i]);  // c_i⁻¹ of a unit key
    const Quat forward = quatLog(inv * c[i + 1]);   // L⁺_i
    const Quat backward = quatLog(inv * c[i - 1]);  // L⁻_i
    const double hBefore = times.empty() ? 1.0 : times[i] - times[i - 1];
    const double hAfter = times.empty() ? 1.0 : times[i + 1] - times[i];
    if (hBefore == hAfter) {  // Shoemake's s_i on both sides
        out = in = c[i] * quatExp(-0.25 * (forward + backward));
        return;
    }
    const Quat velocity = (1.0 / (hBefore + hAfter)) * (forward + -backward);  // V_i
    out = c[i] * quatExp(0.5 * (hAfter * velocity + -forward));
    in = c[i] * quatExp(-0.5 * (hBefore * velocity + backward));
}

}  // namespace

CatmullRomControls catmullRomControls(std::span<const Quat> c, std::span<const double> times) {
    checkKeyCount(c.size());
    checkSplineTimes(times, c.size());
    CatmullRomControls out;
    out.d.resize(c.size());
    out.e.resize(c.size());
    for (std::size_t i = 0; i < c.size(); ++i) catmullRomControlAt(c, times, i, out.d[i], out.e[i]);
    return out;
}

SquadControls squadControls(std::span<const Quat> c, std::span<const double> times) {
    checkKeyCount(c.size());
    checkSplineTimes(times, c.size());
    SquadControls out;
    out.out.resize(c.size());
    out.in.resize(c.size());
    for (std::size_t i = 0; i < c.size(); ++i) squadControlAt(c, times, i, out.out[i], out.in[i]);
    return out;
}

CatmullRomControls catmullRomControls(std::span<const Quat> c) { return catmullRomControls(c, {}); }

std::vector<Quat> alignSigns(std::span<const Quat> c) {
    std::vector<Quat> out(c.begin(), c.end());
    for (std::size_t i = 1; i < out.size(); ++i)
        if (dot(out[i - 1], out[i]) < 0.0) out[i] = -out[i];
    return out;
}

std::vector<Quat> squadControls(std::span<const Quat> c) { return squadControls(c, {}).out; }

namespace {

// Key i as the spline holds it: a key already unit to rounding is kept bit for bit, so the
// curve passes exactly through the keys as given (normalize could move one by an ulp).
Quat splineKey(const Quat& key, std::size_t i) {
    try {
        const bool unit = std::abs(norm2(key) - 1.0) <= 4.0 * std::numeric_limits<double>::epsilon();
        return unit ? key : normalize(key);
    } catch (const MathError& e) {
        throw MathError("key " + std::to_string(i) + ": " + e.what());
    }
}

}  // namespace

QuatSpline makeQuatSpline(std::span<const Quat> keys, SplineScheme scheme, std::span<const double> times) {
    checkKeyCount(keys.size());
    checkSplineTimes(times, keys.size());
    QuatSpline spline;
    spline.scheme = scheme;
    spline.times.assign(times.begin(), times.end());
    spline.keys.reserve(keys.size());
    for (std::size_t i = 0; i < keys.size(); ++i) spline.keys.push_back(splineKey(keys[i], i));
    switch (scheme) {
        case SplineScheme::Slerp: break;
        case SplineScheme::CatmullRom: {
            CatmullRomControls controls = catmullRomControls(spline.keys, times);
            spline.outer = std::move(controls.d);
            spline.inner = std::move(controls.e);
            break;
        }
        case SplineScheme::Squad: {
            spline.keys = alignSigns(spline.keys);
            SquadControls controls = squadControls(spline.keys, times);
            spline.outer = std::move(controls.out);
            spline.inner = std::move(controls.in);
            break;
        }
    }
    return spline;
}

bool replaceSplineKey(QuatSpline& spline, std::size_t k, const Quat& key) {
    const std::size_t n = spline.keys.size();
    if (k >= n) throw MathError("key " + std::to_string(k) + " does not exist");
    Quat q = splineKey(key, k);
    if (spline.scheme == SplineScheme::Squad) {
        // alignSigns: the key takes its predecessor's hemisphere; if its successor then fell on
        // the other one, every later key would flip: not a local change.
        if (k > 0 && dot(spline.keys[k - 1], q) < 0.0) q = -q;
        if (k + 1 < n && dot(q, spline.keys[k + 1]) < 0.0) return false;
    }
    spline.keys[k] = q;
    const std::size_t first = k == 0 ? 0 : k - 1, last = std::min(k + 1, n - 1);
    for (std::size_t i = first; i <= last; ++i) {
        if (spline.scheme == SplineScheme::CatmullRom)
            catmullRomControlAt(spline.keys, spline.times, i, spline.outer[i], spline.inner[i]);
        if (spline.scheme == SplineScheme::Squad)
            squadControlAt(spline.keys, spline.times, i, spline.outer[i], spline.inner[i]);
    }
    return true;
}

Quat evaluateSegment(const QuatSpline& spline, std::size_t i, double u) {
    if (spline.keys.size() < 2 || i > spline.keys.size() - 2)
        throw MathError("segment " + std::to_string(i) + " does not exist");
    const Quat& a = spline.keys[i];
    const Quat& b = spline.keys[i + 1];
    switch (spline.scheme) {
        case SplineScheme::Slerp: return slerp(a, b, u);
        case SplineScheme::CatmullRom: {
            // de Casteljau on c_i, d_i, e_{i+1}, c_{i+1}, each lerp a short-way slerp.
            const Quat& d = spline.outer[i];
            const Quat& e = spline.inner[i + 1];
            const Quat p01 = slerp(a, d, u), p12 = slerp(d, e, u), p23 = slerp(e, b, u);
            const Quat p012 = slerp(p01, p12, u), p123 = slerp(p12, p23, u);
            return slerp(p012, p123, u);
        }
        case SplineScheme::Squad:
            return slerpDirect(slerpDirect(a, b, u),
                               slerpDirect(spline.outer[i], spline.inner[i + 1], u),
                               2.0 * u * (1.0 - u));
    }
    return a;
}

Quat evaluate(const QuatSpline& spline, double t) {
    const SplineTime s = splineTime(spline.times, spline.keys.size(), t);
    return evaluateSegment(spline, s.segment, s.u);
}

SplineSample sampleAt(const QuatSpline& spline, double t) {
    const SplineTime s = splineTime(spline.times, spline.keys.size(), t);
    SplineSample out;
    out.t = t;
    out.q = evaluateSegment(spline, s.segment, s.u);
    // g(δ) = 2 log(q(u+δ) q(u)⁻¹), the short way: the rotation vector of the motion from u to
    // u+δ in world coordinates. By the Magnus expansion g = ω⃗ δ + ω⃗' δ²/2 + O(δ³) (the first
    // commutator term is O(δ³)), and g(0) = 0; the five-point stencils below are exact for
    // polynomials of degree 4 in δ. The segment's own formula is continued past u ∈ [0, 1],
    // so the differences at a key stay on one side of it.
    const Quat inv = conjugate(out.q);
    const auto g = [&](double delta) {
        const Quat rel = shortWayRepresentative(evaluateSegment(spline, s.segment, s.u + delta) * inv);
        return 2.0 * quatLog(rel).vec();
    };
    // Each step balances the rounding in g (a few ε, divided by h or h²) against the h⁴ of
    // truncation; measured on Catmull-Rom keys 0.3–2.1 rad apart, the errors are ~1e-12 for
    // ω⃗ at h = 2⁻¹¹ and ~2e-9 for ω⃗' at h = 2⁻⁹ (halving either step makes it worse).
    constexpr double hv = 0x1p-11, ha = 0x1p-9;
    out.angularVelocity = (8.0 * (g(hv) - g(-hv)) - (g(2.0 * hv) - g(-2.0 * hv))) / (12.0 * hv);
    out.angularAcceleration = (16.0 * (g(ha) + g(-ha)) - (g(2.0 * ha) + g(-2.0 * ha))) / (12.0 * ha * ha);
    if (!spline.times.empty()) {  // per unit u → per unit T: du/dT = 1/h_i
        const double h = spline.times[s.segment + 1] - spline.times[s.segment];
        out.angularVelocity /= h;
        out.angularAcceleration /= h * h;
    }
    out.omega = glm::length(out.angularVelocity);
    out.omegaDot = out.omega > 0.0 ? glm::dot(out.angularVelocity, out.angularAcceleration) / out.omega
                                   : glm::length(out.angularAcceleration);
    return out;
}

std::vector<SplineSample> sampleEvenly(const QuatSpline& spline, std::size_t count) {
    if (count < 2) throw MathError("evenly spaced samples need at least 2, got " + std::to_string(count));
    checkKeyCount(spline.keys.size());
    const double first = startTime(spline), last = endTime(spline);
    std::vector<SplineSample> out;
    out.reserve(count);
    for (std::size_t j = 0; j < count; ++j) {
        // t_0 + j (t_{N−1} − t_0)/(K−1): exactly t_{N−1} at j = K−1.
        const double t = j + 1 == count ? last
                                        : first + (last - first) * static_cast<double>(j) / static_cast<double>(count - 1);
        out.push_back(sampleAt(spline, t));
    }
    return out;
}

ChannelScheme channelSchemeFor(SplineScheme scheme) {
    return scheme == SplineScheme::Slerp ? ChannelScheme::Lerp : ChannelScheme::CatmullRom;
}

MatrixLerp matrixSpline(std::span<const Quat> unitKeys, ChannelScheme scheme, double t,
                        std::span<const double> times) {
    std::vector<Mat3> matrices;
    matrices.reserve(unitKeys.size());
    for (const Quat& q : unitKeys) matrices.push_back(toMat3(q));
    MatrixLerp out;
    out.m = channelSpline<Mat3>(matrices, scheme, t, times);
    out.det = glm::determinant(out.m);
    out.orthogonalityError = orthogonalityError(out.m);
    return out;
}

EulerLerp eulerSpline(std::span<const Quat> unitKeys, ChannelScheme scheme, double t,
                      EulerOrder order, std::span<const double> times) {
    std::vector<EulerAngles> decomposed;
    std::vector<Vec3> angles;
    decomposed.reserve(unitKeys.size());
    angles.reserve(unitKeys.size());
    for (const Quat& q : unitKeys) {
        decomposed.push_back(toEuler(q, order));
        angles.push_back(decomposed.back().angles);
    }
    const SplineTime s = splineTime(times, unitKeys.size(), t);
    EulerLerp out;
    out.a = decomposed[s.segment];
    out.b = decomposed[s.segment + 1];
    out.angles = channelSpline<Vec3>(angles, scheme, t, times);
    out.q = fromEuler(out.angles, order);
    return out;
}

Rbt rbtSpline(std::span<const Rbt> keys, SplineScheme scheme, double t, std::span<const double> times) {
    std::vector<Quat> rotations;
    std::vector<Vec3> translations;
    rotations.reserve(keys.size());
    translations.reserve(keys.size());
    for (const Rbt& k : keys) {
        rotations.push_back(k.r);
        translations.push_back(k.t);
    }
    const QuatSpline spline = makeQuatSpline(rotations, scheme, times);
    return {channelSpline<Vec3>(translations, channelSchemeFor(scheme), t, times), evaluate(spline, t)};
}

}  // namespace rotlab
