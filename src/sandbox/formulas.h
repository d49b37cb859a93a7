// The notes' formulas that the panes use but do not show, evaluated on the live state, for the
// inspector's Formulas section (ui/formulas_panel.cpp). Pure: no GL, no ImGui; every number
// is the math core's, the same functions `rotlab calc` prints (tests/sandbox checks they agree).
#pragma once

#include "math/arcball.h"
#include "sandbox/app_state.h"
#include "sandbox/key_curves.h"
#include "sandbox/layout.h"

#include <optional>
#include <string>
#include <string_view>

namespace rotlab::sandbox {

// "Do Q to O with respect to A", O' = A Q A⁻¹ O, with every partial product.
struct DragProductTerms {
    Rbt a;                  // A, the auxiliary frame
    std::string_view rule;  // which rule made A: "T(O) R(E)" (object-eye) or "R(E)"
    Rbt q;                  // Q = (0, [v0·v1, v0×v1]) (or the eye's swapped order)
    Rbt aInverse;           // A⁻¹ = (−(r⁻¹ t), r⁻¹)
    Rbt o;                  // O, the target as it was at the press
    Rbt aq;                 // A Q
    Rbt aqaInverse;         // A Q A⁻¹
    Rbt result;             // A Q A⁻¹ O: the target now (before renormalizing r)
};

// The quaternion product of the notes, q1 q2 = [w1 w2 − v1·v2, w1 v2 + w2 v1 + v1 × v2],
// with each term.
struct ProductTerms {
    Quat q1, q2;
    double w1w2 = 0.0;         // w1 w2
    double v1DotV2 = 0.0;      // v1·v2
    Vec3 w1v2{0.0}, w2v1{0.0}; // w1 v2, w2 v1
    Vec3 v1CrossV2{0.0};       // v1 × v2
    Quat product;              // [w1w2 − v1·v2, w1v2 + w2v1 + v1×v2] = q1 * q2
};
ProductTerms productTerms(const Quat& q1, const Quat& q2);

struct FormulaTerms {
    Quat q;                  // the quaternion pane's q(α) = (R_b R_a⁻¹)^α R_a
    Mat3 qMatrix{1.0};       // R(q): the notes' matrix of [w, x, y, z]
    ProductTerms keyProduct; // q_a q_b: the first two keys' rotations (R_a R_b)
    Quat qInverse;           // q⁻¹ = [w, −x, −y, −z] (unit q)
    Vec3 c{0.0};             // an axis tip of the object: the trail's, kTrailAxisLength long
    Vec3 cBySandwich{0.0};   // c' from [0, c'] = q [0, c] q⁻¹
    Vec3 cByMatrix{0.0};     // c' = R(q) c
    DragTarget keyShown = DragTarget::Key;  // the drag target's Rbt (a key or the eye)
    std::size_t keyIndex = 1;                // which key, when keyShown is Key
    Rbt key;                 // (t, r)
    Mat4 keyMatrix{1.0};     // T(t) R(r)
    Rbt keyInverse;          // (t, r)⁻¹ = (−(r⁻¹ t), r⁻¹)
    Rbt keysComposed;        // (t_a, r_a)(t_b, r_b) = (t_a + r_a t_b, r_a r_b), the first two keys
    // A Q A⁻¹ O of the drag in progress, else of the last drag (nullopt before any drag, or for
    // a last drag read from a file, which keeps v0, v1 and Q only).
    std::optional<DragProductTerms> drag;
    bool dragInProgress = false;
};

// Every term above for the state at shownTime(state); `curves` are the state's
// (sandbox/pane_view.h), the form without them builds them.
FormulaTerms formulaTerms(const AppState& state, const KeyCurves& curves);
inline FormulaTerms formulaTerms(const AppState& state) { return formulaTerms(state, buildKeyCurves(state)); }

// Key M, the toolbar's Formulas button: opens the Formulas section where it can be read (the
// inspector shown, its drawer open) and has the inspector scroll to it; when it is open and on
// screen already, closes it.
void toggleFormulas(AppState& state, const Layout& layout);

// A key's rotation as the notes' unit quaternion, q = [cos θ/2, â sin θ/2] with |q| = 1: θ =
// 2·atan2(|v|, w) ∈ [0, 2π] of q as stored (over 180° when w < 0), â = v/|v|.
struct UnitQuatReading {
    double theta = 0.0;
    bool hasAxis = false;
    Vec3 axis{1.0, 0.0, 0.0};
    double norm = 1.0;      // |q| = √(w² + x² + y² + z²)
    std::string formula;    // "q = [cos θ/2, â sin θ/2], |q| = 1"
    std::string values;     // "θ 140.0°: [cos 70.0°, â sin 70.0°]"
    std::string normText;   // "|q| = 1.000000"
};
UnitQuatReading unitQuatReading(const Quat& q);

// How the arcball lifts a pixel p onto the hemisphere over its screen circle (centre c, radius
// r, pixels): x = (p_x − c_x)/r, y = (c_y − p_y)/r, z = √(1 − x² − y²); outside the circle
// (x² + y² ≥ 1) the rim, z = 0. `v` is math's lift(circle, p), the v0 or v1 the drag uses.
struct LiftReading {
    Vec2 pixel{0.0};
    Vec2 center{0.0};
    double radius = 1.0;
    double x = 0.0, y = 0.0, z = 1.0;  // before the rim's normalization
    bool onRim = false;
    Vec3 v{0.0, 0.0, 1.0};
    std::string pixelText;  // "p (700, 355) px"
    std::string liftText;   // "x 0.444 y 0.250 z 0.860", or "x 1.278 y 0.556: the rim, z 0"
};
LiftReading liftReading(const ScreenCircle& circle, const Vec2& pixel);

}  // namespace rotlab::sandbox
