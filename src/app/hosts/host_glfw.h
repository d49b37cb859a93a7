// The GLFW window host: a resizable window with a GL 3.3 core context, Dear ImGui's GLFW
// platform backend, and the arcball's mouse events queued for sandbox::FrameInput. Thin: the
// frame itself is ui::Frame, shared with the headless capture host.
#pragma once

#include "app/hosts/glfw_input.h"
#include "render/gl_context.h"
#include "sandbox/frame_input.h"

#include <stdexcept>
#include <string>
#include <vector>

struct GLFWwindow;

namespace rotlab::app {

// glfwInit failed: no display to open a window on (the caller suggests `rotlab capture`).
class NoDisplayError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

enum class WindowVisibility { Shown, Hidden };

class GlfwHost final : public render::GlHost {
public:
    // Opens a width × height window (logical pixels) titled `title`, GL 3.3 core, current,
    // with a Dear ImGui context and its GLFW backend. Throws NoDisplayError when GLFW cannot
    // reach a display, std::runtime_error when the GL 3.3 core context cannot be made.
    GlfwHost(int width, int height, const char* title, WindowVisibility visibility);
    ~GlfwHost() override;
    GlfwHost(const GlfwHost&) = delete;
    GlfwHost& operator=(const GlfwHost&) = delete;

    void makeCurrent() override;
    int framebufferWidth() const override;
    int framebufferHeight() const override;
    // The window's size in logical pixels (the mouse's coordinates).
    Vec2 windowSize() const;
    // The monitor's content scale (HiDPI: 2 on a 2× display), from glfwGetWindowContentScale.
    float contentScale() const;
    // glfwGetProcAddress, for render::loadGl.
    static render::GetProcAddress getProcAddress();
    // Sets where Dear ImGui keeps its window layout (imgui.ini); empty: nowhere (the default).
    // The host keeps the path alive until Dear ImGui's context is destroyed (which saves it).
    void setIniFile(std::string path);

    // Processes window events; mouse events the arcball should see are queued.
    void pollEvents();
    // Dear ImGui's platform NewFrame plus this frame's FrameInput (dt since the last call,
    // sizes, the queued mouse events and scroll, which are consumed).
    sandbox::FrameInput beginFrame();
    void swapBuffers();
    bool shouldClose() const;
    void requestClose();
    // Vsync on (1) or off (0): the benchmark turns it off.
    void setSwapInterval(int interval);

    GLFWwindow* window() const { return window_; }

    // GLFW callbacks (chained by Dear ImGui's backend); public only for the C callbacks.
    void onMouseButton(int button, int action, int mods = 0);
    void onCursorPos(double x, double y);
    void onScroll(double yOffset);
    void onKey(int key, int scancode, int action, int mods);

private:
    GLFWwindow* window_ = nullptr;
    GlfwInputQueue input_;  // mouse, scroll and held-back key releases (app/hosts/glfw_input.h)
    double lastTime_ = 0.0;
    bool imguiGlfwInitialized_ = false;
    std::string iniPath_;  // outlives ImGui::DestroyContext in ~GlfwHost
};

}  // namespace rotlab::app
