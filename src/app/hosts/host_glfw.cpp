#include "app/hosts/host_glfw.h"
#include "app/hosts/heap_tuning.h"

#include <GLFW/glfw3.h>
#include <imgui.h>

#include <algorithm>

namespace rotlab::app {

GlfwHost::GlfwHost(int width, int height, const char* title, WindowVisibility visibility) {
    retainFreedHeapMemory();
    if (glfwInit() != GLFW_TRUE) {
        const char* reason = nullptr;
        glfwGetError(&reason);
        throw NoDisplayError(reason ? reason : "glfwInit failed");
    }
    glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
    glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 3);
    glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
    glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
    glfwWindowHint(GLFW_RESIZABLE, GLFW_TRUE);
    glfwWindowHint(GLFW_SCALE_TO_MONITOR, GLFW_TRUE);  // HiDPI: the window grows with the scale
    glfwWindowHint(GLFW_VISIBLE, visibility == WindowVisibility::Shown ? GLFW_TRUE : GLFW_FALSE);
    window_ = glfwCreateWindow(width, height, title, nullptr, nullptr);
    if (window_ == nullptr) {
        const char* reason = nullptr;
        glfwGetError(&reason);
        glfwTerminate();
        throw std::runtime_error(std::string("cannot create a GL 3.3 core window: ") +
                                 (reason ? reason : "unknown reason"));
    }
    glfwMakeContextCurrent(window_);
    glfwSwapInterval(1);
    // Esc (unless a text field has the keyboard) and Ctrl+Q close the window.
    platform_.emplace(window_, [this](int key, int mods) {
        if (key == GLFW_KEY_Q && (mods & GLFW_MOD_CONTROL) != 0) requestClose();
        if (key == GLFW_KEY_ESCAPE && !ImGui::GetIO().WantTextInput) requestClose();
    });
}

GlfwHost::~GlfwHost() {
    platform_.reset();
    glfwDestroyWindow(window_);
    glfwTerminate();
}

Vec2 GlfwHost::windowSize() const {
    int w = 0, h = 0;
    glfwGetWindowSize(window_, &w, &h);
    return {static_cast<double>(w), static_cast<double>(h)};
}

float GlfwHost::contentScale() const {
    float sx = 1.0f, sy = 1.0f;
    glfwGetWindowContentScale(window_, &sx, &sy);
    return std::max(sx, sy);
}

render::GetProcAddress GlfwHost::getProcAddress() {
    // GLFWglproc and render::GlProc are both `void (*)(void)`.
    return reinterpret_cast<render::GetProcAddress>(&glfwGetProcAddress);
}

void GlfwHost::setIniFile(std::string path) {
    iniPath_ = std::move(path);
    ImGui::GetIO().IniFilename = iniPath_.empty() ? nullptr : iniPath_.c_str();
}

sandbox::FrameInput GlfwHost::beginFrame() {
    // The previous NewFrame has seen these keys down; now let Dear ImGui see them go up.
    platform_->releaseDeferredKeys();
    glfwPollEvents();
    // Logical pixels: the window's pixels over GLFW's content scale (a 4K laptop at 200 %
    // gets a 200 % UI).
    const double scale = contentScale();
    return platform_->beginFrame(windowSize() / scale, scale);
}

void GlfwHost::endFrame() { glfwSwapBuffers(window_); }
bool GlfwHost::shouldClose() const { return glfwWindowShouldClose(window_) == GLFW_TRUE; }
void GlfwHost::requestClose() { glfwSetWindowShouldClose(window_, GLFW_TRUE); }
void GlfwHost::setSwapInterval(int interval) { glfwSwapInterval(interval); }

}  // namespace rotlab::app
