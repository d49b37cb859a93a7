// rotlab capture: the window's frames, rendered headless into an OSMesa buffer, to PNG.
//
// [SECTION] Options       — app/capture/capture_options.h parses `rotlab capture ...`; crops
// [SECTION] Session       — OSMesa context + Dear ImGui context + ui::Frame, mouse replay
// [SECTION] Captions      — --caption and the sheet's "α = 0.25" labels, drawn by the frame
// [SECTION] runCapture    — state, replay, single frame / sequence / animation / sheet
#include "app/capture/capture.h"

#include "app/capture/animation/animation_writer.h"
#include "app/capture/capture_options.h"
#include "app/cli/cli_args.h"
#include "app/files/demo.h"
#include "app/hosts/host_osmesa.h"
#include "app/files/input_script.h"
#include "app/cli/limits.h"
#include "app/files/output_files.h"
#include "app/files/temporary_files.h"
#include "app/files/state_codec.h"
#include "app/files/state_file.h"
#include "render/image.h"
#include "render/png.h"
#include "ui/frame.h"
#include "sandbox/keyframes.h"
#include "sandbox/layout.h"

#include <imgui.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <charconv>
#include <cfloat>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <optional>
#include <string>

namespace rotlab::app {
namespace {

// [SECTION] Options ---------------------------------------------------------------------

constexpr int kMaxSheetSide = 32768;  // pixels per side of a contact sheet

// The pane a one-pane crop shows (S3: the quaternion pane, where the S³ view is drawn); none
// for the whole frame.
std::optional<sandbox::PaneKind> croppedPane(PaneCrop pane) {
    switch (pane) {
        case PaneCrop::Matrix: return sandbox::PaneKind::MatrixLerp;
        case PaneCrop::Euler: return sandbox::PaneKind::EulerLerp;
        case PaneCrop::Quat:
        case PaneCrop::S3: return sandbox::PaneKind::QuatPower;
        case PaneCrop::All: break;
    }
    return std::nullopt;
}

// OUT.png → OUT_007.png (at least three digits, more when N − 1 needs them).
std::string sequencePath(const std::string& output, int index, int count) {
    const std::filesystem::path path(output);
    const int digits = std::max(3, static_cast<int>(std::to_string(count - 1).size()));
    std::string number = std::to_string(index);
    number.insert(0, static_cast<std::size_t>(digits) - number.size(), '0');
    std::filesystem::path result = path;
    result.replace_filename(path.stem().string() + "_" + number + path.extension().string());
    return result.string();
}

// Fails before any rendering when OUT's folder is missing or not writable (the atomic write
// would fail the same way later; this saves the render and names the reason at once).
void checkWritable(const std::string& flag, const std::string& path) {
    if (path == "-") return;  // standard output
    const std::filesystem::path target(path);
    if (!target.has_filename()) throw UsageError("capture " + flag + ": '" + path + "' is a folder");
    const std::filesystem::path folder =
        target.parent_path().empty() ? std::filesystem::path(".") : target.parent_path();
    std::error_code error;
    if (!std::filesystem::is_directory(folder, error)) {
        throw UsageError("capture " + flag + ": cannot write '" + path + "': no folder '" +
                         folder.string() + "'");
    }
    if (::access(folder.c_str(), W_OK) != 0) {
        throw UsageError("capture " + flag + ": cannot write '" + path + "': folder '" +
                         folder.string() + "' is not writable");
    }
    if (std::filesystem::is_directory(target, error)) {
        throw UsageError("capture " + flag + ": '" + path + "' is a folder");
    }
}

// [SECTION] Session ---------------------------------------------------------------------

// Frames drawn before the picture. Dear ImGui needs four to settle a window: the first
// sizes it (hidden), the second shows it and finds its content overflowing, the third adds
// the scrollbar and lays the narrower content out again, and where that scrollbar is the
// horizontal one of a panel whose lines still overflow, the fourth adds the vertical one
// (ui::beginPanel); the fifth is steady (tested: CaptureCli.SettledFramesAreSteady).
constexpr int kSettleFrames = 4;

// Dear ImGui's context for the life of the session (before ui::Frame, after it).
class ImGuiSession {
public:
    explicit ImGuiSession(Size size) {
        IMGUI_CHECKVERSION();
        ImGui::CreateContext();
        ImGuiIO& io = ImGui::GetIO();
        io.IniFilename = nullptr;  // no imgui.ini: the same inputs give the same pixels
        io.LogFilename = nullptr;
        io.DisplaySize = {static_cast<float>(size.width), static_cast<float>(size.height)};
        io.DisplayFramebufferScale = {1.0f, 1.0f};
        io.DeltaTime = static_cast<float>(kHeadlessFrameSeconds);
        io.MousePos = {-FLT_MAX, -FLT_MAX};  // no mouse until the script moves it
        io.BackendPlatformName = "rotlab_capture";
    }
    ~ImGuiSession() { ImGui::DestroyContext(); }
    ImGuiSession(const ImGuiSession&) = delete;
    ImGuiSession& operator=(const ImGuiSession&) = delete;
};

// The headless host of ui::Frame: the same frame function as the window, its input the
// --input script's events queued frame by frame in the OSMesa host (app/hosts/host_osmesa.h),
// which feeds them the way the GLFW host feeds the window's.
class CaptureSession {
public:
    // The host's buffer is the frames' device pixels, `scale` of them per logical pixel (the
    // frame's coordinates, and the --input script's).
    CaptureSession(OsMesaHost& host, double scale)
        : host_(host), imgui_((host.makeCurrent(), Size{host.framebufferWidth(), host.framebufferHeight()})),
          frame_(stateFileCodec(), demoLibrary()) {
        host_.setPixelRatio(scale);
    }

    // One frame with this frame's scripted events (possibly none).
    void runFrame(sandbox::AppState& state, const std::vector<sandbox::MouseEvent>& events) {
        host_.queueMouse(events);
        sandbox::FrameInput input = host_.beginFrame();
        input.captions = captions_;
        input.drawCard = drawCard_;
        frame_.run(state, input);
        host_.endFrame();
    }

    // The text drawn over every following frame (ui/caption.h).
    void setCaptions(std::vector<sandbox::Caption> captions) { captions_ = std::move(captions); }
    void setDrawCard(bool draw) { drawCard_ = draw; }

    // The last frame's pixels, in the host's buffer (valid until the next frame).
    render::RgbaView pixels() const { return host_.finishedPixels(); }
    // ui::Frame::layoutSettled of the last frame.
    bool layoutSettled() const { return frame_.layoutSettled(); }

private:
    OsMesaHost& host_;
    ImGuiSession imgui_;
    ui::Frame frame_;  // after imgui_: the OpenGL3 backend needs the Dear ImGui context
    std::vector<sandbox::Caption> captions_;
    bool drawCard_ = true;
};


// The part of the frame `pane` names, in image pixels (top-left origin): the pane's 3D view
// and its numbers under it; everything for PaneCrop::All.
render::ImageRect cropRect(PaneCrop pane, Size size, double scale, const sandbox::Layout& layout) {
    if (pane == PaneCrop::All) return {0, 0, size.width, size.height};
    const sandbox::PaneKind kind = *croppedPane(pane);
    const Viewport& view = layout.panes[sandbox::paneIndex(kind)];
    const Viewport& numbers = layout.numbers[sandbox::paneIndex(kind)];
    // The view and its numbers (under it, or beside it in a landscape one-pane layout).
    const int x0 = static_cast<int>(std::lround(std::min(view.x, numbers.x) * scale));
    const int x1 = static_cast<int>(std::lround(std::max(view.x + view.width, numbers.x + numbers.width) * scale));
    const int y0 = static_cast<int>(std::lround(std::min(view.y, numbers.y) * scale));
    const int y1 = static_cast<int>(std::lround(std::max(view.y + view.height, numbers.y + numbers.height) * scale));
    const int left = std::clamp(x0, 0, size.width - 1);
    const int top = std::clamp(y0, 0, size.height - 1);
    return {left, top, std::clamp(x1, left + 1, size.width) - left,
            std::clamp(y1, top + 1, size.height) - top};
}

// [SECTION] Captions --------------------------------------------------------------------

// "α = 0.25" (up to three decimals, trailing zeros dropped), or `name` in place of "α = ".
std::string alphaLabel(double alpha, const std::string& name = "") {
    char digits[32];
    std::snprintf(digits, sizeof digits, "%.3f", alpha);
    std::string number = digits;
    while (number.size() > 1 && number.back() == '0') number.pop_back();
    if (number.back() == '.') number.pop_back();
    return (name.empty() ? std::string("\u03b1 = ") : name) + number;
}

// The frame's caption margin: 0.3 of the title font (round(1.25 · font size), ui/frame.cpp).
double captionMargin(float fontSize) { return std::round(0.3 * std::round(1.25 * fontSize)); }

// A sheet cell's α label: its box's top-right corner a margin in from the crop's right edge
// (the last pane's, uncropped), just under the pane's title line (ui draws the title 0.3 font
// sizes from the pane's top, 1.25 font sizes tall).
sandbox::Caption alphaCaption(double alpha, PaneCrop pane, const sandbox::Layout& layout, float fontSize,
                         const render::ImageRect& crop, double scale, const std::string& name = "") {
    const Viewport& lastPane = layout.panes[sandbox::kPaneCount - 1];
    const double rightEdge = pane == PaneCrop::All ? std::round(lastPane.x + lastPane.width)
                                                   : std::round((crop.x + crop.width) / scale);
    return {alphaLabel(alpha, name),
            {rightEdge - captionMargin(fontSize), std::round(lastPane.y + 1.8 * fontSize)},
            sandbox::Caption::Corner::TopRight};
}

// --caption: its box's bottom-left corner a margin in from the bottom-left of the (first)
// 3D view the crop shows.
sandbox::Caption userCaption(const std::string& text, PaneCrop pane, const sandbox::Layout& layout,
                        float fontSize) {
    const sandbox::PaneKind kind = croppedPane(pane).value_or(sandbox::PaneKind::MatrixLerp);
    const Viewport& view = layout.panes[sandbox::paneIndex(kind)];
    const double margin = captionMargin(fontSize);
    return {text, {std::round(view.x) + margin, std::round(view.y + view.height) - margin},
            sandbox::Caption::Corner::BottomLeft};
}

// [SECTION] runCapture ------------------------------------------------------------------

// α for picture i of n, evenly from 0 to 1 (a single picture: 0).
double sequenceAlpha(int i, int n) { return n > 1 ? static_cast<double>(i) / (n - 1) : 0.0; }

// The α of each frame of --frames N: i/(N−1) for i = 0 .. N−1, then with --ping-pong back
// down for i = N−2 .. 1 (the ends once each, so a looped animation does not stall on them).
std::vector<double> frameAlphas(int n, bool pingPong) {
    std::vector<double> alphas;
    for (int i = 0; i < n; ++i) alphas.push_back(sequenceAlpha(i, n));
    if (pingPong) {
        for (int i = n - 2; i >= 1; --i) alphas.push_back(sequenceAlpha(i, n));
    }
    return alphas;
}

// Stages `pixels` as the PNG `path` in `outputs`.
void writePng(OutputTransaction& outputs, const std::string& path, const render::RgbaView& pixels) {
    outputs.write(path, render::encodePngRgb(pixels, render::PngCompression::Fast));
}

// The event lists of the frames that have events, in frame order (the script's frames never
// decrease). A frame with no event is not replayed: nothing in it could change the state,
// so the cost follows the events, not the largest frame number.
std::vector<std::vector<sandbox::MouseEvent>> eventsByFrame(
    const std::vector<ScriptedMouseEvent>& script) {
    std::vector<std::vector<sandbox::MouseEvent>> frames;
    for (std::size_t i = 0; i < script.size(); ++i) {
        if (i == 0 || script[i].frame != script[i - 1].frame) frames.emplace_back();
        frames.back().push_back(script[i].event);
    }
    return frames;
}

// --alpha (two keys) and --time (any number of keys), checked against the state's keys.
void applyTimeOptions(const CaptureOptions& options, sandbox::AppState& state) {
    const std::size_t n = state.keys.size();
    const double end = sandbox::endTime(state);
    if (options.alpha && n > 2) {
        throw UsageError("capture --alpha: the state has " + std::to_string(n) +
                         " keys; --alpha is for two keys (use --time T in [0, " + std::to_string(n - 1) + "])");
    }
    if (options.alpha) state.time = *options.alpha;
    if (options.time) {
        if (!(*options.time >= 0.0 && *options.time <= end)) {
            char got[32];
            std::snprintf(got, sizeof got, "%.17g", *options.time);
            if (sandbox::hasKeyTimes(state)) {
                char last[32];
                std::snprintf(last, sizeof last, "%.17g", end);
                throw UsageError(std::string("capture --time: expected seconds in [0, ") + last +
                                 "] (the keys' times, from the first), got " + got);
            }
            throw UsageError("capture --time: expected a number in [0, " + std::to_string(n - 1) +
                             "] (" + std::to_string(n) + " keys), got " + got);
        }
        state.time = *options.time;
    }
}

}  // namespace

int runCapture(const std::vector<std::string>& args) {
    const CaptureOptions options = parseCaptureOptions(args);
    if (options.help) {
        std::fputs(kCaptureUsage, stdout);
        return 0;
    }

    // Every input is read and checked before the (slow) context is made.
    sandbox::AppState state = loadRunState(options);
    if (options.scheme) state.scheme = *options.scheme;
    applyTimeOptions(options, state);
    if (options.from) state.keys.front().r = *options.from;
    if (options.to) state.keys.back().r = *options.to;
    if (options.fontSize) state.fontSize = *options.fontSize;
    if (options.euler) state.euler = *options.euler;
    if (options.noRings) state.showGimbalRings = false;
    const bool sweepTurns = options.turns == kTurnsSweep;
    if (options.turns) {
        state.turns.shown = true;
        state.turns.step = sweepTurns ? 3.0 : *options.turns;
    }
    if (options.pane == PaneCrop::S3) state.showS3 = true;
    // A one-pane crop of a narrow layout (a phone's size) shows that pane.
    if (const auto kind = croppedPane(options.pane)) state.shownPane = *kind;
    if (options.noInspector) state.inspector = sandbox::InspectorVisibility::Hidden;
    state.playback.playing = false;  // a picture is of one α: playback never runs here
    const std::vector<ScriptedMouseEvent> script =
        options.inputFile ? loadInputScript(*options.inputFile) : std::vector<ScriptedMouseEvent>{};
    checkWritable("-o", options.output);
    if (options.stateOutPath) checkWritable("--state-out", *options.stateOutPath);
    if (options.format == OutputFormat::Mp4 && !ffmpegOnPath()) {
        throw UsageError("capture -o " + quotedForMessage(options.output) +
                         ": MP4 needs ffmpeg, which is not on PATH (Debian: apt install ffmpeg)");
    }

    std::optional<OsMesaHost> host;
    try {
        host.emplace(1, 1);
    } catch (const OsMesaUnavailable& e) {
        throw UsageError(std::string("capture: ") + e.what());
    }
    if (options.size.width > host->maxWidth() || options.size.height > host->maxHeight()) {
        throw UsageError("capture --size: " + std::to_string(options.size.width) + "x" +
                         std::to_string(options.size.height) + " exceeds this OpenGL's " +
                         "GL_MAX_VIEWPORT_DIMS " + std::to_string(host->maxWidth()) + "x" +
                         std::to_string(host->maxHeight()));
    }
    // The frames' layout: the very rectangles ui::Frame draws into, for the crops and the
    // captions placed over them.
    const sandbox::Layout layout = sandbox::frameLayout(
        state, OsMesaHost::frameInputAt(options.size.width, options.size.height, options.scale));
    const render::ImageRect crop = cropRect(options.pane, options.size, options.scale, layout);
    if (options.sheet &&
        (static_cast<long long>(crop.width) * options.sheet->width > kMaxSheetSide ||
         static_cast<long long>(crop.height) * options.sheet->height > kMaxSheetSide)) {
        throw UsageError("capture --sheet: the sheet would exceed " +
                         std::to_string(kMaxSheetSide) + " pixels a side; use a smaller --size");
    }
    AnimationSettings animation;
    animation.width = crop.width;
    animation.height = crop.height;
    animation.fps = options.fps.value_or(30.0);
    animation.loop = options.loop.value_or(0);
    if (options.frames && options.format != OutputFormat::Png) {
        checkAnimationFits(options.format, animation,
                           static_cast<long long>(frameAlphas(*options.frames, options.pingPong).size()));
    }
    host->resize(options.size.width, options.size.height);

    // All or nothing: every file below is staged in `outputs` and renamed into place only at
    // the end; a SIGINT/SIGTERM/SIGHUP removes what is staged or being written
    // (app/files/output_files.h, app/files/temporary_files.h).
    removeTemporariesOnSignals();
    OutputTransaction outputs;
    CaptureSession session(*host, options.scale);
    std::vector<sandbox::Caption> captions;
    if (options.caption) {
        captions.push_back(userCaption(*options.caption, options.pane, layout, state.fontSize));
    }
    session.setCaptions(captions);
    session.setDrawCard(options.pane == PaneCrop::All);  // a one-pane crop leaves the card out
    // The replay: each frame with events gets them; then the frames settle. Each replayed
    // frame waits for llvmpipe (finishedPixels), so its queued work cannot pile up: memory
    // stays that of one frame however long the script.
    for (const std::vector<sandbox::MouseEvent>& events : eventsByFrame(script)) {
        session.runFrame(state, events);
        (void)session.pixels();
    }
    for (int i = 0; i < kSettleFrames; ++i) session.runFrame(state, {});
    sandbox::AppState saved = state;  // written last, after the pictures (see below)
    saved.drag.reset();

    auto pictureAt = [&](double alpha) {
        if (sweepTurns) state.turns.step = 3.0 * alpha;  // the sweep runs the turns, not α
        else state.time = sandbox::endTime(state) * alpha;  // the whole timeline: T = α (N−1)
        session.runFrame(state, {});
        // A new α that changes a panel's content (a line grows, a scrollbar comes) takes Dear
        // ImGui another frame to lay out steadily; the picture is the steady one.
        for (int extra = 0; extra < kSettleFrames && !session.layoutSettled(); ++extra) {
            session.runFrame(state, {});
        }
        return render::crop(session.pixels(), crop);
    };
    if (options.frames && options.format == OutputFormat::Png) {
        const std::vector<double> alphas = frameAlphas(*options.frames, options.pingPong);
        const int count = static_cast<int>(alphas.size());
        for (int i = 0; i < count; ++i) {
            writePng(outputs, sequencePath(options.output, i, count), pictureAt(alphas[i]));
        }
    } else if (options.frames) {
        const std::unique_ptr<AnimationWriter> writer =
            makeAnimationWriter(options.format, options.output, animation, outputs);
        writeAnimation(*writer, frameAlphas(*options.frames, options.pingPong), pictureAt);
    } else if (options.sheet) {
        const int columns = options.sheet->width, rows = options.sheet->height;
        render::RgbaImage sheet(crop.width * columns, crop.height * rows);
        for (int i = 0; i < columns * rows; ++i) {
            const double alpha = sequenceAlpha(i, columns * rows);
            // The cell's α label is drawn by the frame itself, over the user's caption list.
            std::vector<sandbox::Caption> cellCaptions = captions;
            const bool timeline = state.keys.size() > 2;
            cellCaptions.push_back(alphaCaption(sweepTurns ? 3.0 * alpha : timeline ? sandbox::endTime(state) * alpha : alpha,
                                                options.pane, layout, state.fontSize, crop, options.scale,
                                                sweepTurns ? "turns = " : timeline ? "T = " : ""));
            session.setCaptions(cellCaptions);
            render::paste(sheet, pictureAt(alpha), (i % columns) * crop.width,
                          (i / columns) * crop.height);
        }
        writePng(outputs, options.output, render::view(sheet));
    } else {
        writePng(outputs, options.output, render::crop(session.pixels(), crop));
    }
    // The state after the pictures; all of them are only staged until `outputs.commit()`, so
    // a failure anywhere replaces no file and leaves none behind (app/files/output_files.h).
    if (options.stateOutPath) outputs.write(*options.stateOutPath, stateFileText(saved));
    outputs.commit();
    return 0;
}

}  // namespace rotlab::app
