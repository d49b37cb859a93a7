// Copy as code: a section of the inspector that shows the current key (or the interpolant)
// as a GLM, Eigen, SciPy or three.js snippet (math/code_snippet.h, the text `rotlab calc
// snippet` prints) with a button that copies it.
#pragma once

#include "sandbox/app_state.h"

namespace rotlab::ui {

// The quaternion the snippet shows: key A, key B, or slerp's q(α) (the quaternion pane).
Quat snippetRotation(const sandbox::AppState& state);
// The collapsible "Copy as code" section (inside the inspector's window).
void drawCodeSection(sandbox::AppState& state);

}  // namespace rotlab::ui
