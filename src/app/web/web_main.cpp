// The web page's entry point (emscripten): set up (the state from the page's address, the
// canvas host, the frame, the touch listeners), then one ui::Frame::run per animation frame,
// and after each frame that left the state settled and changed, the address rewritten to
// carry it (app/files/web_link.h). Touches become mouse actions (app/web/touch_gestures.h) applied at
// the start of the frame they are due in.
#include "app/cli/cli_args.h"
#include "app/files/demo.h"
#include "app/hosts/host_web.h"
#include "app/files/keys_csv.h"
#include "app/files/state_codec.h"
#include "app/web/touch_gestures.h"
#include "app/files/web_link.h"
#include "ui/frame.h"
#include "sandbox/layout.h"
#include "sandbox/pane_view.h"

#include <emscripten.h>
#include <imgui.h>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <exception>
#include <string>
#include <vector>

namespace rotlab::app {
namespace {

// How often a settled state is compared with the address: the address follows a change
// within this plus one frame, inside half a second.
constexpr double kLinkCheckSeconds = 0.25;

struct WebApp {
    WebHost host;
    sandbox::AppState state;
    ui::Frame frame;
    std::string pageHash;   // what location.hash holds
    bool linkTooLong = false;  // the state is past kMaxLinkBytes: the address holds none
    double sinceLinkCheck = kLinkCheckSeconds;  // the first settled frame writes the address
    sandbox::FrameInput lastInput;
    TouchGestures touches;

    WebApp(sandbox::AppState initial, sandbox::StateCodec codec, sandbox::DemoLibrary demos)
        : state(std::move(initial)), frame(std::move(codec), std::move(demos)) {}
};

WebApp* gApp = nullptr;

// Settled: no drag, no slider or text field held; then the state is what the user chose.
bool settled(const sandbox::AppState& state) { return !state.drag && !ImGui::IsAnyItemActive(); }

// The address follows the state; a state too large for an address (a recording's thousands of
// keys) leaves it empty, saying so once.
void updatePageHash(WebApp& app) {
    const std::optional<std::string> link = stateLinkHashWithin(app.state);
    const std::string hash = link ? *link : std::string();
    if (!link && !app.linkTooLong) {
        showPageMessage("the address keeps no state: " + std::to_string(app.state.keys.size()) +
                        " keys make a link longer than " + std::to_string(kMaxLinkBytes >> 20) +
                        " MiB (Ctrl+C copies the state)");
    }
    app.linkTooLong = !link;
    if (hash == app.pageHash) return;
    app.pageHash = hash;
    replacePageHash(hash);
}

// The canvas takes its touches: listeners on the window, ahead of emscripten's GLFW (which
// would read a touch as a left press at the last mouse position), stop them and cancel the
// browser's default (scrolling, zooming, and the mouse events it emulates after a tap), and
// hand each changed finger to rotlab_touch in CSS pixels of the canvas (kind 0 start,
// 1 move, 2 end or cancel). The mouse and a pen come as mouse events, through GLFW.
// clang-format off
EM_JS(void, rotlab_install_touch, (), {
    var canvas = Module.canvas;
    var kinds = { touchstart: 0, touchmove: 1, touchend: 2, touchcancel: 2 };
    var listener = function(event) {
        if (event.target !== canvas) return;
        event.preventDefault();
        event.stopPropagation();
        var rect = canvas.getBoundingClientRect();
        for (var i = 0; i < event.changedTouches.length; ++i) {
            var touch = event.changedTouches[i];
            _rotlab_touch(kinds[event.type], touch.identifier, touch.clientX - rect.left,
                          touch.clientY - rect.top);
        }
    };
    for (var type in kinds) {
        window.addEventListener(type, listener, { capture: true, passive: false });
    }
});
// clang-format on

// The page opens key files (the Demos menu's "Open keys…" clicks the hidden file input
// #keys-file; a file dropped on the canvas comes the same way): the file's first limitBytes + 1
// bytes (a larger file is refused as the command line refuses it) are written to emscripten's
// file system in /keys, the working folder, under the file's own name (so the messages name it
// as the command line names a file in its folder), read by rotlab_open_keys and removed.
// clang-format off
EM_JS(void, rotlab_install_key_files, (double limitBytes), {
    FS.mkdir("/keys");
    FS.chdir("/keys");
    var open = function(file) {
        if (!file) return;
        var name = file.name.split("/").join("_") || "keys";
        file.slice(0, limitBytes + 1).arrayBuffer().then(function(buffer) {
            FS.writeFile(name, new Uint8Array(buffer));
            try {
                ccall("rotlab_open_keys", null, ["string"], [name]);
            } finally {
                FS.unlink(name);
            }
        }, function(error) {
            ccall("rotlab_key_file_unreadable", null, ["string", "string"], [name, String(error)]);
        });
    };
    var input = document.getElementById("keys-file");
    if (input) {
        input.addEventListener("change", function() {
            var file = input.files[0];
            input.value = "";  // the same file chosen again is a change again
            open(file);
        });
    }
    var hasFiles = function(event) {
        return event.dataTransfer && Array.prototype.indexOf.call(event.dataTransfer.types, "Files") >= 0;
    };
    Module.canvas.addEventListener("dragover", function(event) {
        if (!hasFiles(event)) return;
        event.preventDefault();
        event.dataTransfer.dropEffect = "copy";
    });
    Module.canvas.addEventListener("drop", function(event) {
        if (!hasFiles(event)) return;
        event.preventDefault();
        open(event.dataTransfer.files[0]);
    });
});
EM_JS(void, rotlab_choose_key_file, (), {
    var input = document.getElementById("keys-file");
    if (input) input.click();
});
// clang-format on

void runFrame(void*) {
    WebApp& app = *gApp;
    try {
        // Touches due now, before the host's NewFrame sees the pointer.
        for (const PointerAction& action : app.touches.frameBegins()) {
            if (action.kind == PointerAction::Kind::NextTab) {
                stepPaneTab(app.state, +1);
            } else if (action.kind == PointerAction::Kind::PreviousTab) {
                stepPaneTab(app.state, -1);
            } else {
                app.host.pointerAction(action);
            }
        }
        app.lastInput = app.host.beginFrame();
        app.frame.run(app.state, app.lastInput);
        app.host.endFrame();
        markPageFirstFrame();
        app.sinceLinkCheck += app.lastInput.dtSeconds;
        if (app.sinceLinkCheck >= kLinkCheckSeconds && settled(app.state)) {
            app.sinceLinkCheck = 0.0;
            updatePageHash(app);
        }
    } catch (const std::exception& e) {
        emscripten_cancel_main_loop();
        showPageMessage(std::string("rotlab stopped: ") + e.what());
        std::fprintf(stderr, "rotlab: %s\n", e.what());
    }
}

// `#demo=NAME`: a built-in demo only (the page has no files to open).
sandbox::AppState builtInDemo(const std::string& name) {
    for (const DemoInfo& d : listDemos())
        if (d.name == name) return loadDemo(name).state;
    throw UsageError("unknown demo " + quotedForMessage(name) + ", the toolbar's Demos menu lists them");
}

int runPage() {
    const std::string hash = pageLocationHash();
    LinkedState linked = stateFromLinkHash(hash, sandbox::AppState{}, builtInDemo);
    if (!linked.message.empty()) {
        showPageMessage(linked.message);
        std::fprintf(stderr, "rotlab: %s\n", linked.message.c_str());  // console.warn
    }
    sandbox::StateCodec codec = stateFileCodec();
    codec.copyLink = [](const sandbox::AppState& state) {
        gApp->pageHash = stateLinkHash(state);
        replacePageHash(gApp->pageHash);
        copyPageLinkToClipboard();
    };
    try {
        sandbox::DemoLibrary demos = demoLibrary();
        demos.openKeys = [] { rotlab_choose_key_file(); };
        gApp = new WebApp(std::move(linked.state), std::move(codec), std::move(demos));  // lives as the page does
    } catch (const std::exception& e) {
        showPageMessage(std::string("rotlab cannot start: ") + e.what());
        std::fprintf(stderr, "rotlab: %s\n", e.what());
        return 1;
    }
    // The font is in logical pixels (a fresh start's 18 is 18 CSS pixels at any
    // devicePixelRatio; the frame rasterizes it at the ratio).
    gApp->pageHash = pageLocationHash();
    rotlab_install_touch();
    rotlab_install_key_files(static_cast<double>(kMaxKeyFileBytes));
    emscripten_set_main_loop_arg(runFrame, nullptr, 0, false);
    return 0;
}

}  // namespace
}  // namespace rotlab::app

// For the page's tests (tests/web): the arcball's screen circle in the quaternion pane for
// the current state and canvas, in CSS pixels (the layout's logical pixels), as "cx cy r"
// (empty without a circle, or when the pane is not shown).
extern "C" EMSCRIPTEN_KEEPALIVE const char* rotlab_quat_pane_arcball_circle() {
    using namespace rotlab;
    static std::string text;
    text.clear();
    if (!app::gApp) return text.c_str();
    const sandbox::FrameInput& input = app::gApp->lastInput;
    const sandbox::AppState& state = app::gApp->state;
    const sandbox::Layout layout = sandbox::frameLayout(state, input);
    if (!sandbox::isShown(layout, sandbox::PaneKind::QuatPower)) return text.c_str();
    const auto circle =
        sandbox::arcballCircle(state, layout.panes[sandbox::paneIndex(sandbox::PaneKind::QuatPower)]);
    if (!circle) return text.c_str();
    char buffer[128];
    std::snprintf(buffer, sizeof buffer, "%.17g %.17g %.17g", circle->center.x, circle->center.y,
                  circle->radius);
    text = buffer;
    return text.c_str();
}

// For the page's tests: a rectangle of the layout in CSS pixels, as "x y w h": `which` is
// "tabs" (the narrow layout's pane tabs, 0 tall without), "toolbar", or a pane's 3D view
// "matrix", "euler", "quat" (0 × 0 when not shown); empty for another name.
extern "C" EMSCRIPTEN_KEEPALIVE const char* rotlab_layout_rect(const char* which) {
    using namespace rotlab;
    static std::string text;
    text.clear();
    if (!app::gApp || which == nullptr) return text.c_str();
    const sandbox::Layout layout = sandbox::frameLayout(app::gApp->state, app::gApp->lastInput);
    const std::string name = which;
    const Viewport* rect = name == "tabs"      ? &layout.tabs
                           : name == "toolbar" ? &layout.toolbar
                           : name == "matrix"  ? &layout.panes[sandbox::paneIndex(sandbox::PaneKind::MatrixLerp)]
                           : name == "euler"   ? &layout.panes[sandbox::paneIndex(sandbox::PaneKind::EulerLerp)]
                           : name == "quat"    ? &layout.panes[sandbox::paneIndex(sandbox::PaneKind::QuatPower)]
                                               : nullptr;
    if (rect == nullptr) return text.c_str();
    char buffer[128];
    std::snprintf(buffer, sizeof buffer, "%.17g %.17g %.17g %.17g", rect->x, rect->y, rect->width,
                  rect->height);
    text = buffer;
    return text.c_str();
}

// A key file the page was given (rotlab_install_key_files), in the working folder under `name`:
// read as `rotlab --keys NAME` reads it (the format detected, app/keys_csv.h) into the state
// (the demo's card, if any, closed: it was about other keys). The command
// line's messages: its warnings on the console ("rotlab: warning: …") and in the page's message
// line, or the one-line refusal there (and "rotlab: …" on the console), the state unchanged.
extern "C" EMSCRIPTEN_KEEPALIVE void rotlab_open_keys(const char* name) {
    using namespace rotlab;
    if (!app::gApp || name == nullptr) return;
    sandbox::AppState& state = app::gApp->state;
    try {
        const std::vector<std::string> warnings = app::loadKeysIntoState(name, app::KeysCsvOptions{}, state);
        state.card.reset();
        state.demo.clear();
        state.statusMessage = "opened " + std::to_string(state.keys.size()) + " keys from " + app::quotedForMessage(name);
        std::string shown;
        for (const std::string& warning : warnings) shown += (shown.empty() ? "warning: " : "; warning: ") + warning;
        app::showPageMessage(shown);
    } catch (const std::exception& e) {
        app::showPageMessage(e.what());
        std::fprintf(stderr, "rotlab: %s\n", e.what());
    }
}

// The browser could not read the file given (rotlab_install_key_files): one line, as the
// command line's "cannot read key file 'x': …".
extern "C" EMSCRIPTEN_KEEPALIVE void rotlab_key_file_unreadable(const char* name, const char* reason) {
    using namespace rotlab;
    const std::string message = "cannot read key file " + app::quotedForMessage(name ? name : "") + ": " +
                                (reason ? reason : "");
    app::showPageMessage(message);
    std::fprintf(stderr, "rotlab: %s\n", message.c_str());
}

// A finger of the canvas (rotlab_install_touch): kind 0 touched down, 1 moved, 2 lifted or
// cancelled, at CSS pixel (x, y); a touch that starts on the layout's tab strip may swipe.
extern "C" EMSCRIPTEN_KEEPALIVE void rotlab_touch(int kind, double id, double x, double y) {
    using namespace rotlab;
    if (!app::gApp) return;
    app::WebApp& app = *app::gApp;
    const auto finger = static_cast<std::int64_t>(id);
    const Vec2 position{x, y};
    if (kind == 0) {
        app.touches.touchStart(finger, position, sandbox::frameLayout(app.state, app.lastInput).tabs);
    } else if (kind == 1) {
        app.touches.touchMove(finger, position);
    } else {
        app.touches.touchEnd(finger, position);
    }
}

int main() { return rotlab::app::runPage(); }
