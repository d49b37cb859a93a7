// The web page's entry point (emscripten): set up (the state from the page's address, the
// canvas host, the frame), then one ui::Frame::run per animation frame, and after each frame
// that left the state settled and changed, the address rewritten to carry it (app/web_link.h).
#include "app/cli_args.h"
#include "app/demo.h"
#include "app/host_web.h"
#include "app/state_codec.h"
#include "app/web_link.h"
#include "ui/frame.h"
#include "ui/layout.h"
#include "ui/pane_view.h"

#include <emscripten.h>
#include <imgui.h>

#include <cmath>
#include <cstdio>
#include <exception>
#include <string>

namespace rotlab::app {
namespace {

constexpr float kBaseFontSize = 18.0f;
// How often a settled state is compared with the address: the address follows a change
// within this plus one frame (the issue asks for half a second).
constexpr double kLinkCheckSeconds = 0.25;

struct WebApp {
    WebHost host;
    ui::AppState state;
    ui::Frame frame;
    std::string pageHash;   // what location.hash holds
    double sinceLinkCheck = 0.0;
    ui::FrameInput lastInput;

    WebApp(ui::AppState initial, ui::StateCodec codec)
        : state(std::move(initial)), frame(std::move(codec), demoLibrary()) {}
};

WebApp* gApp = nullptr;

// Settled: no drag, no slider or text field held; then the state is what the user chose.
bool settled(const ui::AppState& state) { return !state.drag && !ImGui::IsAnyItemActive(); }

void updatePageHash(WebApp& app) {
    const std::string hash = stateLinkHash(app.state);
    if (hash == app.pageHash) return;
    app.pageHash = hash;
    replacePageHash(hash);
}

void runFrame(void*) {
    WebApp& app = *gApp;
    try {
        app.lastInput = app.host.beginFrame();
        app.frame.run(app.state, app.lastInput);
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
ui::AppState builtInDemo(const std::string& name) {
    for (const DemoInfo& d : listDemos())
        if (d.name == name) return loadDemo(name).state;
    throw UsageError("unknown demo " + quotedForMessage(name) + ", the toolbar's Demos menu lists them");
}

int runPage() {
    const std::string hash = pageLocationHash();
    LinkedState linked = stateFromLinkHash(hash, ui::AppState{}, builtInDemo);
    // A state link keeps its own font; a fresh start or a demo gets the page's.
    const bool fromLink = linked.message.empty() && hash.starts_with(kStateLinkPrefix);
    if (!linked.message.empty()) {
        showPageMessage(linked.message);
        std::fprintf(stderr, "rotlab: %s\n", linked.message.c_str());  // console.warn
    }
    ui::StateCodec codec = stateFileCodec();
    codec.copyLink = [](const ui::AppState& state) {
        gApp->pageHash = stateLinkHash(state);
        replacePageHash(gApp->pageHash);
        copyPageLinkToClipboard();
    };
    try {
        gApp = new WebApp(std::move(linked.state), std::move(codec));  // lives as the page does
    } catch (const std::exception& e) {
        showPageMessage(std::string("rotlab cannot start: ") + e.what());
        std::fprintf(stderr, "rotlab: %s\n", e.what());
        return 1;
    }
    // HiDPI: a fresh start scales the font with devicePixelRatio; a link keeps its own.
    if (!fromLink) gApp->state.fontSize = std::round(kBaseFontSize * static_cast<float>(gApp->host.pixelRatio()));
    gApp->pageHash = pageLocationHash();
    emscripten_set_main_loop_arg(runFrame, nullptr, 0, false);
    return 0;
}

}  // namespace
}  // namespace rotlab::app

// For the page's tests (tests/web): the arcball's screen circle in the quaternion pane for
// the current state and canvas, in CSS pixels, as "cx cy r" (empty without a circle).
extern "C" EMSCRIPTEN_KEEPALIVE const char* rotlab_quat_pane_arcball_circle() {
    using namespace rotlab;
    static std::string text;
    text.clear();
    if (!app::gApp) return text.c_str();
    const ui::FrameInput& input = app::gApp->lastInput;
    const ui::AppState& state = app::gApp->state;
    const ui::Layout layout = ui::computeLayout(input.windowSize, state);
    const auto circle =
        ui::arcballCircle(state, layout.panes[ui::paneIndex(ui::PaneKind::QuatPower)]);
    if (!circle) return text.c_str();
    const double ratio = app::gApp->host.pixelRatio();
    char buffer[128];
    std::snprintf(buffer, sizeof buffer, "%.17g %.17g %.17g", circle->center.x / ratio,
                  circle->center.y / ratio, circle->radius / ratio);
    text = buffer;
    return text.c_str();
}

int main() { return rotlab::app::runPage(); }
