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

class GlfwHost final : public GlfwPlatformHost {
public:
    // Opens a width × height window (logical pixels) titled `title`, GL 3.3 core, current,
    // with a Dear ImGui context and its GLFW backend. Throws NoDisplayError when GLFW cannot
    // reach a display, std::runtime_error when the GL 3.3 core context cannot be made.
    GlfwHost(int width, int height, const char* title, WindowVisibility visibility);
    ~GlfwHost() override;
    GlfwHost(const GlfwHost&) = delete;
    GlfwHost& operator=(const GlfwHost&) = delete;

    // The window's events since the last frame (held-back key releases first), then Dear
    // ImGui's platform NewFrame and this frame's FrameInput: logical pixels are the window's
    // over GLFW's content scale, for the frame and Dear ImGui's pointer alike.
    sandbox::FrameInput beginFrame() override;
    // Swaps the window's buffers.
    void endFrame() override;

    // The window's size in logical pixels (the mouse's coordinates).
    Vec2 windowSize() const;
    // The monitor's content scale (HiDPI: 2 on a 2× display), from glfwGetWindowContentScale.
    float contentScale() const;
    // glfwGetProcAddress, for render::loadGl.
    static render::GetProcAddress getProcAddress();
    // Sets where Dear ImGui keeps its window layout (imgui.ini); empty: nowhere (the default).
    // The host keeps the path alive until Dear ImGui's context is destroyed (which saves it).
    void setIniFile(std::string path);

    bool shouldClose() const;
    void requestClose();
    // Vsync on (1) or off (0): the benchmark turns it off.
    void setSwapInterval(int interval);

    GLFWwindow* window() const { return window_; }

private:
    GLFWwindow* window_ = nullptr;
    std::string iniPath_;  // outlives Dear ImGui's context (reset first in ~GlfwHost)
};

}  // namespace rotlab::app
