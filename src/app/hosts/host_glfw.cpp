#include "app/hosts/host_glfw.h"
#include "app/hosts/heap_tuning.h"

#include <GLFW/glfw3.h>
#include <backends/imgui_impl_glfw.h>
#include <imgui.h>

#include <algorithm>
#include <cfloat>

namespace rotlab::app {

namespace {

GlfwHost* hostOf(GLFWwindow* window) {
    return static_cast<GlfwHost*>(glfwGetWindowUserPointer(window));
}

void mouseButtonCallback(GLFWwindow* w, int button, int action, int mods) {
    hostOf(w)->onMouseButton(button, action, mods);
}
void cursorPosCallback(GLFWwindow* w, double x, double y) { hostOf(w)->onCursorPos(x, y); }
void scrollCallback(GLFWwindow* w, double, double y) { hostOf(w)->onScroll(y); }
void keyCallback(GLFWwindow* w, int key, int scancode, int action, int mods) {
    hostOf(w)->onKey(key, scancode, action, mods);
}

}  // namespace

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
    glfwSetWindowUserPointer(window_, this);
    // Ours first: Dear ImGui's backend installs its own and chains to these.
    glfwSetMouseButtonCallback(window_, mouseButtonCallback);
    glfwSetCursorPosCallback(window_, cursorPosCallback);
    glfwSetScrollCallback(window_, scrollCallback);

    IMGUI_CHECKVERSION();
    ImGui::CreateContext();
    ImGui::GetIO().IniFilename = nullptr;  // until setIniFile
    imguiGlfwInitialized_ = ImGui_ImplGlfw_InitForOpenGL(window_, true);
    // Keys after: ours replaces the backend's and forwards to it (see GlfwInputQueue).
    glfwSetKeyCallback(window_, keyCallback);
    lastTime_ = glfwGetTime();
}

GlfwHost::~GlfwHost() {
    if (imguiGlfwInitialized_) ImGui_ImplGlfw_Shutdown();
    ImGui::DestroyContext();
    glfwDestroyWindow(window_);
    glfwTerminate();
}

void GlfwHost::makeCurrent() { glfwMakeContextCurrent(window_); }

int GlfwHost::framebufferWidth() const {
    int w = 0, h = 0;
    glfwGetFramebufferSize(window_, &w, &h);
    return w;
}

int GlfwHost::framebufferHeight() const {
    int w = 0, h = 0;
    glfwGetFramebufferSize(window_, &w, &h);
    return h;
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

void GlfwHost::pollEvents() {
    // The previous NewFrame has seen these keys down; now let Dear ImGui see them go up.
    input_.releaseDeferredKeys(window_);
    glfwPollEvents();
}

sandbox::FrameInput GlfwHost::beginFrame() {
    ImGui_ImplGlfw_NewFrame();
    // Logical pixels: the window's pixels over GLFW's content scale (a 4K laptop at 200 %
    // gets a 200 % UI), for the frame and for Dear ImGui's pointer alike.
    const double scale = contentScale();
    input_.setPixelsPerLogical(scale);
    ImGuiIO& io = ImGui::GetIO();
    if (io.MousePos.x > -FLT_MAX / 2) {
        io.MousePos = {io.MousePos.x / static_cast<float>(scale), io.MousePos.y / static_cast<float>(scale)};
    }
    sandbox::FrameInput input;
    const double now = glfwGetTime();
    // A stall (a breakpoint, a dragged window) must not jump α: at most 0.1 s per frame.
    input.dtSeconds = std::clamp(now - lastTime_, 0.0, 0.1);
    lastTime_ = now;
    input.windowSize = windowSize() / scale;
    glfwGetFramebufferSize(window_, &input.framebufferWidth, &input.framebufferHeight);
    input_.takeInto(input);
    return input;
}

void GlfwHost::swapBuffers() { glfwSwapBuffers(window_); }
bool GlfwHost::shouldClose() const { return glfwWindowShouldClose(window_) == GLFW_TRUE; }
void GlfwHost::requestClose() { glfwSetWindowShouldClose(window_, GLFW_TRUE); }
void GlfwHost::setSwapInterval(int interval) { glfwSwapInterval(interval); }

void GlfwHost::onMouseButton(int button, int action, int mods) {
    input_.mouseButton(window_, button, action, mods);
}

void GlfwHost::onCursorPos(double x, double y) { input_.cursorPos(x, y); }

void GlfwHost::onScroll(double yOffset) { input_.scroll(yOffset); }

void GlfwHost::onKey(int key, int scancode, int action, int mods) {
    if (action == GLFW_PRESS) {
        const bool ctrl = (mods & GLFW_MOD_CONTROL) != 0;
        if (key == GLFW_KEY_Q && ctrl) requestClose();
        if (key == GLFW_KEY_ESCAPE && !ImGui::GetIO().WantTextInput) requestClose();
    } else if (action == GLFW_RELEASE) {
        // Every release waits one NewFrame: a chord (Ctrl+C) typed within one frame, or
        // split over two, is still seen whole.
        input_.deferKeyRelease(key, scancode, mods);
        return;
    }
    ImGui_ImplGlfw_KeyCallback(window_, key, scancode, action, mods);
}

}  // namespace rotlab::app
