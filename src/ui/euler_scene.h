// The Euler pane's extras in its 3D scene: the gimbal rings and the three turns one by one
// (sandbox/euler_view.h computes them; this fills render::PaneScene).
#pragma once

#include "render/scene.h"
#include "sandbox/app_state.h"
#include "sandbox/key_curves.h"

namespace rotlab::ui {

// Ring radii, outermost first: outside the cube (half-diagonal 0.87) and the triad (1).
inline constexpr std::array<float, 3> kGimbalRingRadii = {1.36f, 1.21f, 1.06f};

// When state.showGimbalRings: the three rings at e(α) (highlighted near lock). When
// state.turns.shown: the object replaced by the turns applied up to state.turns.step, the
// frames after the completed turns as ghosts (instead of keys A and B) and the current
// turn's axis through the object. `curves` are the state's (sandbox/key_curves.h).
void addEulerPaneExtras(const sandbox::AppState& state, const sandbox::KeyCurves& curves, render::PaneScene& scene);

}  // namespace rotlab::ui
