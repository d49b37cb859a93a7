// What the two GLFW hosts (the window, app/hosts/host_glfw.cpp, and the web page, app/hosts/host_web.cpp)
// do alike with GLFW's input: Dear ImGui's context and GLFW backend over their window, mouse
// events routed to the arcball by sandbox::ArcballMouseRouter (with Shift/Ctrl for axis
// constraints), scroll over the panes, key releases held back one NewFrame, and the frame's
// clock. Each host makes its window, then one GlfwPlatform over it.
#pragma once

#include "app/hosts/host.h"
#include "sandbox/frame_input.h"

#include <functional>
#include <optional>
#include <vector>

struct GLFWwindow;

namespace rotlab::app {

// Dear ImGui 1.86 reads keys as up/down state at NewFrame, so a key pressed and released
// between two NewFrames (xdotool, a browser delivering both events before the next animation
// frame, a fast typist) would never be seen down. A release is held back until the NewFrame
// after the frame that began with its key down: frameBegins marks what that frame's NewFrame
// sees, takeSeen hands over what a NewFrame has seen.
// A character typed after a modifier's (Ctrl, Shift, Alt, Super) release in the same batch
// would be read with the modifier still down ("b" just after Ctrl+Q as Ctrl+B): it is held back
// with that release, and characters typed after a held one wait behind it, in typed order.
class KeyReleaseQueue {
public:
    struct Release {
        int key, scancode, mods;
    };
    // A key went up: held back.
    void defer(Release release);
    // A character typed now: true when it is held back (a modifier's release, or a held
    // character, is waiting), to be handed over by takeSeenCharacters; false: give it now.
    bool holdCharacter(unsigned int codepoint);
    // A frame begins: its NewFrame sees every key pressed so far down.
    void frameBegins();
    // The releases deferred before the last frameBegins (their key was seen down), in order,
    // removed from the queue; later ones wait for the next frame.
    std::vector<Release> takeSeen();
    // The characters held before the last frameBegins, in order, removed from the queue: given
    // after takeSeen's releases.
    std::vector<unsigned int> takeSeenCharacters();

private:
    std::vector<Release> pending_;  // since the last frameBegins
    std::vector<Release> seen_;     // before it
    bool modifierPending_ = false;  // a modifier's release among pending_
    std::vector<unsigned int> pendingCharacters_, seenCharacters_;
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
    // A typed character: to Dear ImGui at once, or held with a modifier's release
    // (KeyReleaseQueue::holdCharacter) and given with it.
    void character(GLFWwindow* window, unsigned int codepoint);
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

// Dear ImGui's platform side over one GLFW window, as both GLFW hosts run it.
class GlfwPlatform {
public:
    // Over `window` (its context current): our mouse, cursor and scroll callbacks, then Dear
    // ImGui's context (no imgui.ini) and GLFW backend, which chains to them, then our key
    // callback, which replaces the backend's: a press goes to `onKeyPress` first (the window's
    // quit keys) and then to the backend, a release is held back (KeyReleaseQueue); and our
    // character callback (GlfwInputQueue::character), which replaces the backend's too.
    GlfwPlatform(GLFWwindow* window, std::function<void(int key, int mods)> onKeyPress = {});
    ~GlfwPlatform();  // the backend, then Dear ImGui's context
    GlfwPlatform(const GlfwPlatform&) = delete;
    GlfwPlatform& operator=(const GlfwPlatform&) = delete;

    // The held-back releases the last NewFrame saw pressed reach the backend (before the
    // frame's new events).
    void releaseDeferredKeys();
    // Wheel clicks that do not come through GLFW (the page's pinch), as GLFW's would.
    void scroll(double clicks);
    // Window pixels per logical pixel for the events queued from now on (GlfwInputQueue).
    void setPixelsPerLogical(double scale);
    // Dear ImGui's platform NewFrame, its pointer in logical pixels (÷ pixelsPerLogical) and its
    // dt > 0 (two frames with one timestamp would give 0); and this frame's FrameInput: dt since
    // the last call clamped to [0, 0.1] s (a stall never jumps α), `windowSize` (logical), the
    // framebuffer's pixels, the queued mouse events and scroll, which are consumed.
    sandbox::FrameInput beginFrame(const Vec2& windowSize, double pixelsPerLogical);

    // What both hosts answer alike of their window (app/hosts/host.h): its context made
    // current, its framebuffer's size in pixels.
    void makeCurrent() const;
    int framebufferWidth() const;
    int framebufferHeight() const;

    // GLFW's callbacks (found through the window's user pointer).
    void onMouseButton(int button, int action, int mods);
    void onCursorPos(double x, double y);
    void onScroll(double yOffset);
    void onKey(int key, int scancode, int action, int mods);
    void onCharacter(unsigned int codepoint);

private:
    GLFWwindow* window_;
    std::function<void(int key, int mods)> onKeyPress_;
    GlfwInputQueue input_;
    double lastTime_ = 0.0;
    bool backendInitialized_ = false;
};

// What the two GLFW hosts answer alike as hosts (app/hosts/host.h), through their platform.
class GlfwPlatformHost : public Host {
public:
    void makeCurrent() override { platform_->makeCurrent(); }
    int framebufferWidth() const override { return platform_->framebufferWidth(); }
    int framebufferHeight() const override { return platform_->framebufferHeight(); }

protected:
    std::optional<GlfwPlatform> platform_;  // made by the host over its window
};

}  // namespace rotlab::app
