// ui_frame_bench: the full rotlab UI (three panes, trails, plots, numbers, inspector, the
// arcball overlay mid-drag, α playing) rendered in a 1600x900 GLFW window — run it under
// `xvfb-run -a -s "-screen 0 1600x900x24"` for Mesa's llvmpipe — and, in the same run and
// context, the bare Dear ImGui demo window (ImGui::ShowDemoWindow) for comparison. Each frame
// is timed twice (vsync off): rendered (from input to glFinish) and presented (to after
// glfwSwapBuffers, which under Xvfb copies the 1600x900 frame to the X server); prints medians
// and their ratio. The two cases take turns, ten counted frames at a time (takeTurns).
//   ui_frame_bench [FRAMES] [s3|no-rings|keys5|keys5000|keys100000]   (default 200 measured frames per case,
//   after 20 warm-up frames; "s3": the S³ view in the quaternion pane's place, the drag turning
//   it; "keys5": five keys, the timeline shown; "keys5000", "keys100000": a recording's timed keys)
// BENCH_ONLY=full or BENCH_ONLY=demo runs one case only (scripts/bench-frame-instructions.sh
// counts a case's instructions per frame under callgrind: a figure a busy machine can't blur).
// Under callgrind --collect-atstart=no only the counted frames' rendering (input to glFinish)
// is collected: the total over FRAMES is the count of FRAMES frames, without start-up, JIT
// compilation, warm-up or swaps.
#include "app/hosts/host_glfw.h"
#include "render/gl.h"
#include "ui/frame.h"
#include "sandbox/layout.h"
#include "sandbox/pane_view.h"

#include <backends/imgui_impl_opengl3.h>
#include <imgui.h>
#if __has_include(<valgrind/callgrind.h>)
#include <valgrind/callgrind.h>  // its macros do nothing outside valgrind
#else
#define CALLGRIND_TOGGLE_COLLECT ((void)0)
#endif

#include <algorithm>
#include <chrono>
#include <ctime>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <functional>
#include <numbers>
#include <string_view>
#include <utility>
#include <vector>

namespace {

using Clock = std::chrono::steady_clock;
constexpr int kWarmupFrames = 20;  // each case's, before the first counted turn

struct Figures {
    double renderMedianMs = 0.0;   // input → glFinish
    double renderP90Ms = 0.0;
    double presentMedianMs = 0.0;  // input → after the swap
    double cpuMedianMs = 0.0;      // CPU time of the whole process (llvmpipe's threads too)
};

// CPU time of every thread of the process: on a loaded machine the wall clock also counts
// other processes' turns; this does not.
double processCpuMs() {
    timespec t{};
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
    return 1e3 * static_cast<double>(t.tv_sec) + 1e-6 * static_cast<double>(t.tv_nsec);
}

double median(std::vector<double> ms) {
    std::sort(ms.begin(), ms.end());
    return ms[ms.size() / 2];
}

double p90(std::vector<double> ms) {
    std::sort(ms.begin(), ms.end());
    return ms[ms.size() * 9 / 10];
}

// One case's frames: each timed from input to glFinish (rendered), to after the swap
// (presented), and in CPU time of all threads; frames counted = false are run, not kept.
class FrameTimer {
public:
    FrameTimer(rotlab::app::GlfwHost& host, std::function<void(int)> frame)
        : host_(host), frame_(std::move(frame)) {}

    void run(int count, bool counted) {
        for (int k = 0; k < count; ++k) {
            const Clock::time_point start = Clock::now();
            const double cpuStart = processCpuMs();
            if (counted) CALLGRIND_TOGGLE_COLLECT;
            frame_(next_++);
            glFinish();
            if (counted) CALLGRIND_TOGGLE_COLLECT;
            const Clock::time_point done = Clock::now();
            const double cpuDone = processCpuMs();
            host_.endFrame();
            glFinish();
            const Clock::time_point shown = Clock::now();
            if (!counted) continue;
            rendered_.push_back(std::chrono::duration<double, std::milli>(done - start).count());
            presented_.push_back(std::chrono::duration<double, std::milli>(shown - start).count());
            cpu_.push_back(cpuDone - cpuStart);
        }
    }
    int counted() const { return static_cast<int>(rendered_.size()); }
    Figures figures() const {
        if (rendered_.empty()) return {};
        return {median(rendered_), p90(rendered_), median(presented_), median(cpu_)};
    }

private:
    rotlab::app::GlfwHost& host_;
    std::function<void(int)> frame_;
    int next_ = 0;  // the frame index the case's function sees (its drag goes on across turns)
    std::vector<double> rendered_, presented_, cpu_;
};

// The cases take turns in blocks of kBlockFrames, the first kSettleFrames of each block not
// counted (the frame after a switch redraws windows the other case hid): a shared machine's
// load then falls on both cases alike, and their ratio holds still from run to run where two
// sequential runs of 200 frames each drifted apart by ±10 %.
constexpr int kBlockFrames = 12;
constexpr int kSettleFrames = 2;

void takeTurns(std::vector<FrameTimer*> cases, int frames) {
    for (FrameTimer* c : cases) c->run(kWarmupFrames, false);
    // One case alone (BENCH_ONLY) switches nothing: every frame after the warm-up counts, so
    // FRAMES frames are exactly FRAMES more than none (scripts/bench-frame-instructions.sh).
    const int settle = cases.size() > 1 ? kSettleFrames : 0;
    for (;;) {
        bool more = false;
        for (FrameTimer* c : cases) {
            const int left = frames - c->counted();
            if (left <= 0) continue;
            c->run(settle, false);
            c->run(std::min(left, kBlockFrames - settle), true);
            more = true;
        }
        if (!more) return;
    }
}

}  // namespace

int main(int argc, char** argv) {
    using namespace rotlab;
    const int frames = argc > 1 ? std::max(std::atoi(argv[1]), 1) : 200;
    try {
        app::GlfwHost host(1600, 900, "ui_frame_bench", app::WindowVisibility::Shown);
        if (!render::loadGl(app::GlfwHost::getProcAddress())) {
            std::fputs("ui_frame_bench: no GL 3.3 core context\n", stderr);
            return 1;
        }
        host.setSwapInterval(0);
        std::printf("GL_RENDERER: %s\n", reinterpret_cast<const char*>(glGetString(GL_RENDERER)));
        ui::Frame uiFrame;
        sandbox::AppState state;
        state.playback.playing = true;
        state.showS3 = argc > 2 && std::string_view(argv[2]) == "s3";
        // "no-rings": the Euler pane without its gimbal rings, to see what they cost.
        if (argc > 2 && std::string_view(argv[2]) == "no-rings") state.showGimbalRings = false;
        // "keys5": five keys (the timeline strip under the toolbar, T over [0, 4]), to see what
        // the timeline costs.
        if (argc > 2 && std::string_view(argv[2]) == "keys5") {
            state.keys = {state.keys[0], state.keys[1],
                          Rbt::fromRotation(fromAxisAngle({1.0, 0.0, 0.0}, 2.0)),
                          Rbt::fromRotation(fromAxisAngle({0.0, 0.0, 1.0}, 1.0)), state.keys[0]};
            state.time = 1.5;
        }
        // "keys5000": a recording's 5,000 poses at uneven times (25 to 35 ms apart) on a
        // Catmull-Rom spline, the cube travelling a loop: the timeline as a strip, the plots'
        // ticks and the key dots thinned, the trails and |ω′| over the whole recording.
        const std::string_view recording = argc > 2 ? std::string_view(argv[2]) : std::string_view();
        if (recording == "keys5000" || recording == "keys100000") {
            const int count = recording == "keys5000" ? 5000 : 100000;
            state.keys.clear();
            state.keyTimes.clear();
            double time = 0.0;
            // One loop of a 0.6 radius while turning up to 3 rad about a wandering axis, as a
            // handheld camera's recording might.
            for (int k = 0; k < count; ++k) {
                const double s = 2.0 * std::numbers::pi * k / (count - 1);
                state.keys.push_back(Rbt{{0.6 * std::cos(s), 0.15 * std::sin(3.0 * s), 0.6 * std::sin(s)},
                                         normalize(fromAxisAngle(glm::normalize(Vec3{0.3 * std::sin(s), 1.0, 0.3 * std::cos(2.0 * s)}), 0.48 * s))});
                state.keyTimes.push_back(time);
                time += 0.025 + 0.01 * ((k * 7919) % 11) / 10.0;
            }
            state.scheme = SplineScheme::CatmullRom;
            state.time = 0.4 * state.keyTimes.back();
            // The drag turns the eye around the recording (a key dragged rebuilds its curves:
            // BENCH_KEY_DRAG=1 measures that instead).
            if (!std::getenv("BENCH_KEY_DRAG")) state.target = sandbox::DragTarget::Eye;
        }

        // The full UI, dragging in the quaternion pane the whole time (the overlay drawn).
        const sandbox::Layout layout = sandbox::computeLayout({1600.0, 900.0}, state);
        const auto circle = sandbox::arcballCircle(state, layout.panes[sandbox::paneIndex(sandbox::PaneKind::QuatPower)]);
        const Vec2 centre = circle ? circle->center : Vec2{1000.0, 300.0};
        const double radius = circle ? circle->radius : 100.0;
        int fullVertices = 0, demoVertices = 0;
        const char* only = std::getenv("BENCH_ONLY");
        const bool onlyDemo = only && std::string_view(only) == "demo";
        const bool onlyFull = only && std::string_view(only) == "full";
        FrameTimer full(host, [&](int i) {
            sandbox::FrameInput input = host.beginFrame();
            input.dtSeconds = 1.0 / 60.0;
            sandbox::MouseEvent event;
            event.kind = i == 0 ? sandbox::MouseEvent::Kind::Press : sandbox::MouseEvent::Kind::Move;
            const double phase = 0.05 * i;
            event.position = i == 0 ? centre
                                    : centre + 0.6 * radius * Vec2{std::cos(phase), std::sin(phase)};
            input.mouse.push_back(event);
            uiFrame.run(state, input);
            if (i == kWarmupFrames) fullVertices = ImGui::GetDrawData()->TotalVtxCount;
        });

        // The bare demo window: same context, fonts and backend.
        bool showDemo = true;
        FrameTimer demo(host, [&](int i) {
            const sandbox::FrameInput input = host.beginFrame();
            ImGui_ImplOpenGL3_NewFrame();
            ImGui::NewFrame();
            ImGui::ShowDemoWindow(&showDemo);
            ImGui::Render();
            glViewport(0, 0, input.framebufferWidth, input.framebufferHeight);
            glClearColor(0.1f, 0.1f, 0.1f, 1.0f);
            glClear(GL_COLOR_BUFFER_BIT);
            ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
            if (i == kWarmupFrames) demoVertices = ImGui::GetDrawData()->TotalVtxCount;
        });
        std::vector<FrameTimer*> cases;
        if (!onlyDemo) cases.push_back(&full);
        if (!onlyFull) cases.push_back(&demo);
        takeTurns(cases, frames);
        const Figures fullFigures = full.figures(), demoFigures = demo.figures();

        std::printf("font atlas %dx%d\n", ImGui::GetIO().Fonts->TexWidth, ImGui::GetIO().Fonts->TexHeight);
        std::printf("%d frames each (taking turns, %d at a time), 1600x900   rendered: median (p90)  presented  CPU (all threads)\n",
                    frames, kBlockFrames - kSettleFrames);
        std::printf("%s %8.2f ms (%6.2f)   %8.2f ms  %8.2f ms   %d ImGui vertices\n",
                    state.showS3 ? "full UI, S3 view shown     " : "full rotlab UI             ", fullFigures.renderMedianMs, fullFigures.renderP90Ms, fullFigures.presentMedianMs, fullFigures.cpuMedianMs,
                    fullVertices);
        std::printf("ImGui::ShowDemoWindow only  %8.2f ms (%6.2f)   %8.2f ms  %8.2f ms   %d ImGui vertices\n",
                    demoFigures.renderMedianMs, demoFigures.renderP90Ms, demoFigures.presentMedianMs, demoFigures.cpuMedianMs,
                    demoVertices);
        if (fullFigures.renderMedianMs > 0.0 && demoFigures.renderMedianMs > 0.0) {
            std::printf("full UI / demo window, rendered: %.2fx (budget: 8 ms and 2.5x)\n",
                        fullFigures.renderMedianMs / demoFigures.renderMedianMs);
        }
        return 0;
    } catch (const app::NoDisplayError& e) {
        std::fprintf(stderr, "ui_frame_bench: no display (%s); run it under xvfb-run\n", e.what());
        return 1;
    } catch (const std::exception& e) {
        std::fprintf(stderr, "ui_frame_bench: %s\n", e.what());
        return 1;
    }
}
