// The window's layout as a pure function of its size and the font size: a toolbar strip
// across the top, three equal 3D panes side by side under it with each pane's live numbers
// below it, and the inspector as a column on the right under the toolbar. The frame computes
// it once (frameLayout) and hands it to applyInput (which pane a press hit) and the panels;
// capture's --pane crop and a demo's replay call frameLayout too, so all agree to the pixel.
#pragma once

#include "math/arcball.h"
#include "render/scene.h"
#include "sandbox/app_state.h"
#include "sandbox/frame_input.h"

#include <array>
#include <cstddef>
#include <optional>

namespace rotlab::sandbox {

inline constexpr int kPaneCount = 3;
inline constexpr std::array<PaneKind, kPaneCount> kAllPanes = {
    PaneKind::MatrixLerp, PaneKind::EulerLerp, PaneKind::QuatPower};

// The toolbar: two rows of groups. A group stays on one line; a row wraps between its groups
// when the next one does not fit. Each group's width in font sizes is an upper bound of what
// Dear ImGui draws for it (tests/ui/frame_fit_test.cpp checks nothing clips); the toolbar
// wraps by these same widths (toolbarLineStarts), so the layout knows how many lines the
// toolbar takes at any window width and font size. A new toolbar control joins a group or
// adds one here.
enum class ToolbarGroup {
    Alpha, Speed, Loop, PingPong, DragStyle, S3, Target, Frame, Font, Help, Inspector, Formulas, Demos
};
struct ToolbarGroupSpec {
    ToolbarGroup group;
    double widthFonts;  // at most this many font sizes wide
    bool startsRow;     // the first group of the second row starts a line whatever the room
};
inline constexpr std::array<ToolbarGroupSpec, 13> kToolbarGroups = {{
    {ToolbarGroup::Alpha, 27.0, true},
    {ToolbarGroup::Speed, 8.5, false},
    {ToolbarGroup::Loop, 4.0, false},
    {ToolbarGroup::PingPong, 6.5, false},
    {ToolbarGroup::DragStyle, 8.8, false},  // the "arcball|trackball" switch (ui/drag_style_ui.h)
    {ToolbarGroup::S3, 4.0, false},         // the "S³ off" / "S³ on" toggle
    {ToolbarGroup::Target, 12.5, true},
    {ToolbarGroup::Frame, 17.0, false},
    {ToolbarGroup::Font, 7.6, false},
    {ToolbarGroup::Help, 2.8, false},
    {ToolbarGroup::Inspector, 4.8, false},
    {ToolbarGroup::Formulas, 4.8, false},  // opens the inspector's Formulas (key M)
    {ToolbarGroup::Demos, 5.5, false},  // the Demos menu's button (ui/demo_card.h)
}};
// Which groups start a line when the toolbar has `roomFonts` font sizes of width inside its
// padding: a row's groups packed left to right, parted by the item spacing.
std::array<bool, kToolbarGroups.size()> toolbarLineStarts(double roomFonts);

// How the window is laid out, from its size in logical pixels and the font size:
//   Wide       three panes side by side, the inspector a column on the right (or hidden);
//   Projector  three panes, but the font is too large for today's proportions: the 3D views
//              keep half the window's height, the inspector opens as a drawer, a card docks
//              over the numbers;
//   Narrow     a phone or a portrait tablet: one pane at a time, chosen by tabs, the toolbar
//              folded into one row, the inspector a drawer;
//   Solo       one pane alone (the page's #pane=), as Narrow without the tabs.
enum class LayoutMode { Wide, Projector, Narrow, Solo };

// What the layout depends on: every length in logical pixels (framebuffer pixels only render).
struct LayoutRequest {
    Vec2 windowSize{1600.0, 900.0};
    float fontSize = 18.0f;
    InspectorVisibility inspector = InspectorVisibility::Shown;
    std::size_t keyCount = 2;
    PaneKind shownPane = PaneKind::QuatPower;  // the pane Narrow and Solo show
    bool soloPane = false;                     // Solo whatever the width
    bool operator==(const LayoutRequest&) const = default;
};
// The request for this state and window.
LayoutRequest layoutRequest(const Vec2& windowSize, const AppState& state);

// Rectangles in logical window pixels (origin top-left, y down; math's Viewport).
struct Layout {
    LayoutRequest request;  // what it was computed from
    LayoutMode mode = LayoutMode::Wide;
    // One row (Play, α, and a menu holding the rest) when the groups would wrap into more than
    // two lines, and always in Narrow and Solo.
    bool toolbarFolded = false;
    Viewport toolbar;                          // α, playback, target, frame, font size
    Viewport timeline;                         // under the toolbar, more than two keys only
                                               // (0 tall with two: nothing changes then)
    Viewport tabs;                             // Narrow: the pane tabs (0 tall otherwise)
    std::array<Viewport, kPaneCount> panes;    // the 3D viewports, left to right; a pane not
                                               // shown (Narrow, Solo) is 0 × 0
    std::array<Viewport, kPaneCount> numbers;  // each pane's live numbers, under it (or beside
                                               // it in a landscape Narrow layout)
    // The inspector: a column at the right (Wide; 0 wide when hidden), or where its drawer
    // opens over the panes (inspectorDrawer: Projector, Narrow, Solo).
    Viewport inspector;
    bool inspectorDrawer = false;
    // Where a demo's card may sit: its width is the card's text width. Never over a 3D view (the
    // class compares the trails there), the toolbar or a tab: a Wide card in the inspector's
    // column, anchored to this rectangle's bottom-left (the drag readout at the column's top
    // stays in sight); any other (and a Wide one with the inspector hidden) over the numbers,
    // anchored to its top-left.
    Viewport card;
    bool cardAnchoredBottom = true;
};

// The one layout function: the window, capture, the page and a demo's replay all call it.
// Three panes share the width when each gets 11 font sizes (beside the inspector
// column, max(20 font sizes, 22 % of the width), or without it as a drawer); else one pane
// (Narrow). Toolbar height = its wrapped lines (sandbox::toolbarLineStarts), or one row folded;
// numbers height = 12 text lines + a plot, but the 3D views keep at least half the window's
// height. Every rectangle is snapped to whole pixels; none is negative.
Layout computeLayout(const LayoutRequest& request);
Layout computeLayout(const Vec2& windowSize, float fontSize,
                     InspectorVisibility inspector = InspectorVisibility::Shown,
                     std::size_t keyCount = 2);
// computeLayout for this state's font size, inspector, keys and shown pane.
Layout computeLayout(const Vec2& windowSize, const AppState& state);
// The frame's layout: computeLayout(layoutRequest(input.windowSize, state)). What every caller
// that lays out a frame of this state uses: the frame, capture, a demo's replay, the page.
Layout frameLayout(const AppState& state, const FrameInput& input);

// True when the layout draws `pane` (its viewport is not empty).
bool isShown(const Layout& layout, PaneKind pane);

// Index 0, 1, 2 of a pane, left to right.
constexpr int paneIndex(PaneKind pane) { return static_cast<int>(pane); }
// The pane whose 3D viewport contains `pixel` (half-open rectangles), or nullopt.
std::optional<PaneKind> paneAt(const Layout& layout, const Vec2& pixel);
// True when `pixel` lies in the half-open rectangle [x, x+w) × [y, y+h).
bool contains(const Viewport& rect, const Vec2& pixel);

// A window-pixel rectangle (y down) as a GL viewport in framebuffer pixels (y up):
// scale by framebuffer/window, flip y. Used for the pane viewports and for --pane crops.
render::PixelRect toFramebufferRect(const Viewport& rect, const Vec2& windowSize,
                                    int framebufferWidth, int framebufferHeight);

}  // namespace rotlab::sandbox
