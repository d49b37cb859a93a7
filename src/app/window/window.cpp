// rotlab (no subcommand): the window. Set up (options, state, window, GL, frame), the main
// loop (the host's beginFrame → ui::Frame::run → endFrame, app/hosts/host.h), then the outputs
// (--screenshot, --state-out) and clean-up in reverse order.
#include "app/window/window.h"

#include "app/cli/cli_args.h"
#include "app/files/demo.h"
#include "app/hosts/host_glfw.h"
#include "app/cli/limits.h"
#include "app/files/output_files.h"
#include "app/files/state_codec.h"
#include "app/files/state_file.h"
#include "app/window/window_options.h"
#include "render/png.h"
#include "render/readback.h"
#include "ui/panels.h"
#include "ui/frame.h"

#include <csignal>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <optional>
#include <string>

namespace rotlab::app {

namespace {

// SIGINT/SIGTERM end the loop like Esc does, so --state-out is still written. A signal
// handler can only set a flag of this type at namespace scope.
volatile std::sig_atomic_t gStopRequested = 0;
extern "C" void requestStop(int) { gStopRequested = 1; }

constexpr int kDefaultWidth = 1600;
constexpr int kDefaultHeight = 900;
// The state file's font_size range is the window's (+/− and the toolbar clamp to it).
static_assert(kMinStateFontSize == ui::kMinFontSize && kMaxStateFontSize == ui::kMaxFontSize);

// Dear ImGui's window layout lives in $XDG_CONFIG_HOME/rotlab/imgui.ini (or ~/.config/...);
// empty when neither variable is set or the folder cannot be made.
std::string iniFilePath() {
    std::filesystem::path dir;
    if (const char* xdg = std::getenv("XDG_CONFIG_HOME"); xdg && *xdg) {
        dir = xdg;
    } else if (const char* home = std::getenv("HOME"); home && *home) {
        dir = std::filesystem::path(home) / ".config";
    } else {
        return {};
    }
    dir /= "rotlab";
    std::error_code error;
    std::filesystem::create_directories(dir, error);
    if (error) return {};
    return (dir / "imgui.ini").string();
}

}  // namespace

int runWindow(const std::vector<std::string>& args) {
    const WindowOptions options = parseWindowOptions(args);
    // A bad state file or key file is bad input: exit 2 before any window opens.
    sandbox::AppState state = loadRunState(options);

    std::optional<GlfwHost> host;
    try {
        host.emplace(kDefaultWidth, kDefaultHeight, "rotlab", WindowVisibility::Shown);
    } catch (const NoDisplayError& e) {
        std::fprintf(stderr,
                     "rotlab: no display to open the window on (%s); for pictures without a "
                     "display use `rotlab capture -o out.png`\n",
                     e.what());
        return 1;
    }
    if (!render::loadGl(GlfwHost::getProcAddress())) {
        std::fputs("rotlab: the window's OpenGL context is not 3.3 core\n", stderr);
        return 1;
    }
    host->setIniFile(iniFilePath());

    std::signal(SIGINT, requestStop);
    std::signal(SIGTERM, requestStop);
    // All or nothing, as capture's: --screenshot and --state-out are staged and renamed into
    // place together at the end (app/files/output_files.h); a failure replaces neither.
    OutputTransaction outputs;
    {
        ui::Frame frame(stateFileCodec(), demoLibrary());
        int rendered = 0;
        bool lastFrame = false;
        while (!lastFrame) {
            const sandbox::FrameInput input = host->beginFrame();
            // Closing (Esc, Ctrl+Q, the window's close box, SIGINT/SIGTERM) or the N-th frame:
            // this frame is the last, and the one --screenshot reads back before the swap.
            lastFrame = host->shouldClose() || gStopRequested != 0 ||
                        (options.frames && rendered + 1 >= *options.frames);
            frame.run(state, input);
            ++rendered;
            if (lastFrame && options.screenshotPath) {
                const render::RgbaImage image =
                    render::readFramebuffer(input.framebufferWidth, input.framebufferHeight);
                outputs.write(*options.screenshotPath,
                              render::encodePngRgb(image, render::PngCompression::Fast));
            }
            host->endFrame();
        }
    }  // the frame's GL objects go before the context
    state.drag.reset();
    if (options.stateOutPath) outputs.write(*options.stateOutPath, stateFileText(state));
    outputs.commit();
    return 0;
}

}  // namespace rotlab::app
