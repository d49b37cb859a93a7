// The inspector's Formulas section (key M or the toolbar's Formulas button open it and scroll
// to it): the notes' formulas the panes rely on, with live numbers — the quaternion pane's q
// as a matrix R(q), the product q_a q_b term by term, the inverse, the sandwich q[0,c]q⁻¹
// beside R(q) c, a key's Rbt (t, r) with T(t)R(r), its inverse, the keys composed, and "do Q
// to O with respect to A", O' = A Q A⁻¹ O, term by term (the drag in progress or the last).
// The numbers are sandbox::formulaTerms' (sandbox/formulas.h); every line is short or breaks at spaces.
#include "sandbox/formulas.h"
#include "sandbox/keyframes.h"
#include "ui/panel_style.h"
#include "ui/panels.h"

#include <cstdio>
#include <string>

namespace rotlab::ui {

namespace {

std::string targetName(sandbox::DragTarget target, std::size_t key) {
    if (target == sandbox::DragTarget::Eye) return "the eye E";
    return "key " + sandbox::keyName(key);
}

// An Rbt as two lines under its name: its translation t and its rotation r.
void rbtText(const char* name, const Rbt& m) {
    ImGui::TextColored(kDimText, "%s", name);
    vecText(" t ", m.t);
    quatText(" r ", m.r);
}

void matrixRows(const Mat3& m) {
    for (int row = 0; row < 3; ++row)
        ImGui::Text("[% .3f % .3f % .3f]", shown(m[0][row]), shown(m[1][row]), shown(m[2][row]));
}

}  // namespace

void drawFormulas(sandbox::AppState& state, sandbox::KeyCurveCache& curveCache, const UiFonts& fonts) {
    ImGui::SetNextItemOpen(state.showFormulas);
    state.showFormulas = ImGui::CollapsingHeader("Formulas (M)###formulas");
    if (state.scrollToFormulas) {
        ImGui::SetScrollHereY(0.0f);  // the header at the top of the inspector
        state.scrollToFormulas = false;
    }
    if (!state.showFormulas) return;
    const sandbox::FormulaTerms f = sandbox::formulaTerms(state, curveCache.curves(state));
    if (fonts.mono) ImGui::PushFont(fonts.mono);

    // Quaternion to matrix: the notes' R(q) of [w, x, y, z].
    ImGui::TextColored(kDimText, "R(q), q = [w, x, y, z] the quaternion pane's:");
    ImGui::TextColored(kDimText, "[1−2y²−2z²  2xy−2wz  2xz+2wy]");
    ImGui::TextColored(kDimText, "[2xy+2wz  1−2x²−2z²  2yz−2wx]");
    ImGui::TextColored(kDimText, "[2xz−2wy  2yz+2wx  1−2x²−2y²]");
    quatText("q ", f.q);
    matrixRows(f.qMatrix);

    // The product q_a q_b = [w_a w_b − v_a·v_b, w_a v_b + w_b v_a + v_a × v_b].
    const sandbox::ProductTerms& p = f.keyProduct;
    ImGui::TextColored(kDimText, "q_a q_b = [w_a w_b − v_a·v_b, w_a v_b + w_b v_a + v_a × v_b]  (R_a R_b)");
    ImGui::Text("w_a w_b = % .3f  v_a·v_b = % .3f", shown(p.w1w2), shown(p.v1DotV2));
    vecText("w_a v_b   ", p.w1v2);
    vecText("w_b v_a   ", p.w2v1);
    vecText("v_a × v_b ", p.v1CrossV2);
    quatText("q_a q_b ", p.product);

    ImGui::TextColored(kDimText, "q⁻¹ = [w, −x, −y, −z]");
    quatText("q⁻¹ ", f.qInverse);

    ImGui::TextColored(kDimText, "c = the trail's axis tip");
    vecText("c  ", f.c);
    ImGui::TextColored(kDimText, "[0, c'] = q [0, c] q⁻¹");
    vecText("c' ", f.cBySandwich);
    ImGui::TextColored(kDimText, "c' = R(q) c");
    vecText("c' ", f.cByMatrix);

    ImGui::TextColored(kDimText, "%s as an Rbt (t, r), matrix T(t) R(r):", targetName(f.keyShown, f.keyIndex).c_str());
    vecText("t ", f.key.t);
    quatText("r ", f.key.r);
    for (int row = 0; row < 4; ++row) {
        ImGui::Text("[% .3f % .3f % .3f % .3f]", shown(f.keyMatrix[0][row]), shown(f.keyMatrix[1][row]),
                    shown(f.keyMatrix[2][row]), shown(f.keyMatrix[3][row]));
    }
    rbtText("its inverse (t, r)⁻¹ = (−(r⁻¹ t), r⁻¹):", f.keyInverse);
    rbtText("compose (t_a, r_a)(t_b, r_b) = (t_a + r_a t_b, r_a r_b):", f.keysComposed);

    if (f.drag) {
        const sandbox::DragProductTerms& d = *f.drag;
        if (f.dragInProgress) {
            ImGui::TextColored(kGreenText, "dragging: O' = A Q A⁻¹ O");
        } else {
            ImGui::TextColored(kDimText, "the last drag: O' = A Q A⁻¹ O");
        }
        char rule[48];
        std::snprintf(rule, sizeof rule, "A = %.*s", static_cast<int>(d.rule.size()), d.rule.data());
        rbtText(rule, d.a);
        rbtText("Q = (0, arcball)", d.q);
        rbtText("A⁻¹ = (−(r⁻¹ t), r⁻¹)", d.aInverse);
        rbtText("O (at the press)", d.o);
        rbtText("A Q", d.aq);
        rbtText("A Q A⁻¹", d.aqaInverse);
        rbtText("A Q A⁻¹ O = O'", d.result);
    } else {
        ImGui::TextColored(kDimText, "after a drag: O' = A Q A⁻¹ O, term by term");
    }
    if (fonts.mono) ImGui::PopFont();
}

}  // namespace rotlab::ui
