// web_frame_bench: ui_frame_bench's two cases in the browser (scripts/bench-web.sh runs it in
// headless Chromium): the full rotlab UI at the canvas's size, mid-drag in the quaternion pane
// with α playing, and in the same run, context, fonts and backend, the bare Dear ImGui demo
// window. Each frame is timed from input to glFinish (WebGL's, which waits for SwiftShader);
// the medians land in Module.benchResult as {"full_ms", "demo_ms", "frames", "width", ...}.
#include "app/host_web.h"
#include "app/state_codec.h"
#include "render/gl.h"
#include "ui/frame.h"
#include "ui/layout.h"
#include "ui/pane_view.h"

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
    ui::AppState state;
    ui::Frame frame{app::stateFileCodec()};
    int index = 0;  // frames run so far, both cases
    std::vector<double> fullMs, demoMs;
    bool showDemo = true;
    int width = 0, height = 0;  // the framebuffer's, in the last frame
};
Bench* gBench = nullptr;

double median(std::vector<double> v) {
    std::sort(v.begin(), v.end());
    return v.empty() ? 0.0 : v[v.size() / 2];
}

void fullFrame(Bench& b, int i) {
    ui::FrameInput input = b.host.beginFrame();
    input.dtSeconds = 1.0 / 60.0;
    const ui::Layout layout = ui::computeLayout(input.windowSize, b.state.fontSize, b.state.inspector);
    const auto circle = ui::arcballCircle(b.state, layout.panes[ui::paneIndex(ui::PaneKind::QuatPower)]);
    const Vec2 centre = circle ? circle->center : Vec2{1000.0, 300.0};
    const double radius = circle ? circle->radius : 100.0;
    ui::MouseEvent event;
    event.kind = i == 0 ? ui::MouseEvent::Kind::Press : ui::MouseEvent::Kind::Move;
    const double phase = 0.05 * i;
    event.position = i == 0 ? centre : centre + 0.6 * radius * Vec2{std::cos(phase), std::sin(phase)};
    input.mouse.push_back(event);
    b.frame.run(b.state, input);
}

void demoFrame(Bench& b) {
    const ui::FrameInput input = b.host.beginFrame();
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
    glFinish();
    const double ms = emscripten_get_now() - start;
    if (i >= kWarmup && i < perCase) b.fullMs.push_back(ms);
    if (i >= perCase + kWarmup) b.demoMs.push_back(ms);
    if (i == 0) app::markPageFirstFrame();
    if (b.index == 2 * perCase) {
        emscripten_cancel_main_loop();
        EM_ASM({ Module.benchResult = {full_ms: $0, demo_ms: $1, frames: $2, width: $3, height: $4}; },
               median(b.fullMs), median(b.demoMs), kFrames, b.width, b.height);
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
