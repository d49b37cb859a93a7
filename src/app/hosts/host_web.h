// The web host: the page's canvas as a GLFW window (emscripten's built-in GLFW, WebGL 2),
// Dear ImGui's GLFW platform backend, and the arcball's mouse events queued for
// sandbox::FrameInput. Thin like the window host: the frame is ui::Frame, in logical pixels (the
// canvas's CSS pixels). What differs: the canvas follows the browser window's CSS size ×
// devicePixelRatio, nothing quits (Esc and Ctrl+Q do nothing here), touches arrive as mouse
// actions (pointerAction, app/web/touch_gestures.h), and the state comes from and goes to the
// page's address (app/files/web_link.h).
#pragma once

#include "app/hosts/glfw_input.h"
#include "app/web/touch_gestures.h"
#include "sandbox/frame_input.h"

#include <string>
#include <vector>

struct GLFWwindow;

namespace rotlab::app {

class WebHost final : public GlfwPlatformHost {
public:
    // Makes the canvas (#canvas) a WebGL 2 context sized to its CSS box × devicePixelRatio,
    // with a Dear ImGui context and its GLFW backend. Throws std::runtime_error without WebGL 2.
    WebHost();
    ~WebHost() override;
    WebHost(const WebHost&) = delete;
    WebHost& operator=(const WebHost&) = delete;

    // Dear ImGui's platform NewFrame plus this frame's FrameInput: the canvas resized to its
    // CSS box × devicePixelRatio when that changed; windowSize the CSS box (logical pixels),
    // the framebuffer the canvas's pixels, the pointer (ours and Dear ImGui's) in CSS pixels;
    // dt since the last frame in (0, 0.1] s (headless browsers can give two frames one
    // timestamp; Dear ImGui needs dt > 0); the queued mouse events and scroll, which are consumed.
    sandbox::FrameInput beginFrame() override;
    // Nothing: the browser shows the canvas when the animation frame returns.
    void endFrame() override {}

    // devicePixelRatio (2 on a HiDPI laptop): device pixels per CSS pixel.
    double pixelRatio() const;

    // A touch's mouse action at CSS pixel `position`, through emscripten's GLFW as a mouse
    // event of the left button would come (so Dear ImGui and the arcball see the one mouse);
    // Leave moves it far off the canvas; Scroll goes to the queue as wheel clicks.
    // NextTab/PreviousTab are the page's, not here.
    void pointerAction(const PointerAction& action);

private:
    // Resizes the canvas to its CSS box × devicePixelRatio when that changed; returns the box.
    Vec2 fitCanvas();

    GLFWwindow* window_ = nullptr;
    double pixelsPerLogical_ = 1.0;  // canvas pixels per CSS pixel, as of the last fitCanvas
};

// The page's side of the link (location.hash, history.replaceState, the clipboard, the
// one-line message), for web_main.cpp.
std::string pageLocationHash();
void replacePageHash(const std::string& hash);
void copyPageLinkToClipboard();
void showPageMessage(const std::string& message);
// Sets Module.firstFrameMs = performance.now() once: when the first frame has been drawn.
void markPageFirstFrame();

}  // namespace rotlab::app
