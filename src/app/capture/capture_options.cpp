#include "app/capture/capture_options.h"

#include "app/cli/cli_args.h"
#include "app/cli/limits.h"
#include "app/cli/options.h"

#include <algorithm>
#include <charconv>
#include <filesystem>
#include <system_error>

namespace rotlab::app {

const char* const kCaptureUsage =
    "usage: rotlab capture -o OUT.png|OUT.webp|OUT.gif|OUT.mp4 [options]\n"
    "  -o, --output OUT       the file to write; its extension picks the format: .png (one\n"
    "                         picture; with --frames OUT_000.png, OUT_001.png, ...), .webp\n"
    "                         (lossless animation), .gif (animation, one 256-colour palette,\n"
    "                         no dithering), .mp4 (H.264 through ffmpeg, which must be on\n"
    "                         PATH); the animations need --frames. - writes one PNG to\n"
    "                         standard output. A symlink is written through; a device or\n"
    "                         FIFO in place (one PNG or an animation; --frames N with .png,\n"
    "                         numbered files, is refused there). On failure every file this\n"
    "                         run made is removed.\n"
    "  --size WxH             the window size rendered, pixels (default 1600x900)\n"
    "  --scale S              device pixels per logical pixel (1..4, default 1): --size 1170x2532\n"
    "                         --scale 3 is a 390x844 phone at 3x\n"
    "  --state FILE           start from this state file (the window's --state-out format)\n"
    "  --demo NAME|FILE.json  start from a demo (rotlab --list-demos), its card shown\n"
    "  --alpha A              α in [0, 1] (overrides the state's; two keys only)\n"
    "  --time T               the time T in [0, N-1] with N keys, or in seconds in [0, the last\n"
    "                         key's time] when the keys carry times (overrides the state's;\n"
    "                         with two keys T is α)\n"
    "  --keys FILE            the keys from a recording, one key per row (2..100000 rows):\n"
    "                         rotlab's CSV w,x,y,z or t,w,x,y,z, a CSV whose header names its\n"
    "                         columns (qw qx qy qz, t|time|timestamp, tx ty tz; EuRoC's\n"
    "                         #timestamp [ns],p_RS_R_x [m],...), TUM (timestamp tx ty tz qx\n"
    "                         qy qz qw) or KITTI poses (12 numbers: [R | t]); the rows'\n"
    "                         translations kept, their times (seconds, from the first) the\n"
    "                         keys' times. Sign flips, jumps over 45 deg, non-unit rows and\n"
    "                         repeated times (the later dropped) are summarized on stderr,\n"
    "                         one line per kind; a bad row is FILE:LINE: reason, exit 2\n"
    "  --keys-format F        with --keys: auto (default) | csv | tum | euroc | kitti\n"
    "  --every N              with --keys: keep the rows 0, N, 2N, ... and the last\n"
    "  --fix-flips            with --keys: negate the rows from a sign flip to the next one\n"
    "  --scheme S             slerp | catmull-rom | squad: how the keys are interpolated\n"
    "                         (math/spline.h; the other panes follow per channel)\n"
    "  --from Q, --to Q       key A / key B rotation: W,X,Y,Z | aa:AX,AY,AZ,DEG |\n"
    "                         euler:A1,A2,A3 (intrinsic XYZ, degrees: Rx(a1) Ry(a2) Rz(a3)),\n"
    "                         euler:ORDER:A1,A2,A3 (any of the 12 orders, e.g. ZYX, ZXZ; as in\n"
    "                         SciPy, upper case intrinsic, lower case extrinsic: zyx, zxz),\n"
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
    "  --euler [ext:]ORDER    the Euler pane's convention (default intrinsic XYZ); as in SciPy,\n"
    "                         upper case intrinsic, lower case extrinsic (xyz); ext: extrinsic\n"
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

namespace {

constexpr int kMaxSheetCells = 400;
constexpr std::size_t kMaxCaptionBytes = 200;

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

// A whole number in [low, high] or UsageError "capture FLAG: expected a whole number in
// low..high<range note>, got 'TEXT'".
int parseWholeNumber(const std::string& flag, const std::string& text, int low, int high,
                     const std::string& rangeNote = "") {
    int value = 0;
    const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
    if (error != std::errc{} || end != text.data() + text.size() || value < low || value > high) {
        throw UsageError("capture " + flag + ": expected a whole number in " + std::to_string(low) +
                         ".." + std::to_string(high) + rangeNote + ", got '" + text + "'");
    }
    return value;
}

// The rows of `rotlab capture`, storing into `o`. Each handler checks its value alone; what
// needs two options is a conflict below or a check after the table has run.
OptionTable captureTable(CaptureOptions& o) {
    using V = const std::string&;
    OptionTable table;
    table.command = "capture";
    table.unknownOption = [](const std::string& flag) {
        return "capture: unknown option '" + flag + "' (see rotlab capture --help)";
    };
    table.rows = runOptionRows(table.command, o);
    table.rows.insert(table.rows.end(), {
        {"--help", {"-h"}, false, [&o](V, V) { o.help = true; }, true},
        {"--output", {"-o"}, true, [&o](V flag, V text) {
             if (text.empty()) throw UsageError("capture " + flag + ": empty file name");
             o.output = text;
         }},
        {"--size", {}, true, [&o](V flag, V text) { o.size = parseSize(flag, text, "WIDTHxHEIGHT"); }},
        {"--scale", {}, true, [&o](V, V text) {
             const double scale = parseNumber("capture --scale", text);
             if (scale < kMinScale || scale > kMaxScale) {
                 throw UsageError("capture --scale: expected device pixels per logical pixel in [1, 4], got '" +
                                  text + "'");
             }
             o.scale = scale;
         }},
        {"--alpha", {}, true, [&o](V, V text) {
             const double alpha = parseNumber("capture --alpha", text);
             if (alpha < 0.0 || alpha > 1.0) {
                 throw UsageError("capture --alpha: expected a number in [0, 1], got '" + text + "'");
             }
             o.alpha = alpha;
         }},
        {"--time", {}, true, [&o](V, V text) { o.time = parseNumber("capture --time", text); }},
        {"--scheme", {}, true, [&o](V, V text) {
             o.scheme = parseSplineScheme(text);
             if (!o.scheme) {
                 throw UsageError("capture --scheme: expected slerp, catmull-rom or squad, got " +
                                  quotedForMessage(text));
             }
         }},
        {"--from", {}, true, [&o](V, V text) { o.from = parseRotation("capture --from", text); }},
        {"--to", {}, true, [&o](V, V text) { o.to = parseRotation("capture --to", text); }},
        {"--pane", {}, true, [&o](V, V text) { o.pane = parsePane(text); }},
        {"--font-size", {}, true, [&o](V, V text) {
             const double size = parseNumber("capture --font-size", text);
             if (size < 10.0 || size > 48.0) {
                 throw UsageError("capture --font-size: expected pixels in [10, 48], got '" + text + "'");
             }
             o.fontSize = static_cast<float>(size);
         }},
        {"--no-inspector", {}, false, [&o](V, V) { o.noInspector = true; }},
        {"--frames", {}, true, [&o](V flag, V text) { o.frames = parseWholeNumber(flag, text, 1, kMaxFrames); }},
        {"--sheet", {}, true, [&o](V flag, V text) {
             const Size sheet = parseSize(flag, text, "COLSxROWS");
             if (static_cast<long long>(sheet.width) * sheet.height > kMaxSheetCells) {
                 throw UsageError("capture --sheet: at most " + std::to_string(kMaxSheetCells) + " cells");
             }
             o.sheet = sheet;
         }},
        {"--input", {}, true, [&o](V, V text) { o.inputFile = text; }},
        {"--fps", {}, true, [&o](V, V text) {
             const double fps = parseNumber("capture --fps", text);
             if (fps < kMinFps || fps > kMaxFps) {
                 throw UsageError("capture --fps: expected frames per second in [0.01, 100], got '" + text + "'");
             }
             o.fps = fps;
         }},
        {"--loop", {}, true, [&o](V flag, V text) { o.loop = parseWholeNumber(flag, text, 0, kMaxLoop, " (0 = forever)"); }},
        {"--ping-pong", {}, false, [&o](V, V) { o.pingPong = true; }},
        {"--caption", {}, true, [&o](V, V text) {
             if (text.size() > kMaxCaptionBytes ||
                 std::any_of(text.begin(), text.end(),
                             [](char c) { return static_cast<unsigned char>(c) < 0x20 || c == 0x7f; })) {
                 throw UsageError("capture --caption: expected one line of at most " +
                                  std::to_string(kMaxCaptionBytes) + " bytes without control characters");
             }
             requireUtf8("capture --caption", text);
             o.caption = text;
         }},
        {"--euler", {}, true, [&o](V, V value) {
             std::string text = value;
             bool ext = false;
             if (text.rfind("ext:", 0) == 0) {
                 ext = true;
                 text = text.substr(4);
             }
             auto convention = parseEulerOrderName("capture --euler", text);
             if (!convention) {
                 throw UsageError("capture --euler: unknown order '" + text + "' (expected [ext:]XYZ ... ZYZ)");
             }
             if (ext) convention->frame = EulerFrame::Extrinsic;
             o.euler = convention;
         }},
        {"--no-rings", {}, false, [&o](V, V) { o.noRings = true; }},
        {"--turns", {}, true, [&o](V, V text) {
             if (text == "sweep") {
                 o.turns = kTurnsSweep;
                 return;
             }
             const double step = parseNumber("capture --turns", text);
             if (step < 0.0 || step > 3.0)
                 throw UsageError("capture --turns: expected a number in [0, 3] or sweep, got '" + text + "'");
             o.turns = step;
         }},
    });
    table.conflicts = runOptionConflicts(table.command);
    table.conflicts.insert(table.conflicts.end(), {
        {"--frames", "--sheet", "capture: --frames and --sheet exclude each other"},
        {"--alpha", "--time", "capture --alpha and --time exclude each other (give --time)"},
        {"--keys", "--from", "capture: --keys and --from exclude each other (the file's first row is key A)"},
        {"--keys", "--to", "capture: --keys and --to exclude each other (the file's last row is the last key)"},
    });
    return table;
}

}  // namespace

CaptureOptions parseCaptureOptions(const std::vector<std::string>& args) {
    CaptureOptions options;
    const GivenOptions given = parseOptions(captureTable(options), args);
    if (options.help) return options;
    if (options.output.empty()) throw UsageError("capture: -o OUT.png is required");
    if (options.frames && options.output == "-") {
        throw UsageError("capture -o -: standard output takes one PNG, --frames writes many files");
    }
    std::error_code error;
    if (std::filesystem::is_directory(options.output, error)) {  // before its "extension"
        throw UsageError("capture -o: '" + options.output + "' is a folder");
    }
    options.format = outputFormatOf(options.output);
    const bool animation = options.format != OutputFormat::Png;
    if (options.frames && !animation && isDeviceOrFifo(options.output)) {
        throw UsageError("capture -o: " + quotedForMessage(options.output) +
                         " is a device or FIFO; --frames N writes numbered files " +
                         "OUT_000.png ..., so give a file name (or .webp, .gif, .mp4 for one stream)");
    }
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
    checkRunOptions("capture", given, options);
    return options;
}

}  // namespace rotlab::app
