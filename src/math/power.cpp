#include "math/power.h"
#include "math/enum_names.h"

#include <cmath>
#include <limits>
#include <numbers>

namespace rotlab {

namespace {
constexpr EnumNames<PowerPath, 3> kPowerPathNames{
    {{PowerPath::Direct, "direct"}, {PowerPath::Short, "short"}, {PowerPath::Long, "long"}}};
}  // namespace

std::optional<PowerPath> parsePowerPath(std::string_view name) { return valueNamed(kPowerPathNames, name); }

std::string_view toString(PowerPath path) { return nameOf(kPowerPathNames, path); }

namespace {

// Error-free transformations (Dekker, Knuth): a·b = p + e and a + b = s + e exactly, in plain
// double arithmetic (no FMA needed; the build contracts nothing, -ffp-contract=off in ISO
// mode).
struct TwoTerm {
    double value, error;
};
TwoTerm twoSum(double a, double b) {
    const double s = a + b, bb = s - a;
    return {s, (a - (s - bb)) + (b - bb)};
}
TwoTerm twoProduct(double a, double b) {
    constexpr double kSplit = 134217729.0;  // 2^27 + 1: Veltkamp's split into 26-bit halves
    const double p = a * b;
    const double ca = kSplit * a, ah = ca - (ca - a), al = a - ah;
    const double cb = kSplit * b, bh = cb - (cb - b), bl = b - bh;
    return {p, ((ah * bh - p) + ah * bl + al * bh) + al * bl};
}
// α·h exactly, as value + error (the angle of a power; h ∈ [0, π/2]). Veltkamp's split
// overflows for |α| ≥ 2^996, so a large α is first scaled by 2^−200 (exact) and both terms
// scaled back (exact unless the angle itself exceeds the largest double, which is refused:
// no double α makes α·h overflow unless |α| > 1.1e308).
TwoTerm angleProduct(double alpha, double h) {
    if (std::abs(alpha) < 0x1p900) return twoProduct(alpha, h);
    const TwoTerm scaled = twoProduct(0x1p-200 * alpha, h);
    const TwoTerm product{0x1p200 * scaled.value, 0x1p200 * scaled.error};
    if (!std::isfinite(product.value))
        throw MathError("alpha is too large: the power's angle alpha*theta/2 exceeds the largest double");
    return product;
}
// (cos, sin) of the exact angle p + e. Both terms are reduced mod 2π by the library (exactly,
// for any double), then combined by the sum formulas; for a small e this is the first-order
// correction cos p − e sin p, and for a huge α (e up to half an ulp of α·h, itself ≫ 2π) it
// is still a point on the unit circle: cos² + sin² = 1 to rounding, however large α is.
void cosSinOfSum(const TwoTerm& angle, double& cosOut, double& sinOut) {
    const double cp = std::cos(angle.value), sp = std::sin(angle.value);
    if (std::abs(angle.error) < 0x1p-30) {
        // cos e = 1 − e²/2 rounds to 1 here: the first-order form, bit for bit the same.
        cosOut = cp - angle.error * sp;
        sinOut = sp + angle.error * cp;
        return;
    }
    const double ce = std::cos(angle.error), se = std::sin(angle.error);
    cosOut = cp * ce - sp * se;
    sinOut = sp * ce + cp * se;
}
// (sin πα, cos πα) to ~1 ulp for every α. sin(α·π) would round α·π first, an error of up to
// half an ulp of a number as large as |α|π (4.4e-16 at α = 1.5); here α is reduced exactly
// (Sterbenz) to t ∈ [0, ¼] first, so the one rounded product is π·t ≤ 0.79.
void sinCosPi(double alpha, double& sinOut, double& cosOut) {
    double r = alpha - 2.0 * std::nearbyint(0.5 * alpha);  // r ∈ [−1, 1], same sin and cos
    double sinSign = 1.0, cosSign = 1.0;
    if (r < 0.0) {  // sin(−x) = −sin x
        r = -r;
        sinSign = -1.0;
    }
    if (r > 0.5) {  // sin(π − x) = sin x, cos(π − x) = −cos x
        r = 1.0 - r;
        cosSign = -1.0;
    }
    const bool swap = r > 0.25;  // sin(π/2 − x) = cos x
    if (swap) r = 0.5 - r;
    const double x = std::numbers::pi * r;
    const double sx = std::sin(x), cx = std::cos(x);
    sinOut = sinSign * (swap ? cx : sx);
    cosOut = cosSign * (swap ? sx : cx);
}

// θ/2 = atan2(|v|, w) of Q as given: well conditioned at every angle, unlike acos(w) near 0.
// In (0, π/2] for w ≥ 0 (the short way), in (π/2, π] for w < 0.
double halfAngleOf(double vectorLengthOfQ, double w) { return std::atan2(vectorLengthOfQ, w); }

}  // namespace

Quat pow(const Quat& q, double alpha) {
    // |v| = sin(θ/2)·|Q|, scaled first: |v|² underflows below |v| ~ 1e-154.
    const double s = vectorLength(q.vec());
    if (s == 0.0) {
        // No axis. w > 0: the identity, every power of it is itself. w < 0: −1, a full turn
        // (θ = 2π) about an axis nobody chose; we turn about x so the path is still a rotation.
        if (q.w >= 0.0) return Quat::identity();
        double sinA, cosA;
        sinCosPi(alpha, sinA, cosA);  // [cos(απ), x̂ sin(απ)]
        return {cosA, sinA, 0.0, 0.0};
    }
    double cosH, sinH;  // cos(αθ/2), sin(αθ/2)
    if (q.w >= 0.0) {
        const double h = halfAngleOf(s, q.w);  // θ/2 ∈ (0, π/2]
        const TwoTerm halfAngle = angleProduct(alpha, h);  // αθ/2 = value + error, exactly
        // Carry the product's rounding (half an ulp of αθ/2: 2.2e-16 at 2) through the sine
        // and cosine: cos(p + e), sin(p + e) by the sum formulas.
        cosSinOfSum(halfAngle, cosH, sinH);
    } else {
        // The long way: θ/2 = π − h with h = atan2(|v|, −w) ∈ [0, π/2). Rounding αθ/2 itself
        // (up to 1.5π at α = 1.5) would cost half an ulp of it, 4.4e-16, twice over in the
        // angle; instead expand cos and sin of απ − αh by the difference formulas, with
        // (sin πα, cos πα) computed exactly reduced.
        const TwoTerm h = angleProduct(alpha, std::atan2(s, -q.w));  // αh, rounding kept
        double ch, sh;
        cosSinOfSum(h, ch, sh);
        double sinA, cosA;
        sinCosPi(alpha, sinA, cosA);
        cosH = cosA * ch + sinA * sh;  // cos(απ − αh)
        sinH = sinA * ch - cosA * sh;  // sin(απ − αh)
    }
    // â sin(αθ/2) = v · sin(αθ/2)/|v|. As θ → 0 both shrink together; the quotient stays
    // accurate for every normal s > 0 (it tends to α/|Q|), so no small-angle branch is needed.
    // A subnormal |v| the long way (w < 0, θ ≈ 2π) keeps sin(αθ/2) large and 1/|v| would
    // overflow: there the axis v/|v| is formed first.
    if (s < std::numeric_limits<double>::min()) {
        return {cosH, sinH * (q.x / s), sinH * (q.y / s), sinH * (q.z / s)};
    }
    const double k = sinH / s;
    return {cosH, k * q.x, k * q.y, k * q.z};
}

Quat poweredRepresentative(const Quat& q, PowerPath path) {
    switch (path) {
        case PowerPath::Direct: return q;
        case PowerPath::Short: return q.w < 0.0 ? -q : q;     // a flip (w = ±0) keeps its sign
        case PowerPath::Long: return q.w >= 0.0 ? -q : q;     // a flip (w = ±0) is negated
    }
    return q;
}

Quat quatLog(const Quat& q) {
    const double s = vectorLength(q.vec());
    if (s == 0.0) {
        // No axis: log [1, 0] = 0; −1 is a full turn about an axis nobody chose, x as in pow.
        return q.w >= 0.0 ? Quat{0.0, 0.0, 0.0, 0.0} : Quat{0.0, std::numbers::pi, 0.0, 0.0};
    }
    const double h = halfAngleOf(s, q.w);
    // A subnormal |v| with w < 0 (θ/2 ≈ π): h/|v| would overflow, so the axis comes first.
    if (s < std::numeric_limits<double>::min()) return {0.0, h * (q.x / s), h * (q.y / s), h * (q.z / s)};
    const double k = h / s;  // θ/2 / |v|: tends to 1/w as θ → 0, no branch
    return {0.0, k * q.x, k * q.y, k * q.z};
}

Quat quatExp(const Quat& q) {
    const double phi = vectorLength(q.vec());  // |u|
    const double scale = std::exp(q.w);
    if (phi == 0.0) return {scale, 0.0, 0.0, 0.0};
    // sin|u| / |u| is accurate for every |u| > 0 (sin φ rounds to φ itself when φ is tiny).
    const double k = scale * std::sin(phi) / phi;
    return {scale * std::cos(phi), k * q.x, k * q.y, k * q.z};
}


Quat powShortWay(const Quat& q, double alpha) {
    return pow(poweredRepresentative(q, PowerPath::Short), alpha);
}

Quat powLongWay(const Quat& q, double alpha) {
    return pow(poweredRepresentative(q, PowerPath::Long), alpha);
}

Quat pow(const Quat& q, double alpha, PowerPath path) {
    switch (path) {
        case PowerPath::Direct: return pow(q, alpha);
        case PowerPath::Short: return powShortWay(q, alpha);
        case PowerPath::Long: return powLongWay(q, alpha);
    }
    return pow(q, alpha);
}

namespace {

// x·y over four terms as if in twice the working precision, then rounded (Ogita-Rump-Oishi
// Dot2): accurate to ~ε relative even when the terms cancel.
double dot4Accurate(double x0, double y0, double x1, double y1, double x2, double y2, double x3,
                    double y3) {
    TwoTerm acc = twoProduct(x0, y0);
    double carry = acc.error;
    for (const TwoTerm& p : {twoProduct(x1, y1), twoProduct(x2, y2), twoProduct(x3, y3)}) {
        const TwoTerm sum = twoSum(acc.value, p.value);
        acc.value = sum.value;
        carry += sum.error + p.error;
    }
    return acc.value + carry;
}

// The transition b a⁻¹ (= b conj(a) for unit a), each component a compensated dot product.
Quat transitionAccurate(const Quat& b, const Quat& a) {
    return {dot4Accurate(b.w, a.w, b.x, a.x, b.y, a.y, b.z, a.z),
            dot4Accurate(b.x, a.w, -b.w, a.x, -b.y, a.z, b.z, a.y),
            dot4Accurate(b.y, a.w, -b.w, a.y, -b.z, a.x, b.x, a.z),
            dot4Accurate(b.z, a.w, -b.w, a.z, -b.x, a.y, b.y, a.x)};
}

// (b a⁻¹)^α a along `path`, ending exactly on the keys: α = 0 is a, and α = 1 is b or −b as
// the path's antipode of the transition says (the product t·a would round). The transition's
// antipode is chosen as pow(q, α, path) does. The long way round (the chosen transition has
// w < 0) powers the axis v/|v| through a turn of up to 2πα, so rounding in v of the plain
// product (~ε absolute) would tilt the result by ~ε/|v|: 1e-14 when a and b are 0.05 rad
// from antipodal. That branch recomputes the transition with compensated sums, good to ~ε
// relative; the short way scales v's rounding by α and needs no such care.
Quat slerpAlong(const Quat& a, const Quat& b, double alpha, PowerPath path) {
    if (alpha == 0.0) return a;
    const Quat plain = b * conjugate(a);
    // The chosen antipode has w < 0: long always powers w ≤ 0, direct when w < 0 as given.
    const bool longWay =
        path == PowerPath::Long ? plain.w != 0.0 : path == PowerPath::Direct && plain.w < 0.0;
    const Quat t = longWay ? transitionAccurate(b, a) : plain;
    if (alpha == 1.0) return poweredRepresentative(t, path) == t ? b : -b;
    return pow(t, alpha, path) * a;
}

}  // namespace

Quat slerpDirect(const Quat& a, const Quat& b, double alpha) {
    return slerpAlong(a, b, alpha, PowerPath::Direct);
}

Quat slerpLongWay(const Quat& a, const Quat& b, double alpha) {
    return slerpAlong(a, b, alpha, PowerPath::Long);
}

Quat slerp(const Quat& a, const Quat& b, double alpha, PowerPath path) {
    if (path == PowerPath::Short) return slerp(a, b, alpha);  // the inline fast form
    return slerpAlong(a, b, alpha, path);
}

Quat nlerp(const Quat& a, const Quat& b, double alpha, PowerPath path) {
    // The sign of b decides the way, as the sign of the transition's w does for slerp
    // ((b a⁻¹).w = a·b for unit quaternions).
    const double d = dot(a, b);
    Quat bb = b;
    // At d = 0 (a flip between them) short keeps b and long negates it, as the powers do.
    if ((path == PowerPath::Short && d < 0.0) || (path == PowerPath::Long && d >= 0.0)) bb = -b;
    return normalize((1.0 - alpha) * a + alpha * bb);
}

}  // namespace rotlab
