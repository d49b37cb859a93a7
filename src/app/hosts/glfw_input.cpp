#include "app/hosts/glfw_input.h"

#include <GLFW/glfw3.h>
#include <backends/imgui_impl_glfw.h>
#include <imgui.h>

#include <algorithm>
#include <cfloat>
#include <utility>

namespace rotlab::app {

void GlfwInputQueue::mouseButton(GLFWwindow* window, int button, int action, int mods) {
    if (button < 0 || button > 2) return;
    double x = 0.0, y = 0.0;
    glfwGetCursorPos(window, &x, &y);
    sandbox::MouseEvent event;
    event.button = button;
    event.position = Vec2{x, y} / pixelsPerLogical_;
    event.shift = (mods & GLFW_MOD_SHIFT) != 0;
    event.ctrl = (mods & GLFW_MOD_CONTROL) != 0;
    if (action == GLFW_PRESS) {
        event.kind = sandbox::MouseEvent::Kind::Press;
    } else if (action == GLFW_RELEASE) {
        event.kind = sandbox::MouseEvent::Kind::Release;
    } else {
        return;
    }
    if (router_.accept(event, ImGui::GetIO().WantCaptureMouse)) mouse_.push_back(event);
}

void GlfwInputQueue::cursorPos(double x, double y) {
    sandbox::MouseEvent event;
    event.kind = sandbox::MouseEvent::Kind::Move;
    event.position = Vec2{x, y} / pixelsPerLogical_;
    if (router_.accept(event, ImGui::GetIO().WantCaptureMouse)) mouse_.push_back(event);
}

void GlfwInputQueue::scroll(double yOffset) {
    if (ImGui::GetIO().WantCaptureMouse) return;
    scroll_ += yOffset;
}

namespace {

bool isModifier(int key) {
    switch (key) {
        case GLFW_KEY_LEFT_CONTROL: case GLFW_KEY_RIGHT_CONTROL:
        case GLFW_KEY_LEFT_SHIFT: case GLFW_KEY_RIGHT_SHIFT:
        case GLFW_KEY_LEFT_ALT: case GLFW_KEY_RIGHT_ALT:
        case GLFW_KEY_LEFT_SUPER: case GLFW_KEY_RIGHT_SUPER: return true;
        default: return false;
    }
}

}  // namespace

void KeyReleaseQueue::defer(Release release) {
    pending_.push_back(release);
    if (isModifier(release.key)) modifierPending_ = true;
}

bool KeyReleaseQueue::holdCharacter(unsigned int codepoint) {
    if (!modifierPending_ && pendingCharacters_.empty() && seenCharacters_.empty()) return false;
    pendingCharacters_.push_back(codepoint);
    return true;
}

void KeyReleaseQueue::frameBegins() {
    seen_.insert(seen_.end(), pending_.begin(), pending_.end());
    pending_.clear();
    seenCharacters_.insert(seenCharacters_.end(), pendingCharacters_.begin(), pendingCharacters_.end());
    pendingCharacters_.clear();
    modifierPending_ = false;
}

std::vector<unsigned int> KeyReleaseQueue::takeSeenCharacters() {
    std::vector<unsigned int> seen;
    seen.swap(seenCharacters_);
    return seen;
}

std::vector<KeyReleaseQueue::Release> KeyReleaseQueue::takeSeen() {
    std::vector<Release> seen;
    seen.swap(seen_);
    return seen;
}

void GlfwInputQueue::deferKeyRelease(int key, int scancode, int mods) {
    releases_.defer({key, scancode, mods});
}

void GlfwInputQueue::releaseDeferredKeys(GLFWwindow* window) {
    for (const KeyReleaseQueue::Release& r : releases_.takeSeen()) {
        ImGui_ImplGlfw_KeyCallback(window, r.key, r.scancode, GLFW_RELEASE, r.mods);
    }
    for (const unsigned int c : releases_.takeSeenCharacters()) ImGui_ImplGlfw_CharCallback(window, c);
}

void GlfwInputQueue::character(GLFWwindow* window, unsigned int codepoint) {
    if (!releases_.holdCharacter(codepoint)) ImGui_ImplGlfw_CharCallback(window, codepoint);
}

void GlfwInputQueue::takeInto(sandbox::FrameInput& input) {
    input.mouse.swap(mouse_);
    mouse_.clear();
    input.scrollY = scroll_;
    scroll_ = 0.0;
    releases_.frameBegins();
}

namespace {

GlfwPlatform* platformOf(GLFWwindow* window) {
    return static_cast<GlfwPlatform*>(glfwGetWindowUserPointer(window));
}

void mouseButtonCallback(GLFWwindow* w, int button, int action, int mods) {
    platformOf(w)->onMouseButton(button, action, mods);
}
void cursorPosCallback(GLFWwindow* w, double x, double y) { platformOf(w)->onCursorPos(x, y); }
void scrollCallback(GLFWwindow* w, double, double y) { platformOf(w)->onScroll(y); }
void keyCallback(GLFWwindow* w, int key, int scancode, int action, int mods) {
    platformOf(w)->onKey(key, scancode, action, mods);
}
void charCallback(GLFWwindow* w, unsigned int codepoint) { platformOf(w)->onCharacter(codepoint); }

}  // namespace

GlfwPlatform::GlfwPlatform(GLFWwindow* window, std::function<void(int key, int mods)> onKeyPress)
    : window_(window), onKeyPress_(std::move(onKeyPress)) {
    glfwSetWindowUserPointer(window_, this);
    // Ours first: Dear ImGui's backend installs its own and chains to these.
    glfwSetMouseButtonCallback(window_, mouseButtonCallback);
    glfwSetCursorPosCallback(window_, cursorPosCallback);
    glfwSetScrollCallback(window_, scrollCallback);
    IMGUI_CHECKVERSION();
    ImGui::CreateContext();
    ImGui::GetIO().IniFilename = nullptr;  // a host that keeps one sets it (GlfwHost::setIniFile)
    backendInitialized_ = ImGui_ImplGlfw_InitForOpenGL(window_, true);
    // Keys after: ours replaces the backend's and forwards to it (see GlfwInputQueue).
    glfwSetKeyCallback(window_, keyCallback);
    glfwSetCharCallback(window_, charCallback);
    lastTime_ = glfwGetTime();
}

GlfwPlatform::~GlfwPlatform() {
    if (backendInitialized_) ImGui_ImplGlfw_Shutdown();
    ImGui::DestroyContext();
}

void GlfwPlatform::releaseDeferredKeys() { input_.releaseDeferredKeys(window_); }

void GlfwPlatform::scroll(double clicks) { input_.scroll(clicks); }

void GlfwPlatform::setPixelsPerLogical(double scale) { input_.setPixelsPerLogical(scale); }

sandbox::FrameInput GlfwPlatform::beginFrame(const Vec2& windowSize, double pixelsPerLogical) {
    ImGui_ImplGlfw_NewFrame();
    input_.setPixelsPerLogical(pixelsPerLogical);
    ImGuiIO& io = ImGui::GetIO();
    if (io.MousePos.x > -FLT_MAX / 2) {
        const auto scale = static_cast<float>(pixelsPerLogical);
        io.MousePos = {io.MousePos.x / scale, io.MousePos.y / scale};
    }
    io.DeltaTime = std::max(io.DeltaTime, 1e-4f);
    sandbox::FrameInput input;
    const double now = glfwGetTime();
    input.dtSeconds = std::clamp(now - lastTime_, 0.0, 0.1);
    lastTime_ = now;
    input.windowSize = windowSize;
    glfwGetFramebufferSize(window_, &input.framebufferWidth, &input.framebufferHeight);
    input_.takeInto(input);
    return input;
}

void GlfwPlatform::makeCurrent() const { glfwMakeContextCurrent(window_); }

int GlfwPlatform::framebufferWidth() const {
    int w = 0, h = 0;
    glfwGetFramebufferSize(window_, &w, &h);
    return w;
}

int GlfwPlatform::framebufferHeight() const {
    int w = 0, h = 0;
    glfwGetFramebufferSize(window_, &w, &h);
    return h;
}

void GlfwPlatform::onMouseButton(int button, int action, int mods) {
    input_.mouseButton(window_, button, action, mods);
}

void GlfwPlatform::onCursorPos(double x, double y) { input_.cursorPos(x, y); }

void GlfwPlatform::onScroll(double yOffset) { input_.scroll(yOffset); }

void GlfwPlatform::onKey(int key, int scancode, int action, int mods) {
    if (action == GLFW_RELEASE) {
        // Every release waits one NewFrame: a chord (Ctrl+C) typed within one frame, or
        // split over two, is still seen whole.
        input_.deferKeyRelease(key, scancode, mods);
        return;
    }
    if (action == GLFW_PRESS && onKeyPress_) onKeyPress_(key, mods);
    ImGui_ImplGlfw_KeyCallback(window_, key, scancode, action, mods);
}

void GlfwPlatform::onCharacter(unsigned int codepoint) { input_.character(window_, codepoint); }

}  // namespace rotlab::app
