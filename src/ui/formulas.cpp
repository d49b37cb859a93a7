#include "ui/formulas.h"

#include "ui/pane_view.h"

namespace rotlab::ui {

FormulaTerms formulaTerms(const AppState& state) {
    FormulaTerms f;
    f.q = paneQuatAt(state, shownTime(state));
    f.qInverse = inverse(f.q);
    f.c[trailAxis(state)] = kTrailAxisLength;
    f.cBySandwich = rotate(f.q, f.c);
    f.cByMatrix = rotateByMatrix(f.q, f.c);
    f.keyShown = state.target;
    f.keyIndex = state.selectedKey;
    f.key = currentTargetRbt(state);
    f.keyMatrix = f.key.matrix();
    if (state.drag) {
        const ActiveDrag& d = *state.drag;
        DragProductTerms t;
        t.a = d.auxiliaryFrame;
        const bool objectEye = d.target != DragTarget::Eye && d.frame == ArcballFrame::ObjectEye;
        t.rule = objectEye ? "T(O) R(E)" : "R(E)";
        t.q = Rbt::fromRotation(d.arcball.rotation());
        t.aInverse = inverse(t.a);
        t.o = d.targetAtPress;
        t.aq = t.a * t.q;
        t.aqaInverse = t.aq * t.aInverse;
        t.result = t.aqaInverse * t.o;
        f.drag = t;
    }
    return f;
}

}  // namespace rotlab::ui
