// rotlab capture: the window's frames, rendered headless into an OSMesa buffer, to PNG.
//
// [SECTION] Options       — parsing `rotlab capture ...` into CaptureOptions
// [SECTION] Session       — OSMesa context + Dear ImGui context + ui::Frame, mouse replay
// [SECTION] Captions      — --caption and the sheet's "α = 0.25" labels, drawn by the frame
// [SECTION] runCapture    — state, replay, single frame / sequence / animation / sheet
#include "app/capture.h"

#include "app/animation_writer.h"
#include "app/cli_args.h"
#include "app/demo.h"
#include "app/host_osmesa.h"
#include "app/input_script.h"
#include "app/keys_csv.h"
#include "app/limits.h"
#include "app/output_files.h"
#include "app/state_codec.h"
#include "app/state_file.h"
#include "render/image.h"
#include "render/png.h"
#include "ui/frame.h"
#include "ui/keyframes.h"
#include "ui/layout.h"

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

constexpr const char* kCaptureUsage =
    "usage: rotlab capture -o OUT.png|OUT.webp|OUT.gif|OUT.mp4 [options]\n"
    "  -o, --output OUT       the file to write; its extension picks the format: .png (one\n"
    "                         picture; with --frames OUT_000.png, OUT_001.png, ...), .webp\n"
    "                         (lossless animation), .gif (animation, one 256-colour palette,\n"
    "                         no dithering), .mp4 (H.264 through ffmpeg, which must be on\n"
    "                         PATH); the animations need --frames. - writes one PNG to\n"
    "                         standard output. A symlink is written through; a device or\n"
    "                         FIFO in place. On failure every file this run made is removed.\n"
    "  --size WxH             the window size rendered, pixels (default 1600x900)\n"
    "  --state FILE           start from this state file (the window's --state-out format)\n"
    "  --demo NAME|FILE.json  start from a demo (rotlab --list-demos), its card shown\n"
    "  --alpha A              α in [0, 1] (overrides the state's; two keys only)\n"
    "  --time T               the time T in [0, N-1] with N keys (overrides the state's; with\n"
    "                         two keys T is α)\n"
    "  --keys FILE.csv        the keys from a CSV of samples: rows w,x,y,z or t,w,x,y,z (a\n"
    "                         header allowed), one key per row at times 0 .. N-1 (2..64 rows);\n"
    "                         sign flips, jumps over 45 deg and non-unit rows are flagged on\n"
    "                         stderr; a bad row is FILE:LINE: reason, exit 2\n"
    "  --fix-flips            with --keys: negate a row whose dot with the one before is < 0\n"
    "  --scheme S             slerp | catmull-rom | squad: how the keys are interpolated\n"
    "                         (math/spline.h; the other panes follow per channel)\n"
    "  --from Q, --to Q       key A / key B rotation: W,X,Y,Z | aa:AX,AY,AZ,DEG |\n"
    "                         euler:A1,A2,A3 (intrinsic XYZ, degrees: Rx(a1) Ry(a2) Rz(a3)),\n"
    "                         euler:ORDER:A1,A2,A3 (intrinsic, any of the 12 orders, e.g. ZYX, ZXZ),\n"
    "                         euler-ext:[ORDER:]A1,A2,A3 (extrinsic: XYZ = Rz(a3) Ry(a2) Rx(a1))\n"
    "  --pane all|matrix|euler|quat   crop to one pane (its 3D view and its numbers)\n"
    "  --pane s3              the S³ view (in the quaternion pane's place) and its numbers\n"
    "                         (a one-pane crop leaves a demo's card out; --caption labels it)\n"
    "  --font-size PX         the UI font size (10..48)\n"
    "  --no-inspector         hide the inspector column (the projector layout, key I)\n"
    "  --frames N             N frames over the whole timeline, T = 0 .. N-1 evenly (α = 0 .. 1\n"
    "                         with two keys) (1..10000), to OUT_000.png ...\n"
    "                         OUT_{N-1}.png or one animation\n"
    "  --ping-pong            then back: α = 0 .. 1 .. 0, 2N-2 frames (the ends once each)\n"
    "  --fps F                animation frames per second, 0.01..100 (default 30); stored\n"
    "                         as round(1000/F) ms (WebP) or round(100/F) cs (GIF)\n"
    "  --loop K               WebP/GIF: play K times, 0 = forever (default 0), 0..65535\n"
    "  --caption TEXT         one line of text on every picture, bottom left of the pane(s)\n"
    "  --sheet COLSxROWS      one contact sheet of COLS·ROWS cells, α = 0 .. 1 across them\n"
    "                         (T = 0 .. N-1 with N keys), each a --pane crop labelled with it\n"
    "  --euler [ext:]ORDER    the Euler pane's convention (default intrinsic XYZ; ext: extrinsic)\n"
    "  --no-rings             hide the Euler pane's gimbal rings (key G in the window)\n"
    "  --turns STEP|sweep     the Euler pane's three turns one by one, STEP in [0, 3] turns applied;\n"
    "                         sweep: --frames/--sheet run STEP 0 .. 3 instead of α (cells say \"turns\")\n"
    "  --input FILE           replay mouse events first: lines FRAME BUTTON ACTION X Y [MODS]\n"
    "                         (left|right|middle, press|move|release, shift|ctrl|shift+ctrl,\n"
    "                         # comments;\n"
    "                         FRAME 0..100000, at most 4 MiB; only frames with events render)\n"
    "  --state-out FILE       write the state after the replay (the window's format)\n"
    "Works without a display (OSMesa, llvmpipe). ROTLAB_OSMESA_LIBRARY overrides the\n"
    "library loaded (default libOSMesa.so.8).\n";

constexpr int kDefaultWidth = 1600;
constexpr int kDefaultHeight = 900;
constexpr int kMaxSheetCells = 400;
constexpr int kMaxSheetSide = 32768;  // pixels per side of a contact sheet
constexpr double kMinFps = 0.01;
constexpr std::size_t kMaxCaptionBytes = 200;

enum class PaneCrop { All, Matrix, Euler, Quat, S3 };  // S3: the quaternion pane showing S³

struct Size {
    int width = 0;
    int height = 0;
};

struct CaptureOptions {
    std::string output;
    Size size{kDefaultWidth, kDefaultHeight};
    std::optional<std::string> stateFile;
    std::optional<std::string> demo;
    std::optional<double> alpha;
    std::optional<double> time;  // checked against the keys' range once the state is known
    std::optional<std::string> keysFile;
    bool fixFlips = false;
    std::optional<SplineScheme> scheme;
    std::optional<Quat> from, to;
    PaneCrop pane = PaneCrop::All;
    std::optional<float> fontSize;
    bool noInspector = false;
    std::optional<int> frames;
    std::optional<Size> sheet;  // columns × rows
    std::optional<std::string> inputFile;
    std::optional<std::string> stateOut;
    OutputFormat format = OutputFormat::Png;
    std::optional<double> fps;
    std::optional<int> loop;
    bool pingPong = false;
    std::optional<std::string> caption;
    std::optional<EulerConvention> euler;
    bool noRings = false;
    std::optional<double> turns;  // the step, or kTurnsSweep
    bool help = false;
};
constexpr double kTurnsSweep = -1.0;

// "WxH" with W, H whole numbers ≥ 1 (`what` names the flag in messages).
Size parseSize(const std::string& flag, const std::string& text, const char* what) {
    const std::size_t x = text.find('x');
    Size size;
    auto whole = [&](std::string_view part, int& value) {
        const auto [end, error] = std::from_chars(part.data(), part.data() + part.size(), value);
        return !part.empty() && error == std::errc{} && end == part.data() + part.size();
    };
    const std::string_view all(text);
    if (x == std::string::npos || !whole(all.substr(0, x), size.width) ||
        !whole(all.substr(x + 1), size.height)) {
        throw UsageError("capture " + flag + ": expected " + what + " as two whole numbers, got '" +
                         text + "'");
    }
    if (size.width <= 0 || size.height <= 0) {
        throw UsageError("capture " + flag + ": " + what + " must both be at least 1, got '" +
                         text + "'");
    }
    return size;
}

PaneCrop parsePane(const std::string& text) {
    if (text == "all") return PaneCrop::All;
    if (text == "matrix") return PaneCrop::Matrix;
    if (text == "euler") return PaneCrop::Euler;
    if (text == "quat") return PaneCrop::Quat;
    if (text == "s3") return PaneCrop::S3;
    throw UsageError("capture --pane: expected all, matrix, euler, quat or s3, got '" + text + "'");
}

// The pane a one-pane crop shows (S3: the quaternion pane, where the S³ view is drawn); none
// for the whole frame.
std::optional<ui::PaneKind> croppedPane(PaneCrop pane) {
    switch (pane) {
        case PaneCrop::Matrix: return ui::PaneKind::MatrixLerp;
        case PaneCrop::Euler: return ui::PaneKind::EulerLerp;
        case PaneCrop::Quat:
        case PaneCrop::S3: return ui::PaneKind::QuatPower;
        case PaneCrop::All: break;
    }
    return std::nullopt;
}

CaptureOptions parseCaptureOptions(const std::vector<std::string>& args) {
    CaptureOptions options;
    for (std::size_t i = 0; i < args.size(); ++i) {
        const std::string& flag = args[i];
        auto value = [&]() -> const std::string& {
            if (i + 1 >= args.size()) throw UsageError("capture " + flag + ": expected a value");
            return args[++i];
        };
        if (flag == "--help" || flag == "-h") {
            options.help = true;
        } else if (flag == "-o" || flag == "--output") {
            options.output = value();
            if (options.output.empty()) throw UsageError("capture " + flag + ": empty file name");
        } else if (flag == "--size") {
            options.size = parseSize(flag, value(), "WIDTHxHEIGHT");
        } else if (flag == "--state") {
            options.stateFile = value();
        } else if (flag == "--demo") {
            options.demo = value();
        } else if (flag == "--alpha") {
            const std::string& text = value();
            const double alpha = parseNumber("capture --alpha", text);
            if (alpha < 0.0 || alpha > 1.0) {
                throw UsageError("capture --alpha: expected a number in [0, 1], got '" + text + "'");
            }
            options.alpha = alpha;
        } else if (flag == "--time") {
            options.time = parseNumber("capture --time", value());
        } else if (flag == "--keys") {
            options.keysFile = value();
        } else if (flag == "--fix-flips") {
            options.fixFlips = true;
        } else if (flag == "--scheme") {
            const std::string& text = value();
            options.scheme = parseSplineScheme(text);
            if (!options.scheme) {
                throw UsageError("capture --scheme: expected slerp, catmull-rom or squad, got " +
                                 quotedForMessage(text));
            }
        } else if (flag == "--from") {
            options.from = parseRotation("capture --from", value());
        } else if (flag == "--to") {
            options.to = parseRotation("capture --to", value());
        } else if (flag == "--pane") {
            options.pane = parsePane(value());
        } else if (flag == "--font-size") {
            const std::string& text = value();
            const double size = parseNumber("capture --font-size", text);
            if (size < 10.0 || size > 48.0) {
                throw UsageError("capture --font-size: expected pixels in [10, 48], got '" + text +
                                 "'");
            }
            options.fontSize = static_cast<float>(size);
        } else if (flag == "--no-inspector") {
            options.noInspector = true;
        } else if (flag == "--frames") {
            const std::string& text = value();
            int frames = 0;
            const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), frames);
            if (error != std::errc{} || end != text.data() + text.size() || frames < 1 ||
                frames > kMaxFrames) {
                throw UsageError("capture --frames: expected a whole number in 1.." +
                                 std::to_string(kMaxFrames) + ", got '" + text + "'");
            }
            options.frames = frames;
        } else if (flag == "--sheet") {
            const Size sheet = parseSize(flag, value(), "COLSxROWS");
            if (static_cast<long long>(sheet.width) * sheet.height > kMaxSheetCells) {
                throw UsageError("capture --sheet: at most " + std::to_string(kMaxSheetCells) +
                                 " cells");
            }
            options.sheet = sheet;
        } else if (flag == "--input") {
            options.inputFile = value();
        } else if (flag == "--state-out") {
            options.stateOut = value();
        } else if (flag == "--fps") {
            const std::string& text = value();
            const double fps = parseNumber("capture --fps", text);
            if (fps < kMinFps || fps > kMaxFps) {
                throw UsageError("capture --fps: expected frames per second in [0.01, 100], got '" +
                                 text + "'");
            }
            options.fps = fps;
        } else if (flag == "--loop") {
            const std::string& text = value();
            int loop = 0;
            const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), loop);
            if (error != std::errc{} || end != text.data() + text.size() || loop < 0 ||
                loop > kMaxLoop) {
                throw UsageError("capture --loop: expected a whole number in 0.." +
                                 std::to_string(kMaxLoop) + " (0 = forever), got '" + text + "'");
            }
            options.loop = loop;
        } else if (flag == "--ping-pong") {
            options.pingPong = true;
        } else if (flag == "--caption") {
            const std::string& text = value();
            if (text.size() > kMaxCaptionBytes ||
                std::any_of(text.begin(), text.end(),
                            [](char c) { return static_cast<unsigned char>(c) < 0x20 || c == 0x7f; })) {
                throw UsageError("capture --caption: expected one line of at most " +
                                 std::to_string(kMaxCaptionBytes) +
                                 " bytes without control characters");
            }
            requireUtf8("capture --caption", text);
            options.caption = text;
        } else if (flag == "--euler") {
            std::string text = value();
            EulerConvention c;
            if (text.rfind("ext:", 0) == 0) {
                c.frame = EulerFrame::Extrinsic;
                text = text.substr(4);
            }
            const auto order = parseEulerOrder(text);
            if (!order) throw UsageError("capture --euler: unknown order '" + text + "' (expected [ext:]XYZ ... ZYZ)");
            c.order = *order;
            options.euler = c;
        } else if (flag == "--no-rings") {
            options.noRings = true;
        } else if (flag == "--turns") {
            const std::string text = value();
            if (text == "sweep") {
                options.turns = kTurnsSweep;
            } else {
                const double step = parseNumber("capture --turns", text);
                if (step < 0.0 || step > 3.0)
                    throw UsageError("capture --turns: expected a number in [0, 3] or sweep, got '" + text + "'");
                options.turns = step;
            }
        } else {
            throw UsageError("capture: unknown option '" + flag + "' (see rotlab capture --help)");
        }
    }
    if (options.help) return options;
    if (options.output.empty()) throw UsageError("capture: -o OUT.png is required");
    if (options.stateFile && options.demo) {
        throw UsageError("capture: --state and --demo exclude each other (a demo is a whole state)");
    }
    if (options.frames && options.sheet) {
        throw UsageError("capture: --frames and --sheet exclude each other");
    }
    if (options.frames && options.output == "-") {
        throw UsageError("capture -o -: standard output takes one PNG, --frames writes many files");
    }
    std::error_code error;
    if (std::filesystem::is_directory(options.output, error)) {  // before its "extension"
        throw UsageError("capture -o: '" + options.output + "' is a folder");
    }
    options.format = outputFormatOf(options.output);
    const bool animation = options.format != OutputFormat::Png;
    if (animation && options.sheet) {
        throw UsageError("capture --sheet: writes one PNG; use -o NAME.png");
    }
    if (animation && !options.frames) {
        throw UsageError(std::string("capture -o: a ") + extensionOf(options.format) +
                         " animation needs --frames N");
    }
    if (options.pingPong && !options.frames) {
        throw UsageError("capture --ping-pong: needs --frames N");
    }
    if (options.fps && !animation) {
        throw UsageError("capture --fps: only for .webp, .gif and .mp4 outputs");
    }
    if (options.loop && options.format != OutputFormat::WebP && options.format != OutputFormat::Gif) {
        throw UsageError("capture --loop: only for .webp and .gif outputs");
    }
    return options;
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

constexpr double kFrameSeconds = 1.0 / 60.0;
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
        io.DeltaTime = static_cast<float>(kFrameSeconds);
        io.MousePos = {-FLT_MAX, -FLT_MAX};  // no mouse until the script moves it
        io.BackendPlatformName = "rotlab_capture";
    }
    ~ImGuiSession() { ImGui::DestroyContext(); }
    ImGuiSession(const ImGuiSession&) = delete;
    ImGuiSession& operator=(const ImGuiSession&) = delete;
};

// The headless host of ui::Frame: the same frame function as the window, fed the way the
// GLFW host feeds it (app/host_glfw.cpp): Dear ImGui sees the pointer and buttons; a press
// goes to the arcball only when no ImGui widget wants the mouse; moves and releases go to
// it while an arcball button is down.
class CaptureSession {
public:
    CaptureSession(OsMesaHost& host, Size size)
        : host_(host), size_(size), imgui_((host.makeCurrent(), size)),
          frame_(stateFileCodec(), demoLibrary()) {}

    // One frame with this frame's scripted events (possibly none).
    void runFrame(ui::AppState& state, const std::vector<ui::MouseEvent>& events) {
        ui::FrameInput input;
        input.captions = captions_;
        input.drawCard = drawCard_;
        input.dtSeconds = kFrameSeconds;
        input.windowSize = {static_cast<double>(size_.width), static_cast<double>(size_.height)};
        input.framebufferWidth = size_.width;
        input.framebufferHeight = size_.height;
        ImGuiIO& io = ImGui::GetIO();
        std::array<bool, 3> pressedThisFrame{};
        for (const ui::MouseEvent& event : events) {
            pointer_ = event.position;
            hasPointer_ = true;
            const auto button = static_cast<std::size_t>(event.button);
            if (event.kind == ui::MouseEvent::Kind::Press) {
                buttonsDown_[button] = true;
                pressedThisFrame[button] = true;
            } else if (event.kind == ui::MouseEvent::Kind::Release) {
                buttonsDown_[button] = false;
            }
            if (arcballRouter_.accept(event, io.WantCaptureMouse)) input.mouse.push_back(event);
        }
        io.DisplaySize = {static_cast<float>(size_.width), static_cast<float>(size_.height)};
        io.DeltaTime = static_cast<float>(kFrameSeconds);
        if (hasPointer_) {
            io.MousePos = {static_cast<float>(pointer_.x), static_cast<float>(pointer_.y)};
        }
        // As Dear ImGui's GLFW backend: a click within one frame still shows as down.
        for (std::size_t b = 0; b < 3; ++b) io.MouseDown[b] = buttonsDown_[b] || pressedThisFrame[b];
        frame_.run(state, input);
    }

    // The text drawn over every following frame (ui/caption.h).
    void setCaptions(std::vector<ui::Caption> captions) { captions_ = std::move(captions); }
    void setDrawCard(bool draw) { drawCard_ = draw; }

    // The last frame's pixels, in the host's buffer (valid until the next frame).
    render::RgbaView pixels() const { return host_.finishedPixels(); }
    // ui::Frame::layoutSettled of the last frame.
    bool layoutSettled() const { return frame_.layoutSettled(); }

private:
    OsMesaHost& host_;
    Size size_;
    ImGuiSession imgui_;
    ui::Frame frame_;  // after imgui_: the OpenGL3 backend needs the Dear ImGui context
    Vec2 pointer_{0.0};
    bool hasPointer_ = false;
    std::array<bool, 3> buttonsDown_{};
    ui::ArcballMouseRouter arcballRouter_;  // the window's rule for what reaches the arcball
    std::vector<ui::Caption> captions_;
    bool drawCard_ = true;
};

// The frame's layout at this size for this state's font and inspector: the very rectangles
// ui::Frame draws into, for the crops and the captions placed over them.
ui::Layout captureLayout(Size size, const ui::AppState& state) {
    return ui::computeLayout({static_cast<double>(size.width), static_cast<double>(size.height)}, state);
}

// The part of the frame `pane` names, in image pixels (top-left origin): the pane's 3D view
// and its numbers under it; everything for PaneCrop::All.
render::ImageRect cropRect(PaneCrop pane, Size size, const ui::Layout& layout) {
    if (pane == PaneCrop::All) return {0, 0, size.width, size.height};
    const ui::PaneKind kind = *croppedPane(pane);
    const Viewport& view = layout.panes[ui::paneIndex(kind)];
    const Viewport& numbers = layout.numbers[ui::paneIndex(kind)];
    const int x0 = static_cast<int>(std::lround(view.x));
    const int x1 = static_cast<int>(std::lround(view.x + view.width));
    const int y0 = static_cast<int>(std::lround(view.y));
    const int y1 = static_cast<int>(std::lround(numbers.y + numbers.height));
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
ui::Caption alphaCaption(double alpha, PaneCrop pane, const ui::Layout& layout, float fontSize,
                         const render::ImageRect& crop, const std::string& name = "") {
    const Viewport& lastPane = layout.panes[ui::kPaneCount - 1];
    const double rightEdge = pane == PaneCrop::All ? std::round(lastPane.x + lastPane.width)
                                                   : static_cast<double>(crop.x + crop.width);
    return {alphaLabel(alpha, name),
            {rightEdge - captionMargin(fontSize), std::round(lastPane.y + 1.8 * fontSize)},
            ui::Caption::Corner::TopRight};
}

// --caption: its box's bottom-left corner a margin in from the bottom-left of the (first)
// 3D view the crop shows.
ui::Caption userCaption(const std::string& text, PaneCrop pane, const ui::Layout& layout,
                        float fontSize) {
    const ui::PaneKind kind = croppedPane(pane).value_or(ui::PaneKind::MatrixLerp);
    const Viewport& view = layout.panes[ui::paneIndex(kind)];
    const double margin = captionMargin(fontSize);
    return {text, {std::round(view.x) + margin, std::round(view.y + view.height) - margin},
            ui::Caption::Corner::BottomLeft};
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

void writePng(const std::string& path, const render::RgbaView& pixels) {
    writeFileAtomically(path, render::encodePngRgb(pixels, render::PngCompression::Fast));
}

// The event lists of the frames that have events, in frame order (the script's frames never
// decrease). A frame with no event is not replayed: nothing in it could change the state,
// so the cost follows the events, not the largest frame number.
std::vector<std::vector<ui::MouseEvent>> eventsByFrame(
    const std::vector<ScriptedMouseEvent>& script) {
    std::vector<std::vector<ui::MouseEvent>> frames;
    for (std::size_t i = 0; i < script.size(); ++i) {
        if (i == 0 || script[i].frame != script[i - 1].frame) frames.emplace_back();
        frames.back().push_back(script[i].event);
    }
    return frames;
}

// --alpha (two keys) and --time (any number of keys), checked against the state's keys.
void applyTimeOptions(const CaptureOptions& options, ui::AppState& state) {
    const std::size_t n = state.keys.size();
    const double end = ui::endTime(state);
    if (options.alpha && options.time) throw UsageError("capture --alpha and --time exclude each other (give --time)");
    if (options.alpha && n > 2) {
        throw UsageError("capture --alpha: the state has " + std::to_string(n) +
                         " keys; --alpha is for two keys (use --time T in [0, " + std::to_string(n - 1) + "])");
    }
    if (options.alpha) state.time = *options.alpha;
    if (options.fixFlips && !options.keysFile) throw UsageError("capture --fix-flips: only with --keys FILE.csv");
    if (options.time) {
        if (!(*options.time >= 0.0 && *options.time <= end)) {
            char got[32];
            std::snprintf(got, sizeof got, "%.17g", *options.time);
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
    ui::AppState state = options.stateFile ? loadStateFile(*options.stateFile)
                         : options.demo    ? loadDemo(*options.demo).state
                                           : ui::AppState{};
    if (options.keysFile) {
        KeysCsvOptions csv;
        csv.fixSignFlips = options.fixFlips;
        loadKeysIntoState(*options.keysFile, csv, state);
    }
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
    if (options.noInspector) state.inspector = ui::InspectorVisibility::Hidden;
    state.playback.playing = false;  // a picture is of one α: playback never runs here
    const std::vector<ScriptedMouseEvent> script =
        options.inputFile ? loadInputScript(*options.inputFile) : std::vector<ScriptedMouseEvent>{};
    checkWritable("-o", options.output);
    if (options.stateOut) checkWritable("--state-out", *options.stateOut);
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
    const ui::Layout layout = captureLayout(options.size, state);
    const render::ImageRect crop = cropRect(options.pane, options.size, layout);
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

    // All or nothing: every file below is staged and renamed into place only at the end; a
    // SIGINT/SIGTERM/SIGHUP removes what is staged or being written (app/output_files.h).
    removeTemporariesOnSignals();
    OutputTransaction outputs;
    CaptureSession session(*host, options.size);
    std::vector<ui::Caption> captions;
    if (options.caption) {
        captions.push_back(userCaption(*options.caption, options.pane, layout, state.fontSize));
    }
    session.setCaptions(captions);
    session.setDrawCard(options.pane == PaneCrop::All);  // a one-pane crop leaves the card out
    // The replay: frame k gets the script's frame-k events; then the frames settle.
    // The replay: each frame with events gets them; then the frames settle. Each replayed
    // frame waits for llvmpipe (finishedPixels), so its queued work cannot pile up: memory
    // stays that of one frame however long the script.
    for (const std::vector<ui::MouseEvent>& events : eventsByFrame(script)) {
        session.runFrame(state, events);
        (void)session.pixels();
    }
    for (int i = 0; i < kSettleFrames; ++i) session.runFrame(state, {});
    ui::AppState saved = state;  // written last, after the pictures (see below)
    saved.drag.reset();

    auto pictureAt = [&](double alpha) {
        if (sweepTurns) state.turns.step = 3.0 * alpha;  // the sweep runs the turns, not α
        else state.time = ui::endTime(state) * alpha;  // the whole timeline: T = α (N−1)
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
            writePng(sequencePath(options.output, i, count), pictureAt(alphas[i]));
        }
    } else if (options.frames) {
        const std::unique_ptr<AnimationWriter> writer =
            makeAnimationWriter(options.format, options.output, animation);
        writeAnimation(*writer, frameAlphas(*options.frames, options.pingPong), pictureAt);
    } else if (options.sheet) {
        const int columns = options.sheet->width, rows = options.sheet->height;
        render::RgbaImage sheet(crop.width * columns, crop.height * rows);
        for (int i = 0; i < columns * rows; ++i) {
            const double alpha = sequenceAlpha(i, columns * rows);
            // The cell's α label is drawn by the frame itself, over the user's caption list.
            std::vector<ui::Caption> cellCaptions = captions;
            const bool timeline = state.keys.size() > 2;
            cellCaptions.push_back(alphaCaption(sweepTurns ? 3.0 * alpha : timeline ? ui::endTime(state) * alpha : alpha,
                                                options.pane, layout, state.fontSize, crop,
                                                sweepTurns ? "turns = " : timeline ? "T = " : ""));
            session.setCaptions(cellCaptions);
            render::paste(sheet, pictureAt(alpha), (i % columns) * crop.width,
                          (i / columns) * crop.height);
        }
        writePng(options.output, render::view(sheet));
    } else {
        writePng(options.output, render::crop(session.pixels(), crop));
    }
    // The state after the pictures; all of them are only staged until `outputs.commit()`, so
    // a failure anywhere replaces no file and leaves none behind (app/output_files.h).
    if (options.stateOut) saveStateFile(*options.stateOut, saved);
    outputs.commit();
    return 0;
}

}  // namespace rotlab::app
