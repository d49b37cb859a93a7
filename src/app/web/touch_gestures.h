// Touch on the page, as the mouse: the browser's touches (app/web/web_main.cpp forwards them, in
// logical pixels) become the pointer actions a mouse would make, staged over frames the way
// Dear ImGui 1.86 and the arcball's router need them. Pure: no browser, no GLFW; tested natively.
//   one finger            the left button: press where it lands, moves, release where it lifts
//   two fingers           a pinch: wheel clicks over the point between them (spread = zoom in)
//   one finger on the tab strip (a narrow layout's pane tabs): a tap presses the tab under it;
//                         a horizontal swipe steps to the next (leftwards) or previous tab
// When the fingers lift, the pointer leaves the canvas (nothing stays hovered, as nothing is
// under a lifted finger).
#pragma once

#include "math/arcball.h"
#include "sandbox/app_state.h"

#include <cstdint>
#include <deque>
#include <vector>

namespace rotlab::app {

struct PointerAction {
    enum class Kind { Move, Press, Release, Scroll, NextTab, PreviousTab, Leave };
    Kind kind = Kind::Move;
    Vec2 position{0.0};  // Move, Press, Release: where the pointer is (logical pixels)
    double clicks = 0.0;  // Scroll: wheel clicks, positive zooms in (sandbox::zoomEye)
};

// Wheel clicks for a pinch whose fingers' distance went from `from` to `to`: the eye's distance
// scales by from/to (sandbox::zoomEye multiplies it by 0.9 per click), so the picture grows with the
// fingers: log(to / from) / log(1 / 0.9).
double pinchClicks(double from, double to);

// The tab a swipe steps to in the tab strip's order Matrix · Euler · Quaternion · S³ (the
// quaternion pane with the S³ view), `direction` +1 next / −1 previous, stopping at the ends.
void stepPaneTab(sandbox::AppState& state, int direction);

class TouchGestures {
public:
    // A swipe on the tab strip: at least this far sideways (logical pixels), and more sideways
    // than twice its vertical travel.
    static constexpr double kSwipeMinPixels = 40.0;

    // A finger `id` touched down at `position`; `tabs` is the layout's tab strip (0 tall: none).
    void touchStart(std::int64_t id, Vec2 position, const Viewport& tabs);
    void touchMove(std::int64_t id, Vec2 position);
    // A finger lifted (or the browser cancelled it: the same, the pointer lifts where it is).
    void touchEnd(std::int64_t id, Vec2 position);

    // A frame begins (before its Dear ImGui NewFrame): the actions to apply now, in order. A
    // press waits for the frame after the one whose NewFrame first saw the pointer at its
    // position (Dear ImGui's hover and WantCaptureMouse, which route the press, come from that
    // NewFrame); a release waits until a NewFrame has seen its press; a pinch's clicks wait
    // until a NewFrame has seen the pointer between the fingers; the pointer leaves once a
    // NewFrame has seen the release where it was made (a button is pressed on that frame).
    // The rest wait in order.
    std::vector<PointerAction> frameBegins();

    // How many fingers are down.
    std::size_t fingers() const { return fingers_.size(); }

private:
    enum class Mode { Idle, Drag, TabPending, Pinch, Lifting };
    struct Finger {
        std::int64_t id;
        Vec2 position;
    };
    struct Queued {
        PointerAction action;
        std::uint64_t gesture;  // which gesture queued it
    };
    Finger* finger(std::int64_t id);
    void queue(PointerAction::Kind kind, Vec2 position, double clicks = 0.0);
    void startPinch();

    std::vector<Finger> fingers_;
    Mode mode_ = Mode::Idle;
    std::uint64_t gesture_ = 0;  // counts gestures (a finger down on an empty screen starts one)
    Vec2 start_{0.0};            // where the gesture's first finger touched down
    double pinchFrom_ = 0.0;     // the fingers' distance when the pinch began
    double pinchClicks_ = 0.0;   // clicks queued so far in this pinch
    std::deque<Queued> pending_;
    std::uint64_t frame_ = 0;
    std::uint64_t moveFrame_ = 0;   // the last frame a Move was applied in
    std::uint64_t pressFrame_ = 0;  // the last frame a Press was applied in
    std::uint64_t releaseFrame_ = 0;  // the last frame a Release was applied in
};

}  // namespace rotlab::app
