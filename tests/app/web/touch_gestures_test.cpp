// The page's touch gestures (app/web/touch_gestures.h): which mouse actions a finger makes, and in
// which frame each is due.
#include "app/web/touch_gestures.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

namespace {

using rotlab::Vec2;
using rotlab::Viewport;
using rotlab::app::PointerAction;
using rotlab::app::TouchGestures;
using Kind = PointerAction::Kind;

const Viewport kNoTabs{0.0, 0.0, 0.0, 0.0};
const Viewport kTabs{0.0, 50.0, 390.0, 40.0};

// A frame's actions as text: "move 10,20 press 10,20 scroll 1.5 next".
std::string describe(const std::vector<PointerAction>& actions) {
    std::string out;
    for (const PointerAction& a : actions) {
        if (!out.empty()) out += ' ';
        const auto at = [&] {
            return std::to_string(static_cast<int>(a.position.x)) + "," +
                   std::to_string(static_cast<int>(a.position.y));
        };
        switch (a.kind) {
            case Kind::Move: out += "move " + at(); break;
            case Kind::Press: out += "press " + at(); break;
            case Kind::Release: out += "release " + at(); break;
            case Kind::Scroll: out += "scroll"; break;
            case Kind::NextTab: out += "next"; break;
            case Kind::PreviousTab: out += "previous"; break;
            case Kind::Leave: out += "leave"; break;
        }
    }
    return out;
}

TEST(TouchGestures, OneFingerDragIsALeftDragWhosePressWaitsAFrameAfterThePointerMoved) {
    TouchGestures touches;
    touches.touchStart(7, {100.0, 200.0}, kNoTabs);
    touches.touchMove(7, {110.0, 205.0});
    // Frame 1: the pointer goes to the press point; the press waits for a NewFrame to see it
    // there (Dear ImGui's WantCaptureMouse, which routes the press, comes from that NewFrame).
    EXPECT_EQ(describe(touches.frameBegins()), "move 100,200");
    // Frame 2: the press, and the moves since.
    EXPECT_EQ(describe(touches.frameBegins()), "press 100,200 move 110,205");
    touches.touchMove(7, {130.0, 215.0});
    touches.touchEnd(7, {130.0, 215.0});
    // The release may come as soon as a NewFrame has seen the press; the pointer leaves the
    // canvas once a NewFrame has seen the release.
    EXPECT_EQ(describe(touches.frameBegins()), "move 130,215 move 130,215 release 130,215");
    EXPECT_EQ(describe(touches.frameBegins()), "leave");
    EXPECT_EQ(describe(touches.frameBegins()), "");
    EXPECT_EQ(touches.fingers(), 0u);
}

TEST(TouchGestures, ATapWithinOneFrameIsHeldDownAcrossANewFrame) {
    // The browser can deliver a tap's start and end before the next animation frame.
    TouchGestures touches;
    touches.touchStart(1, {40.0, 300.0}, kNoTabs);
    touches.touchEnd(1, {40.0, 300.0});
    EXPECT_EQ(describe(touches.frameBegins()), "move 40,300");
    EXPECT_EQ(describe(touches.frameBegins()), "press 40,300 move 40,300");
    EXPECT_EQ(describe(touches.frameBegins()), "release 40,300");
    EXPECT_EQ(describe(touches.frameBegins()), "leave");
    EXPECT_EQ(describe(touches.frameBegins()), "");
}

TEST(TouchGestures, ASecondFingerTurnsTheDragIntoAPinchThatTurnsNothing) {
    // Before the press was applied: it is dropped, and the pinch's pointer goes between the
    // fingers; no press, no release.
    TouchGestures touches;
    touches.touchStart(1, {100.0, 400.0}, kNoTabs);
    touches.touchStart(2, {200.0, 400.0}, kNoTabs);
    touches.touchMove(2, {300.0, 400.0});
    EXPECT_EQ(describe(touches.frameBegins()), "move 150,400");
    EXPECT_EQ(describe(touches.frameBegins()), "scroll");
    // After the press was applied: the pointer goes back to the press point and lifts there.
    TouchGestures late;
    late.touchStart(1, {100.0, 400.0}, kNoTabs);
    late.frameBegins();
    EXPECT_EQ(describe(late.frameBegins()), "press 100,400");
    late.touchMove(1, {120.0, 410.0});
    late.touchStart(2, {220.0, 410.0}, kNoTabs);
    EXPECT_EQ(describe(late.frameBegins()), "move 100,400 release 100,400 move 170,410");
}

TEST(TouchGestures, APinchIsWheelClicksWhoseZoomFollowsTheFingers) {
    TouchGestures touches;
    touches.touchStart(1, {100.0, 400.0}, kNoTabs);
    touches.touchStart(2, {200.0, 400.0}, kNoTabs);
    touches.frameBegins();  // the pointer between the fingers
    touches.touchMove(2, {250.0, 400.0});
    touches.touchMove(1, {50.0, 400.0});  // the fingers twice as far apart
    const std::vector<PointerAction> actions = touches.frameBegins();
    ASSERT_EQ(actions.size(), 1u);
    ASSERT_EQ(actions[0].kind, Kind::Scroll);
    // sandbox::zoomEye scales the eye's distance by 0.9 per click: twice the spread, half the distance.
    EXPECT_NEAR(std::pow(0.9, actions[0].clicks), 0.5, 1e-12);
    // Back together: zoomed out by as much.
    touches.touchMove(1, {100.0, 400.0});
    touches.touchMove(2, {200.0, 400.0});
    const std::vector<PointerAction> back = touches.frameBegins();
    ASSERT_EQ(back.size(), 1u);
    EXPECT_NEAR(back[0].clicks, -actions[0].clicks, 1e-12);
    // Lifting the fingers one by one makes no drag of the one left.
    touches.touchEnd(1, {100.0, 400.0});
    touches.touchMove(2, {260.0, 300.0});
    touches.touchEnd(2, {260.0, 300.0});
    EXPECT_EQ(describe(touches.frameBegins()), "leave");
    EXPECT_EQ(rotlab::app::pinchClicks(0.0, 10.0), 0.0);
}

TEST(TouchGestures, AHorizontalSwipeOnTheTabStripStepsATabAndATapPressesTheTabUnderIt) {
    TouchGestures touches;
    touches.touchStart(1, {300.0, 70.0}, kTabs);
    touches.touchMove(1, {200.0, 75.0});
    EXPECT_EQ(describe(touches.frameBegins()), "");  // nothing until it lifts
    touches.touchEnd(1, {180.0, 80.0});
    EXPECT_EQ(describe(touches.frameBegins()), "next");
    touches.touchStart(2, {100.0, 70.0}, kTabs);
    touches.touchEnd(2, {200.0, 70.0});
    EXPECT_EQ(describe(touches.frameBegins()), "previous");
    // Short, or more vertical than sideways: a tap where it landed.
    touches.touchStart(3, {100.0, 70.0}, kTabs);
    touches.touchEnd(3, {100.0 + TouchGestures::kSwipeMinPixels - 1.0, 72.0});
    touches.touchStart(4, {30.0, 60.0}, kTabs);
    touches.touchEnd(4, {80.0, 150.0});
    std::string frames;
    for (int i = 0; i < 8; ++i) frames += describe(touches.frameBegins()) + " | ";
    EXPECT_EQ(frames, "move 100,70 | press 100,70 | release 100,70 | leave move 30,60 | press 30,60 | "
                      "release 30,60 | leave |  | ");
    // Outside the strip the same swipe is a drag.
    touches.touchStart(5, {300.0, 300.0}, kTabs);
    touches.touchEnd(5, {180.0, 300.0});
    EXPECT_EQ(describe(touches.frameBegins()), "move 300,300");
}

TEST(TouchGestures, StepPaneTabWalksMatrixEulerQuaternionS3AndStopsAtTheEnds) {
    rotlab::sandbox::AppState state;
    state.shownPane = rotlab::sandbox::PaneKind::MatrixLerp;
    std::string walk;
    const auto name = [&] {
        return state.shownPane == rotlab::sandbox::PaneKind::MatrixLerp  ? "M"
               : state.shownPane == rotlab::sandbox::PaneKind::EulerLerp ? "E"
               : state.showS3                                       ? "S"
                                                                    : "Q";
    };
    for (int i = 0; i < 4; ++i) {
        rotlab::app::stepPaneTab(state, +1);
        walk += name();
    }
    for (int i = 0; i < 4; ++i) {
        rotlab::app::stepPaneTab(state, -1);
        walk += name();
    }
    EXPECT_EQ(walk, "EQSSQEMM");
}

}  // namespace
