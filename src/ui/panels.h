// The Dear ImGui panels over AppState, one function and one file each (ui/frame.cpp calls
// them in order); what they share is in ui/panel_style.h:
//   drawToolbar   toolbar.cpp       α slider + typed entry, play/pause, speed, loop,
//                                   ping-pong, target, frame, font size
//   drawTimeline  timeline.cpp      more than two keys: the keys' markers and the time
//                                   cursor; add, delete, select, drag to reorder
//   drawInspector inspector.cpp     the drag readout, key A/B editors, copy/paste, reset
//   drawFormulas  formulas_panel.cpp  the inspector's Formulas (key M): R(q), q_a q_b, inverse,
//                                   sandwich, Rbt, its inverse and compose, A Q A⁻¹ O
//   drawNumbers   pane_numbers.cpp  each pane's live numbers and its angular-speed plot
//   drawOverlay   overlay.cpp       separators, pane titles and the arcball (circle, v0, v1,
//                                   the arc) over the panes
//   drawDemoCard  demo_card.cpp     a demo's card; the Demos menu the toolbar shows
//   drawHelp      help.cpp          every shortcut (kShortcuts); the shortcuts and the
//                                   clipboard copy/paste of the state live there too
#pragma once

#include "sandbox/app_state.h"
#include "sandbox/key_curves.h"
#include "ui/frame.h"
#include "sandbox/layout.h"

#include <array>
#include <string>
#include <string_view>
#include <vector>

struct ImFont;

namespace rotlab::ui {

struct UiFonts {
    ImFont* text = nullptr;   // DejaVu Sans at the font size
    ImFont* mono = nullptr;   // DejaVu Sans Mono at the font size: the numbers
    ImFont* title = nullptr;  // DejaVu Sans Bold at 1.25× : pane titles, "NOT A ROTATION"
};

struct Shortcut {
    std::string_view keys;
    std::string_view action;
};
inline constexpr std::array<Shortcut, 23> kShortcuts = {{
    {"Space", "play / pause α"},
    {"A / B / E", "arcball target: key A, key B, the eye"},
    {"K", "add a key at the current pose (3 or more: the timeline)"},
    {"Delete", "delete the selected key (while more than two)"},
    {"F", "frame the whole trajectory (the eye fits every key); a double tap or click in a pane too"},
    {"W", "arcball frame: object-eye ↔ world-eye"},
    {"P", "quaternion pane: short way ↔ long way"},
    {"G", "Euler pane: gimbal rings on / off"},
    {"T", "drag style: arcball ↔ trackball"},
    {"S", "the S³ view in place of the quaternion pane"},
    {"Shift / Ctrl + drag", "constrain to the nearest eye / object axis"},
    {"Left-drag in a pane", "arcball: rotate the target"},
    {"Wheel over a pane", "zoom the eye"},
    {"+ / −", "font size up / down"},
    {"H or ?", "this help"},
    {"I", "show / hide the inspector (wider panes)"},
    {"M", "the notes' formulas with live numbers (the inspector's Formulas)"},
    {"→ / ← or Page Down / Up", "next / previous demo (the Demos menu's order)"},
    {"Ctrl+C", "copy the state as one line of JSON"},
    {"Ctrl+V", "paste a state (JSON) from the clipboard"},
    {"Ctrl+click a slider", "type a value"},
    {"Esc", "quit (window)"},
    {"Ctrl+Q", "quit (window)"},
}};

// The Help window's rows, in order: kShortcuts, each key once.
std::vector<Shortcut> helpShortcuts();

inline constexpr float kMinFontSize = 10.0f;
inline constexpr float kMaxFontSize = 48.0f;

// Returns the toolbar groups drawn wider than kToolbarGroups says (empty unless a label grew):
// Frame::clippedPanels reports them. `demos` fills its Demos menu (ui/demo_card.h).
std::vector<std::string> drawToolbar(sandbox::AppState& state, const sandbox::Layout& layout, const UiFonts& fonts,
                                     const sandbox::DemoLibrary& demos);
// The panels that evaluate the panes' curves read them through `curveCache` (ui::Frame's).
void drawNumbers(sandbox::AppState& state, sandbox::KeyCurveCache& curveCache, const sandbox::Layout& layout,
                 const UiFonts& fonts);
// Nothing with two keys (layout.timeline is 0 tall).
void drawTimeline(sandbox::AppState& state, const sandbox::Layout& layout, const UiFonts& fonts);
void drawInspector(sandbox::AppState& state, sandbox::KeyCurveCache& curveCache, const sandbox::Layout& layout,
                   const UiFonts& fonts, const sandbox::StateCodec& codec);
void drawOverlay(const sandbox::AppState& state, sandbox::KeyCurveCache& curveCache, const sandbox::Layout& layout,
                 const UiFonts& fonts);
// Inside the inspector: the collapsible Formulas section (formulas_panel.cpp).
void drawFormulas(sandbox::AppState& state, sandbox::KeyCurveCache& curveCache, const UiFonts& fonts);
// Key M and the toolbar's Formulas button open it: sandbox::toggleFormulas (sandbox/formulas.h).
void drawHelp(sandbox::AppState& state, const UiFonts& fonts);

// Keyboard shortcuts of kShortcuts (all but quitting, which the window host handles), read
// from this frame's Dear ImGui input when no text field has the keyboard.
void handleShortcuts(sandbox::AppState& state, const sandbox::StateCodec& codec, const sandbox::Layout& layout);

// Shows or hides the inspector (key I, the toolbar's button): the column, or where the layout
// makes it a drawer, opens or closes the drawer.
void toggleInspector(sandbox::AppState& state, const sandbox::Layout& layout);

// Narrow layouts: the pane tabs, Matrix · Euler · Quaternion · S³ (nothing otherwise).
void drawPaneTabs(sandbox::AppState& state, const sandbox::Layout& layout);

// Copy/paste through the ImGui clipboard; the outcome goes to state.statusMessage.
void copyState(sandbox::AppState& state, const sandbox::StateCodec& codec);
void pasteState(sandbox::AppState& state, const sandbox::StateCodec& codec);

}  // namespace rotlab::ui
