// The demos in the window: the toolbar's Demos menu, the card a demo shows (title, what to
// look at, the claim of the notes) and the presenter's keys that step through the menu.
#pragma once

#include "sandbox/app_state.h"
#include "sandbox/demo_library.h"
#include "sandbox/layout.h"
#include "ui/panels.h"

namespace rotlab::ui {

// The toolbar's "Demos" button and its popup: one item per demo, in the menu's order; choosing
// one sets the whole state (openDemo). Nothing when the host gave no demos.
void drawDemosMenu(sandbox::AppState& state, const sandbox::DemoLibrary& demos);

// The card of state.card where layout.card says (never over a 3D view), until its × closes
// it; ▾/▸ folds it to its title and back; Restart (a demo's card) loads the demo again
// (restartDemo).
void drawDemoCard(sandbox::AppState& state, const sandbox::Layout& layout, const UiFonts& fonts, const sandbox::DemoLibrary& demos);

// Right / Page Down: the next demo in the menu; Left / Page Up: the previous (steppedDemo),
// when no text field has the keyboard and no modifier is held.
void handleDemoKeys(sandbox::AppState& state, const sandbox::DemoLibrary& demos);

}  // namespace rotlab::ui
