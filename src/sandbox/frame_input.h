// What a host hands the frame each frame: its size, time step, mouse events and captions, and
// the state codec for copy/paste. Pure data, shared by every host and the frame.
#pragma once

#include "sandbox/app_state.h"

#include <functional>
#include <string>
#include <vector>

namespace rotlab::sandbox {

// Light text on a dark box. `position` (window pixels) is the box's corner that `corner`
// names: the box is the text's size plus a margin of 0.3 font sizes on each side.
struct Caption {
    enum class Corner { TopLeft, TopRight, BottomLeft, BottomRight };
    std::string text;  // UTF-8, one line
    Vec2 position{0.0};
    Corner corner = Corner::TopLeft;
};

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
    // sits beside or under the panes, so a crop would show a piece of it, or none
    // (--caption labels a one-pane picture instead).
    bool drawCard = true;
};

// Device pixels per logical pixel, framebufferWidth / windowSize.x to a hundredth (1 when
// either is empty): the scale the fonts are rasterized at and the draw lists are drawn with.
float pixelRatio(const FrameInput& input);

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

}  // namespace rotlab::sandbox
