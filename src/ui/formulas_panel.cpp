// The inspector's Formulas section: the notes' formulas the panes rely on, with live numbers —
// the inverse, the sandwich Q[0,c]Q⁻¹ beside the matrix product, a key's Rbt (t, r) and its
// 4x4 T(t)R(r), and during a drag "do Q to O with respect to A", O' = A Q A⁻¹ O, term by term.
// The numbers are ui::formulaTerms' (ui/formulas.h).
#include "ui/formulas.h"
#include "ui/keyframes.h"
#include "ui/panel_style.h"
#include "ui/panels.h"

#include <cstdio>
#include <string>

namespace rotlab::ui {

namespace {

std::string targetName(DragTarget target, std::size_t key) {
    if (target == DragTarget::Eye) return "the eye E";
    return "key " + keyName(key);
}

// An Rbt as two lines under its name: its translation t and its rotation r.
void rbtText(const char* name, const Rbt& m) {
    ImGui::TextColored(kDimText, "%s", name);
    vecText(" t ", m.t);
    quatText(" r ", m.r);
}

}  // namespace

void drawFormulas(AppState& state, const UiFonts& fonts) {
    ImGui::SetNextItemOpen(state.showFormulas);
    state.showFormulas = ImGui::CollapsingHeader("Formulas");
    if (!state.showFormulas) return;
    const FormulaTerms f = formulaTerms(state);
    if (fonts.mono) ImGui::PushFont(fonts.mono);

    ImGui::TextColored(kDimText, "q⁻¹ = [w, −x, −y, −z]  (q: the quaternion pane's)");
    quatText(" ", f.qInverse);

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

    if (f.drag) {
        const DragProductTerms& d = *f.drag;
        ImGui::TextColored(kGreenText, "dragging: O' = A Q A⁻¹ O");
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
        ImGui::TextColored(kDimText, "while dragging: O' = A Q A⁻¹ O, term by term");
    }
    if (fonts.mono) ImGui::PopFont();
}

}  // namespace rotlab::ui
