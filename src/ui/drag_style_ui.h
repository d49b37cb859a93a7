// The drag styles and axis constraints in the window (math/arcball.h does the math): the
// toolbar's controls, the inspector's loop readout, the constraint's great circle over the
// pane, and their shortcuts. Used by toolbar.cpp, inspector.cpp, overlay.cpp and help.cpp.
#pragma once

#include "sandbox/app_state.h"
#include "ui/panels.h"

#include <array>

struct ImDrawList;

namespace rotlab::ui {

// The toolbar's switches: the drag style's two sides, and the S³ view's off / on labels.
inline constexpr std::array<const char*, 2> kDragStyleLabels = {"arcball", "trackball"};
inline constexpr std::array<const char*, 2> kS3ToggleLabels = {"S³ off", "S³ on"};

// T: arcball ↔ trackball.
void toggleDragStyle(sandbox::AppState& state);

// Toolbar widgets (groups DragStyle and S3 of sandbox::kToolbarGroups): the style as a switch
// "arcball|trackball" with the one in use lit, and the S³ view's toggle "S³ off" / "S³ on".
void drawDragStyleControls(sandbox::AppState& state);
void drawS3Toggle(sandbox::AppState& state);
// Inspector widgets: the constraint axes (free | eye | object) and pick (nearest | x | y | z).
void drawConstraintControls(sandbox::AppState& state);

// While dragging: the pointer's distance from its press point and, back within
// kLoopClosedPixels of it, the residual rotation (0° for the arcball, the enclosed area for
// the trackball) beside the enclosed area itself.
void drawLoopReadout(const sandbox::AppState& state);

// The constraint's great circle on the sphere (the points ⟂ axis), front half bright, back
// half faint, seen through the screen-space hack (v at c + r (v.x, −v.y)), with the
// projections c0, c1 of v0, v1 on it as dots.
void drawConstraintCircle(ImDrawList* draw, const ScreenCircle& circle, const Vec3& axis, const Vec3& c0,
                          const Vec3& c1);

}  // namespace rotlab::ui
