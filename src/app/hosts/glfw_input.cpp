#include "app/hosts/glfw_input.h"

#include <GLFW/glfw3.h>
#include <backends/imgui_impl_glfw.h>
#include <imgui.h>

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

void KeyReleaseQueue::defer(Release release) { pending_.push_back(release); }

void KeyReleaseQueue::frameBegins() {
    seen_.insert(seen_.end(), pending_.begin(), pending_.end());
    pending_.clear();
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
}

void GlfwInputQueue::takeInto(sandbox::FrameInput& input) {
    input.mouse.swap(mouse_);
    mouse_.clear();
    input.scrollY = scroll_;
    scroll_ = 0.0;
    releases_.frameBegins();
}

}  // namespace rotlab::app
