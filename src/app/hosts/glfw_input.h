// What the two GLFW hosts (the window, app/hosts/host_glfw.cpp, and the web page, app/hosts/host_web.cpp)
// do alike with GLFW's input: mouse events routed to the arcball by sandbox::ArcballMouseRouter
// (with Shift/Ctrl for axis constraints), scroll over the panes, and key releases held back one
// NewFrame. Each host owns one queue and forwards its callbacks to it.
#pragma once

#include "sandbox/frame_input.h"

#include <vector>

struct GLFWwindow;

namespace rotlab::app {

// Dear ImGui 1.86 reads keys as up/down state at NewFrame, so a key pressed and released
// between two NewFrames (xdotool, a browser delivering both events before the next animation
// frame, a fast typist) would never be seen down. A release is held back until the NewFrame
// after the frame that began with its key down: frameBegins marks what that frame's NewFrame
// sees, takeSeen hands over what a NewFrame has seen.
class KeyReleaseQueue {
public:
    struct Release {
        int key, scancode, mods;
    };
    // A key went up: held back.
    void defer(Release release);
    // A frame begins: its NewFrame sees every key pressed so far down.
    void frameBegins();
    // The releases deferred before the last frameBegins (their key was seen down), in order,
    // removed from the queue; later ones wait for the next frame.
    std::vector<Release> takeSeen();

private:
    std::vector<Release> pending_;  // since the last frameBegins
    std::vector<Release> seen_;     // before it
};

class GlfwInputQueue {
public:
    // A button press or release at the cursor (buttons 0..2), queued when it is the arcball's.
    void mouseButton(GLFWwindow* window, int button, int action, int mods);
    // A move, queued while a drag the arcball took is in progress.
    void cursorPos(double x, double y);
    // Wheel clicks, unless a Dear ImGui window wants the mouse.
    void scroll(double yOffset);
    // A key release, held back (KeyReleaseQueue)...
    void deferKeyRelease(int key, int scancode, int mods);
    // ...reaches Dear ImGui's GLFW backend once a NewFrame has seen the key down.
    void releaseDeferredKeys(GLFWwindow* window);
    // The window's pixels per logical pixel (GLFW's content scale, the page's devicePixelRatio):
    // events are queued in logical pixels, the frame's coordinates.
    void setPixelsPerLogical(double scale) { pixelsPerLogical_ = scale > 0.0 ? scale : 1.0; }
    // This frame's mouse events and scroll into `input`; the queue is emptied. The frame
    // begins: its NewFrame sees the keys pressed so far.
    void takeInto(sandbox::FrameInput& input);

private:
    std::vector<sandbox::MouseEvent> mouse_;
    double scroll_ = 0.0;
    double pixelsPerLogical_ = 1.0;
    sandbox::ArcballMouseRouter router_;
    KeyReleaseQueue releases_;
};

}  // namespace rotlab::app
