// What the two GLFW hosts (the window, app/host_glfw.cpp, and the web page, app/host_web.cpp)
// do alike with GLFW's input: mouse events routed to the arcball by ui::ArcballMouseRouter
// (with Shift/Ctrl for axis constraints), scroll over the panes, and key releases held back one
// NewFrame. Each host owns one queue and forwards its callbacks to it.
#pragma once

#include "ui/frame.h"

#include <vector>

struct GLFWwindow;

namespace rotlab::app {

class GlfwInputQueue {
public:
    // A button press or release at the cursor (buttons 0..2), queued when it is the arcball's.
    void mouseButton(GLFWwindow* window, int button, int action, int mods);
    // A move, queued while a drag the arcball took is in progress.
    void cursorPos(double x, double y);
    // Wheel clicks, unless a Dear ImGui window wants the mouse.
    void scroll(double yOffset);
    // Dear ImGui 1.86 reads keys as up/down state at NewFrame, so a key pressed and released
    // within one frame (xdotool, a fast typist) would never be seen: a release waits here...
    void deferKeyRelease(int key, int scancode, int mods);
    // ...and reaches Dear ImGui's GLFW backend after the NewFrame that saw the key down.
    void releaseDeferredKeys(GLFWwindow* window);
    // This frame's mouse events and scroll into `input`; the queue is emptied.
    void takeInto(ui::FrameInput& input);

private:
    struct KeyRelease {
        int key, scancode, mods;
    };
    std::vector<ui::MouseEvent> mouse_;
    double scroll_ = 0.0;
    ui::ArcballMouseRouter router_;
    std::vector<KeyRelease> releases_;
};

}  // namespace rotlab::app
