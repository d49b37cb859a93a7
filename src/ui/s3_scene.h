// The S³ view (key S, `rotlab capture --pane s3`): drawn over the quaternion pane's viewport
// in place of its 3D view (ui/s3_scene.h has what it shows).
#pragma once

#include "sandbox/app_state.h"
#include "ui/panels.h"

struct ImDrawList;

namespace rotlab::ui {

// The pane colours the S³ view uses for each pane's path (and the legend).
inline constexpr unsigned kS3MatrixColour = 0xFF5A6EFFu;  // IM_COL32(255, 110, 90, 255)
inline constexpr unsigned kS3EulerColour = 0xFFFFC85Au;   // IM_COL32(90, 200, 255, 255)
inline constexpr unsigned kS3QuatColour = 0xFF3CD7FFu;    // IM_COL32(255, 215, 60, 255)

// The unit sphere (w = 0), A, B, −A, −B, Q(α), −Q(α), the short and long arcs (the pane's
// own one bright), the matrix lerp's nearest rotation and the Euler lerp, a legend and the
// one-line caption, all inside `pane`.
// `curves` are the state's (sandbox/key_curves.h).
void drawS3Scene(ImDrawList* draw, const sandbox::AppState& state, const sandbox::KeyCurves& curves,
                 const Viewport& pane, const UiFonts& fonts);

}  // namespace rotlab::ui
