// rotlab capture: the window's frames, rendered headless into an OSMesa buffer, to PNG.
//
// [SECTION] Options       — parsing `rotlab capture ...` into CaptureOptions
// [SECTION] Session       — OSMesa context + Dear ImGui context + ui::Frame, mouse replay
// [SECTION] Sheet labels  — "α = 0.25" in each contact-sheet cell (DejaVu Sans via ImGui's
//                           font atlas, rasterized on the CPU)
// [SECTION] runCapture    — state, replay, single frame / sequence / sheet, outputs
#include "app/capture.h"

#include "app/cli_args.h"
#include "app/demo.h"
#include "app/host_osmesa.h"
#include "app/input_script.h"
#include "app/state_codec.h"
#include "app/state_file.h"
#include "render/image.h"
#include "render/png.h"
#include "ui/frame.h"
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
    "usage: rotlab capture -o OUT.png [options]\n"
    "  -o, --output OUT.png   the PNG to write (sequences: OUT_000.png, OUT_001.png, ...)\n"
    "  --size WxH             the window size rendered, pixels (default 1600x900)\n"
    "  --state FILE           start from this state file (the window's --state-out format)\n"
    "  --demo NAME|FILE.json  start from a demo (rotlab --list-demos), its card shown\n"
    "  --alpha A              α in [0, 1] (overrides the state's)\n"
    "  --from Q, --to Q       key A / key B rotation: W,X,Y,Z | aa:AX,AY,AZ,DEG |\n"
    "                         euler:A1,A2,A3 (XYZ, degrees)\n"
    "  --pane all|matrix|euler|quat   crop to one pane (its 3D view and its numbers)\n"
    "  --font-size PX         the UI font size (10..48)\n"
    "  --no-inspector         hide the inspector column (the projector layout, key I)\n"
    "  --frames N             N frames, α = 0 .. 1 evenly, to OUT_000.png ... OUT_{N-1}.png\n"
    "  --sheet COLSxROWS      one contact sheet of COLS·ROWS cells, α = 0 .. 1 across them,\n"
    "                         each cell a --pane crop labelled with its α\n"
    "  --input FILE           replay mouse events first: lines FRAME BUTTON ACTION X Y\n"
    "                         (left|right|middle, press|move|release, # comments)\n"
    "  --state-out FILE       write the state after the replay (the window's format)\n"
    "Works without a display (OSMesa, llvmpipe). ROTLAB_OSMESA_LIBRARY overrides the\n"
    "library loaded (default libOSMesa.so.8).\n";

constexpr int kDefaultWidth = 1600;
constexpr int kDefaultHeight = 900;
constexpr int kMaxSequenceFrames = 10000;
constexpr int kMaxSheetCells = 400;
constexpr int kMaxSheetSide = 32768;  // pixels per side of a contact sheet

enum class PaneCrop { All, Matrix, Euler, Quat };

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
    std::optional<Quat> from, to;
    PaneCrop pane = PaneCrop::All;
    std::optional<float> fontSize;
    bool noInspector = false;
    std::optional<int> frames;
    std::optional<Size> sheet;  // columns × rows
    std::optional<std::string> inputFile;
    std::optional<std::string> stateOut;
    bool help = false;
};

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
    throw UsageError("capture --pane: expected all, matrix, euler or quat, got '" + text + "'");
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
                frames > kMaxSequenceFrames) {
                throw UsageError("capture --frames: expected a whole number in 1.." +
                                 std::to_string(kMaxSequenceFrames) + ", got '" + text + "'");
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

    // The last frame's pixels, in the host's buffer (valid until the next frame).
    render::RgbaView pixels() const { return host_.finishedPixels(); }

private:
    OsMesaHost& host_;
    Size size_;
    ImGuiSession imgui_;
    ui::Frame frame_;  // after imgui_: the OpenGL3 backend needs the Dear ImGui context
    Vec2 pointer_{0.0};
    bool hasPointer_ = false;
    std::array<bool, 3> buttonsDown_{};
    ui::ArcballMouseRouter arcballRouter_;  // the window's rule for what reaches the arcball
};

// The part of the frame `pane` names, in image pixels (top-left origin): the pane's 3D view
// and its numbers under it; everything for PaneCrop::All.
render::ImageRect cropRect(PaneCrop pane, Size size, float fontSize,
                           ui::InspectorVisibility inspector) {
    if (pane == PaneCrop::All) return {0, 0, size.width, size.height};
    const ui::Layout layout = ui::computeLayout(
        {static_cast<double>(size.width), static_cast<double>(size.height)}, fontSize, inspector);
    const ui::PaneKind kind = pane == PaneCrop::Matrix  ? ui::PaneKind::MatrixLerp
                              : pane == PaneCrop::Euler ? ui::PaneKind::EulerLerp
                                                        : ui::PaneKind::QuatPower;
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

// [SECTION] Sheet labels ----------------------------------------------------------------

constexpr const char* kLabelFontPath = "/usr/share/fonts/truetype/dejavu/DejaVuSans-Bold.ttf";

// A font atlas of its own (not the frame's), rasterized without oversampling so each glyph's
// atlas rectangle maps 1:1 onto pixels; drawn on the CPU into the finished sheet.
class LabelFont {
public:
    explicit LabelFont(float pixelHeight) {
        ImFontConfig config;
        config.OversampleH = 1;
        config.OversampleV = 1;
        config.PixelSnapH = true;
        static constexpr ImWchar kRanges[] = {0x0020, 0x007E, 0x03B1, 0x03B1, 0};
        if (std::filesystem::exists(kLabelFontPath)) {
            font_ = atlas_.AddFontFromFileTTF(kLabelFontPath, pixelHeight, &config, kRanges);
            hasAlpha_ = true;
        }
        if (font_ == nullptr) {  // fonts-dejavu-core missing: ImGui's built-in font, ASCII only
            config.SizePixels = pixelHeight;
            font_ = atlas_.AddFontDefault(&config);
        }
        atlas_.GetTexDataAsAlpha8(&pixels_, &atlasWidth_, &atlasHeight_);
    }

    float lineHeight() const { return font_->FontSize; }

    // "α = 0.25" (or "alpha = 0.25" without the Greek glyph)
    std::u32string alphaLabel(double alpha) const {
        char digits[32];
        std::snprintf(digits, sizeof digits, "%.3f", alpha);
        std::string number = digits;
        while (number.size() > 1 && number.back() == '0') number.pop_back();
        if (number.back() == '.') number.pop_back();
        std::u32string text = hasAlpha_ ? U"\u03b1 = " : U"alpha = ";
        text.append(number.begin(), number.end());
        return text;
    }

    float width(const std::u32string& text) const {
        float w = 0.0f;
        for (char32_t c : text) {
            if (const ImFontGlyph* g = font_->FindGlyph(static_cast<ImWchar>(c))) w += g->AdvanceX;
        }
        return w;
    }

    // Draws `text` with its line's top-left at (x, y).
    void draw(render::RgbaImage& image, const std::u32string& text, int x, int y,
              render::Rgba color) const {
        float pen = static_cast<float>(x);
        for (char32_t c : text) {
            const ImFontGlyph* g = font_->FindGlyph(static_cast<ImWchar>(c));
            if (g == nullptr) continue;
            const int u0 = static_cast<int>(std::lround(double(g->U0) * atlasWidth_));
            const int v0 = static_cast<int>(std::lround(double(g->V0) * atlasHeight_));
            const int u1 = static_cast<int>(std::lround(double(g->U1) * atlasWidth_));
            const int v1 = static_cast<int>(std::lround(double(g->V1) * atlasHeight_));
            if (g->Visible && u1 > u0 && v1 > v0) {
                render::blendMask(image, pixels_ + static_cast<std::ptrdiff_t>(v0) * atlasWidth_ + u0,
                                  u1 - u0, v1 - v0, atlasWidth_,
                                  static_cast<int>(std::lround(pen + g->X0)),
                                  y + static_cast<int>(std::lround(g->Y0)), color);
            }
            pen += g->AdvanceX;
        }
    }

private:
    ImFontAtlas atlas_;
    ImFont* font_ = nullptr;
    bool hasAlpha_ = false;
    unsigned char* pixels_ = nullptr;
    int atlasWidth_ = 0, atlasHeight_ = 0;
};

// Where a cell's label goes, relative to the cell: right-aligned at `rightEdge`, its top at
// `top` — in the last (or only) pane shown, just under its title line (ui draws the title
// 0.3 font sizes from the pane's top, 1.25 font sizes tall).
struct LabelAnchor {
    int rightEdge = 0;
    int top = 0;
};

LabelAnchor labelAnchor(PaneCrop pane, Size size, float fontSize, ui::InspectorVisibility inspector,
                        const render::ImageRect& crop) {
    const ui::Layout layout = ui::computeLayout(
        {static_cast<double>(size.width), static_cast<double>(size.height)}, fontSize, inspector);
    const Viewport& lastPane = layout.panes[ui::kPaneCount - 1];
    const int rightEdge = pane == PaneCrop::All
                              ? static_cast<int>(std::lround(lastPane.x + lastPane.width))
                              : crop.width;
    const int top = static_cast<int>(std::lround(lastPane.y + 1.8 * fontSize)) - crop.y;
    return {rightEdge, top};
}

// Light text on a dark box at the cell's anchor.
void labelCell(render::RgbaImage& sheet, const LabelFont& font, const render::ImageRect& cell,
               const LabelAnchor& anchor, double alpha) {
    const std::u32string text = font.alphaLabel(alpha);
    const int pad = static_cast<int>(std::lround(0.3f * font.lineHeight()));
    const int textWidth = static_cast<int>(std::ceil(font.width(text)));
    const int boxWidth = textWidth + 2 * pad;
    const int boxHeight = static_cast<int>(std::ceil(font.lineHeight())) + 2 * pad;
    const int boxX = cell.x + anchor.rightEdge - boxWidth - pad;
    const int boxY = cell.y + anchor.top;
    render::fillRect(sheet, {boxX, boxY, boxWidth, boxHeight}, {12, 12, 16, 255});
    font.draw(sheet, text, boxX + pad, boxY + pad, {255, 214, 64, 255});
}

// [SECTION] runCapture ------------------------------------------------------------------

// α for picture i of n, evenly from 0 to 1 (a single picture: 0).
double sequenceAlpha(int i, int n) { return n > 1 ? static_cast<double>(i) / (n - 1) : 0.0; }

void writePng(const std::string& path, const render::RgbaView& pixels) {
    writeFileAtomically(path, render::encodePngRgb(pixels, render::PngCompression::Fast));
}

// Per-frame event lists for frames 0 .. last scripted frame.
std::vector<std::vector<ui::MouseEvent>> eventsByFrame(
    const std::vector<ScriptedMouseEvent>& script) {
    std::vector<std::vector<ui::MouseEvent>> frames;
    if (!script.empty()) frames.resize(static_cast<std::size_t>(script.back().frame) + 1);
    for (const ScriptedMouseEvent& scripted : script) {
        frames[static_cast<std::size_t>(scripted.frame)].push_back(scripted.event);
    }
    return frames;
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
    if (options.alpha) state.alpha = *options.alpha;
    if (options.from) state.keyA.r = *options.from;
    if (options.to) state.keyB.r = *options.to;
    if (options.fontSize) state.fontSize = *options.fontSize;
    if (options.noInspector) state.inspector = ui::InspectorVisibility::Hidden;
    state.playback.playing = false;  // a picture is of one α: playback never runs here
    const std::vector<ScriptedMouseEvent> script =
        options.inputFile ? loadInputScript(*options.inputFile) : std::vector<ScriptedMouseEvent>{};
    checkWritable("-o", options.output);
    if (options.stateOut) checkWritable("--state-out", *options.stateOut);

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
    const render::ImageRect crop = cropRect(options.pane, options.size, state.fontSize, state.inspector);
    if (options.sheet &&
        (static_cast<long long>(crop.width) * options.sheet->width > kMaxSheetSide ||
         static_cast<long long>(crop.height) * options.sheet->height > kMaxSheetSide)) {
        throw UsageError("capture --sheet: the sheet would exceed " +
                         std::to_string(kMaxSheetSide) + " pixels a side; use a smaller --size");
    }
    host->resize(options.size.width, options.size.height);

    CaptureSession session(*host, options.size);
    // The replay: frame k gets the script's frame-k events; then the frames settle.
    for (const std::vector<ui::MouseEvent>& events : eventsByFrame(script)) {
        session.runFrame(state, events);
    }
    for (int i = 0; i < kSettleFrames; ++i) session.runFrame(state, {});
    if (options.stateOut) {
        ui::AppState saved = state;
        saved.drag.reset();
        saveStateFile(*options.stateOut, saved);
    }

    auto pictureAt = [&](double alpha) {
        state.alpha = alpha;
        session.runFrame(state, {});
        return render::crop(session.pixels(), crop);
    };
    if (options.frames) {
        for (int i = 0; i < *options.frames; ++i) {
            writePng(sequencePath(options.output, i, *options.frames),
                     pictureAt(sequenceAlpha(i, *options.frames)));
        }
    } else if (options.sheet) {
        const int columns = options.sheet->width, rows = options.sheet->height;
        render::RgbaImage sheet(crop.width * columns, crop.height * rows);
        const LabelFont font(std::round(state.fontSize * 1.2f));
        const LabelAnchor anchor = labelAnchor(options.pane, options.size, state.fontSize, state.inspector, crop);
        for (int i = 0; i < columns * rows; ++i) {
            const double alpha = sequenceAlpha(i, columns * rows);
            const render::ImageRect cell{(i % columns) * crop.width, (i / columns) * crop.height,
                                         crop.width, crop.height};
            render::paste(sheet, pictureAt(alpha), cell.x, cell.y);
            labelCell(sheet, font, cell, anchor, alpha);
        }
        writePng(options.output, render::view(sheet));
    } else {
        writePng(options.output, render::crop(session.pixels(), crop));
    }
    return 0;
}

}  // namespace rotlab::app
