// Copy as code: a section of the inspector that shows the current key (or the interpolant)
// as a GLM, Eigen, SciPy or three.js snippet (math/code_snippet.h, the text `rotlab calc
// snippet` prints) with a button that copies it.
#pragma once

#include "sandbox/app_state.h"
#include "sandbox/key_curves.h"

namespace rotlab::ui {

// The quaternion the snippet shows: key A, key B, or slerp's q(α) (the quaternion pane, by the
// state's curves `curves`).
Quat snippetRotation(const sandbox::AppState& state, const sandbox::KeyCurves& curves);
// The collapsible "Copy as code" section (inside the inspector's window).
void drawCodeSection(sandbox::AppState& state, sandbox::KeyCurveCache& curveCache);

}  // namespace rotlab::ui
