// One frame of rotlab: state × input → state, pixels (CONTRACT between ui/ and the hosts in
// app/; ui/ owns the implementation). The window host and the headless capture host both
// call exactly this; only how they fill FrameInput and where the pixels go differ.
#pragma once

#include "ui/app_state.h"
#include "ui/caption.h"
#include "ui/demo_library.h"

#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace rotlab::ui {

// A mouse event for the arcball, in window pixels (origin top-left, y down).
struct MouseEvent {
    enum class Kind { Press, Move, Release };
    Kind kind = Kind::Move;
    int button = 0;  // 0 left, 1 right, 2 middle
    Vec2 position{0.0};
    // Modifier keys held; at a press they constrain the drag (Shift: eye axes, Ctrl: object).
    bool shift = false;
    bool ctrl = false;
};

// Which mouse events reach the arcball — the one rule both hosts follow: a press only when no
// Dear ImGui widget wants the mouse; after it, moves and releases until every press it let
// through is released. Moves outside a drag never reach it.
class ArcballMouseRouter {
public:
    // True when `event` belongs to the arcball; counts the presses it lets through.
    bool accept(const MouseEvent& event, bool widgetWantsMouse);

private:
    int buttonsDown_ = 0;  // presses passed to the arcball and not yet released
};

struct FrameInput {
    double dtSeconds = 1.0 / 60.0;
    // Logical pixels: the layout's, Dear ImGui's and the mouse's coordinates. The host turns
    // its own into these (GLFW's content scale, the page's devicePixelRatio, capture --scale).
    Vec2 windowSize{1600.0, 900.0};
    int framebufferWidth = 1600;     // device pixels, only for rendering (HiDPI: a multiple)
    int framebufferHeight = 900;
    // Arcball events, in order. The host passes only those not taken by a Dear ImGui widget.
    std::vector<MouseEvent> mouse;
    double scrollY = 0.0;  // wheel clicks over a pane this frame (zooms the eye)
    // Text the host lays over the frame (capture's --caption and sheet labels; none in the
    // window), drawn after the panels in the title font (ui/caption.h).
    std::vector<Caption> captions;
    // Whether a demo's card is drawn. capture's one-pane crops (--pane) leave it out: the card
    // spans the panes from the first, so a crop would show a piece of it, and in one pane it
    // would cover the picture (--caption labels a one-pane picture instead).
    bool drawCard = true;
};

// Device pixels per logical pixel, framebufferWidth / windowSize.x to a hundredth (1 when
// either is empty): the scale the fonts are rasterized at and the draw lists are drawn with.
float pixelRatio(const FrameInput& input);

// Advance the state by the input without drawing anything: playback of α, arcball drags
// (press in a pane begins one, moves rotate the target, release ends it), scroll zoom.
// Pure: no GL, no ImGui; the tests and the capture's replay use it directly.
void applyInput(AppState& state, const FrameInput& input);

// Copy/paste of the whole state as one line of JSON. The JSON form belongs to the app layer
// (app/state_file.h), which ui/ must not include, so the host hands these two down.
struct StateCodec {
    std::function<std::string(const AppState&)> serialize;
    // Parses JSON over `current` (fields it leaves out keep their values); throws a
    // std::exception whose what() is a one-line message naming the bad field.
    std::function<AppState(const std::string& json, const AppState& current)> parse;
    // Optional, set by a host that has an address to share (the web page): puts a link that
    // carries `state` on the clipboard — the inspector's "Copy link" (ui/inspector.cpp).
    std::function<void(const AppState&)> copyLink;
};

// The drawing half. Needs a current GL context loaded with render::loadGl and a current
// Dear ImGui context whose platform side (display size, mouse, keys, time) the host has
// filled for this frame; the constructor initializes the ImGui OpenGL3 backend.
class Frame {
public:
    Frame();                          // copy/paste disabled
    explicit Frame(StateCodec codec);  // copy/paste through `codec` (Ctrl+C / Ctrl+V, buttons)
    Frame(StateCodec codec, DemoLibrary demos);  // and the Demos menu, ←/→ through `demos`
    ~Frame();
    Frame(const Frame&) = delete;
    Frame& operator=(const Frame&) = delete;

    // applyInput, then ImGui::NewFrame, the three panes and the panels, ImGui::Render, and
    // the GL draw into the default framebuffer of the current context.
    void run(AppState& state, const FrameInput& input);

    // The fixed panels (toolbar, inspector, numbers) whose content did not fit in the last
    // frame and has no scrollbar to reach it, each as "name: what overflowed". Empty when every
    // word is on screen or a scroll away. Tests call it after a few settled frames.
    std::vector<std::string> clippedPanels() const;

    // True when the last frame laid every fixed panel out as the frame before it had: each
    // panel's content is the size Dear ImGui sized its scrollbars for, so the next frame of
    // the same state draws the same pixels. Dear ImGui sizes scrollbars from the previous
    // frame's content, so a change of α that changes a panel's content (a line grows) takes a
    // second frame to show steady; headless capture draws until this holds.
    bool layoutSettled() const;

private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

}  // namespace rotlab::ui
