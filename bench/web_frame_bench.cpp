// web_frame_bench: ui_frame_bench's two cases in the browser (scripts/bench-web.sh runs it in
// headless Chromium): the full rotlab UI at the canvas's size, mid-drag in the quaternion pane
// with α playing, and in the same run, context, fonts and backend, the bare Dear ImGui demo
// window. Each frame is timed from input to glFinish (WebGL's, which waits for SwiftShader);
// the medians land in Module.benchResult as {full_ms, demo_ms, ...}, and beside them the part
// up to the last GL call (full_submit_ms, demo_submit_ms: the CPU's side, WASM and WebGL calls).
#include "app/hosts/host_web.h"
#include "app/files/state_codec.h"
#include "render/gl.h"
#include "ui/frame.h"
#include "sandbox/layout.h"
#include "sandbox/pane_view.h"

#include <backends/imgui_impl_opengl3.h>
#include <emscripten.h>
#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

namespace {

using namespace rotlab;

constexpr int kWarmup = 20;
constexpr int kFrames = 200;

struct Bench {
    app::WebHost host;
    sandbox::AppState state;
    ui::Frame frame{app::stateFileCodec()};
    int index = 0;  // frames run so far, both cases
    std::vector<double> fullMs, demoMs;              // input to glFinish
    std::vector<double> fullSubmitMs, demoSubmitMs;  // input to the last GL call (the CPU's part)
    bool showDemo = true;
    int width = 0, height = 0;  // the framebuffer's, in the last frame
};
Bench* gBench = nullptr;

// clang-format off
EM_JS(void, publishResult, (double fullMs, double demoMs, double fullSubmitMs, double demoSubmitMs,
                            int frames, int width, int height), {
    Module.benchResult = {full_ms: fullMs, demo_ms: demoMs, full_submit_ms: fullSubmitMs,
                          demo_submit_ms: demoSubmitMs, frames: frames, width: width, height: height};
});
// clang-format on

double median(std::vector<double> v) {
    std::sort(v.begin(), v.end());
    return v.empty() ? 0.0 : v[v.size() / 2];
}

void fullFrame(Bench& b, int i) {
    sandbox::FrameInput input = b.host.beginFrame();
    input.dtSeconds = 1.0 / 60.0;
    const sandbox::Layout layout = sandbox::computeLayout(input.windowSize, b.state);
    const auto circle = sandbox::arcballCircle(b.state, layout.panes[sandbox::paneIndex(sandbox::PaneKind::QuatPower)]);
    const Vec2 centre = circle ? circle->center : Vec2{1000.0, 300.0};
    const double radius = circle ? circle->radius : 100.0;
    sandbox::MouseEvent event;
    event.kind = i == 0 ? sandbox::MouseEvent::Kind::Press : sandbox::MouseEvent::Kind::Move;
    const double phase = 0.05 * i;
    event.position = i == 0 ? centre : centre + 0.6 * radius * Vec2{std::cos(phase), std::sin(phase)};
    input.mouse.push_back(event);
    b.frame.run(b.state, input);
}

void demoFrame(Bench& b) {
    const sandbox::FrameInput input = b.host.beginFrame();
    ImGui_ImplOpenGL3_NewFrame();
    ImGui::NewFrame();
    ImGui::ShowDemoWindow(&b.showDemo);
    ImGui::Render();
    b.width = input.framebufferWidth;
    b.height = input.framebufferHeight;
    glViewport(0, 0, input.framebufferWidth, input.framebufferHeight);
    glClearColor(0.1f, 0.1f, 0.1f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
}

void step(void*) {
    Bench& b = *gBench;
    const int perCase = kWarmup + kFrames;
    const int i = b.index++;
    const double start = emscripten_get_now();
    if (i < perCase) {
        fullFrame(b, i);
    } else {
        demoFrame(b);
    }
    const double submittedMs = emscripten_get_now() - start;
    glFinish();
    const double ms = emscripten_get_now() - start;
    if (i >= kWarmup && i < perCase) b.fullMs.push_back(ms), b.fullSubmitMs.push_back(submittedMs);
    if (i >= perCase + kWarmup) b.demoMs.push_back(ms), b.demoSubmitMs.push_back(submittedMs);
    if (i == 0) app::markPageFirstFrame();
    if (b.index == 2 * perCase) {
        emscripten_cancel_main_loop();
        publishResult(median(b.fullMs), median(b.demoMs), median(b.fullSubmitMs),
                      median(b.demoSubmitMs), kFrames, b.width, b.height);
    }
}

}  // namespace

int main() {
    gBench = new Bench();
    gBench->state.playback.playing = true;
    gBench->state.fontSize = 18.0f;
    emscripten_set_main_loop_arg(step, nullptr, 0, false);
    return 0;
}
