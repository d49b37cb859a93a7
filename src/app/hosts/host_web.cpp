#include "app/hosts/host_web.h"

#include <GLFW/glfw3.h>
#include <emscripten.h>
#include <emscripten/html5.h>
#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <stdexcept>
#include <string>

namespace rotlab::app {

namespace {

// Emscripten's GLFW has no resize call that leaves fullscreen alone (glfwSetWindowSize
// requests fullscreen when the size equals the screen's): size the canvas through the same
// Browser.setCanvasSize GLFW listens to.
// clang-format off
EM_JS(void, rotlab_set_canvas_size, (int width, int height), {
    Browser.setCanvasSize(width, height);
});
EM_JS(char*, rotlab_location_hash, (), {
    return allocateUTF8(window.location.hash);
});
// An empty hash: the address without its fragment.
EM_JS(void, rotlab_replace_hash, (const char* hash), {
    var fragment = UTF8ToString(hash);
    history.replaceState(null, "", fragment === "" ? location.pathname + location.search : fragment);
});
EM_JS(char*, rotlab_location_href, (), {
    return allocateUTF8(window.location.href);
});
// Onto the system clipboard: the async Clipboard API where the page is a secure context
// (https, or 127.0.0.1), else — or when it refuses — a selected textarea and execCommand.
EM_JS(void, rotlab_copy_text, (const char* chars), {
    var text = UTF8ToString(chars);
    var fallback = function() {
        var area = document.createElement("textarea");
        area.value = text;
        document.body.appendChild(area);
        area.select();
        document.execCommand("copy");
        document.body.removeChild(area);
        Module.canvas.focus();
    };
    if (navigator.clipboard && window.isSecureContext) {
        navigator.clipboard.writeText(text).catch(fallback);
    } else {
        fallback();
    }
});
EM_JS(void, rotlab_show_message, (const char* text), {
    var box = document.getElementById("message");
    if (!box) return;
    var line = UTF8ToString(text);
    box.textContent = line;
    box.style.display = line ? "block" : "none";
});
// The clipboard: emscripten's GLFW keeps none. Dear ImGui's copy goes to the system clipboard
// (and a page-side copy); its paste reads the page-side copy, which a browser paste (Ctrl+V:
// the paste event comes right after the key, before the next frame) fills from the system's.
EM_JS(void, rotlab_install_clipboard, (), {
    Module.clipboardText = "";
    document.addEventListener("paste", function(event) {
        var text = event.clipboardData ? event.clipboardData.getData("text") : "";
        if (text) Module.clipboardText = text;
    });
});
EM_JS(void, rotlab_set_page_clipboard, (const char* text), {
    Module.clipboardText = UTF8ToString(text);
});
EM_JS(char*, rotlab_get_clipboard, (), {
    return allocateUTF8(Module.clipboardText || "");
});
// A mouse event of the left button at CSS pixel (x, y) of the canvas, through emscripten's
// GLFW handlers (kind 0 move, 1 press, 2 release): its cursor, its button state and the
// callbacks see it as they see the mouse's. (A move far outside the canvas: nothing hovered.)
EM_JS(void, rotlab_synthesize_mouse, (int kind, double x, double y), {
    var canvas = Module.canvas;
    var rect = canvas.getBoundingClientRect();
    var event = {
        type: kind == 0 ? "mousemove" : kind == 1 ? "mousedown" : "mouseup",
        target: canvas, button: 0,
        pageX: x + rect.left + (window.scrollX || window.pageXOffset || 0),
        pageY: y + rect.top + (window.scrollY || window.pageYOffset || 0),
    };
    if (kind == 0) GLFW.onMousemove(event);
    else if (kind == 1) GLFW.onMouseButtonDown(event);
    else GLFW.onMouseButtonUp(event);
});
// The page's load-to-first-frame time, for the tests and scripts/bench-web.sh.
EM_JS(void, rotlab_mark_first_frame, (), {
    if (Module.firstFrameMs === undefined) Module.firstFrameMs = performance.now();
});
// clang-format on

std::string gClipboard;  // what rotlab_get_clipboard returned last, alive for Dear ImGui

void setClipboardText(void*, const char* text) {
    rotlab_set_page_clipboard(text);
    rotlab_copy_text(text);
}
const char* getClipboardText(void*) {
    char* text = rotlab_get_clipboard();
    gClipboard = text ? text : "";
    std::free(text);
    return gClipboard.c_str();
}

}  // namespace

WebHost::WebHost() {
    if (glfwInit() != GLFW_TRUE) throw std::runtime_error("GLFW did not initialize");
    glfwWindowHint(GLFW_ALPHA_BITS, 0);  // an opaque canvas, as a window's framebuffer
    glfwWindowHint(GLFW_DEPTH_BITS, 24);
    glfwWindowHint(GLFW_STENCIL_BITS, 8);
    glfwWindowHint(GLFW_SAMPLES, 0);
    double cssWidth = 0.0, cssHeight = 0.0;
    emscripten_get_element_css_size("#canvas", &cssWidth, &cssHeight);
    const double ratio = pixelRatio();
    pixelsPerLogical_ = ratio;
    window_ = glfwCreateWindow(std::max(1, static_cast<int>(std::lround(cssWidth * ratio))),
                               std::max(1, static_cast<int>(std::lround(cssHeight * ratio))),
                               "rotlab", nullptr, nullptr);
    if (window_ == nullptr) {
        glfwTerminate();
        throw std::runtime_error("this browser gave no WebGL 2 context");
    }
    glfwMakeContextCurrent(window_);
    // No quitting: a page is closed by its browser (Esc and Ctrl+Q do nothing here).
    platform_.emplace(window_);
    platform_->setPixelsPerLogical(ratio);
    rotlab_install_clipboard();
    ImGui::GetIO().SetClipboardTextFn = setClipboardText;  // after the backend's own
    ImGui::GetIO().GetClipboardTextFn = getClipboardText;
}

WebHost::~WebHost() {
    platform_.reset();
    glfwDestroyWindow(window_);
    glfwTerminate();
}

double WebHost::pixelRatio() const {
    const double ratio = emscripten_get_device_pixel_ratio();
    return ratio > 0.0 ? ratio : 1.0;
}

Vec2 WebHost::fitCanvas() {
    double cssWidth = 0.0, cssHeight = 0.0;
    emscripten_get_element_css_size("#canvas", &cssWidth, &cssHeight);
    const double ratio = pixelRatio();
    const int width = std::max(1, static_cast<int>(std::lround(cssWidth * ratio)));
    const int height = std::max(1, static_cast<int>(std::lround(cssHeight * ratio)));
    int current[2] = {0, 0};
    glfwGetWindowSize(window_, &current[0], &current[1]);
    if (current[0] != width || current[1] != height) rotlab_set_canvas_size(width, height);
    // The box can be 0 wide (a hidden iframe): then one canvas pixel per CSS pixel.
    const Vec2 css{cssWidth > 0.0 ? cssWidth : width, cssHeight > 0.0 ? cssHeight : height};
    pixelsPerLogical_ = width / css.x;
    return css;
}

sandbox::FrameInput WebHost::beginFrame() {
    // The browser delivered this frame's events before it: only the releases of keys the
    // previous NewFrame saw down go up now (a key pressed and released since waits a frame).
    platform_->releaseDeferredKeys();
    const Vec2 css = fitCanvas();
    // Logical pixels: GLFW's cursor is in canvas pixels (CSS × the ratio); the frame, Dear
    // ImGui and the queue work in CSS pixels, as the window host divides by its content scale.
    return platform_->beginFrame(css, pixelsPerLogical_);
}

void WebHost::pointerAction(const PointerAction& action) {
    switch (action.kind) {
        case PointerAction::Kind::Move:
            rotlab_synthesize_mouse(0, action.position.x, action.position.y);
            break;
        case PointerAction::Kind::Press:
            rotlab_synthesize_mouse(1, action.position.x, action.position.y);
            break;
        case PointerAction::Kind::Release:
            rotlab_synthesize_mouse(2, action.position.x, action.position.y);
            break;
        case PointerAction::Kind::Leave: rotlab_synthesize_mouse(0, -1.0e5, -1.0e5); break;
        case PointerAction::Kind::Scroll: platform_->scroll(action.clicks); break;
        case PointerAction::Kind::NextTab:
        case PointerAction::Kind::PreviousTab: break;
    }
}

std::string pageLocationHash() {
    char* text = rotlab_location_hash();
    std::string hash = text ? text : "";
    std::free(text);
    return hash;
}

void replacePageHash(const std::string& hash) { rotlab_replace_hash(hash.c_str()); }
void copyPageLinkToClipboard() {
    char* href = rotlab_location_href();
    rotlab_copy_text(href ? href : "");
    std::free(href);
}
void showPageMessage(const std::string& message) { rotlab_show_message(message.c_str()); }
void markPageFirstFrame() { rotlab_mark_first_frame(); }

}  // namespace rotlab::app
