// The notes' formulas that the panes use but do not show, evaluated on the live state, for the
// inspector's Formulas section (ui/formulas_panel.cpp). Pure: no GL, no ImGui; every number
// is the math core's, the same functions `rotlab calc` prints (tests/app checks they agree).
#pragma once

#include "ui/app_state.h"

#include <optional>
#include <string_view>

namespace rotlab::ui {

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

struct FormulaTerms {
    Quat q;                  // the quaternion pane's q(α) = (R_b R_a⁻¹)^α R_a
    Quat qInverse;           // q⁻¹ = [w, −x, −y, −z] (unit q)
    Vec3 c{0.0};             // an axis tip of the object: the trail's, kTrailAxisLength long
    Vec3 cBySandwich{0.0};   // c' from [0, c'] = q [0, c] q⁻¹
    Vec3 cByMatrix{0.0};     // c' = R(q) c
    DragTarget keyShown = DragTarget::Key;  // the drag target's Rbt (a key or the eye)
    std::size_t keyIndex = 1;                // which key, when keyShown is Key
    Rbt key;                 // (t, r)
    Mat4 keyMatrix{1.0};     // T(t) R(r)
    std::optional<DragProductTerms> drag;  // while a drag is in progress
};

// Every term above for the state at shownTime(state).
FormulaTerms formulaTerms(const AppState& state);

}  // namespace rotlab::ui
