// libFuzzer target: the option tables of `rotlab capture` and the window (app/cli/options.h,
// capture_options.h, window_options.h). The first byte picks the window ('w') or capture
// (anything else); the rest is the argument list, arguments separated by NUL bytes. An
// accepted list keeps every value in its range, no conflicting pair, and refuses itself
// given twice (the first option repeated); a refusal is one clean line.
#include "app/capture/capture_options.h"
#include "app/cli/cli_args.h"
#include "app/window/window_options.h"
#include "fuzz_checks.h"

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace {

using namespace rotlab;

std::vector<std::string> splitArguments(std::string_view text) {
    std::vector<std::string> args;
    if (text.empty()) return args;
    for (std::size_t start = 0;;) {
        const std::size_t end = text.find('\0', start);
        args.emplace_back(text.substr(start, end == std::string_view::npos ? end : end - start));
        if (end == std::string_view::npos) return args;
        start = end + 1;
    }
}

void check(bool holds, const char* what) {
    if (!holds) fuzz::violated(what);
}

// The list twice over must be refused as a repeat of its first option.
template <class Parse>
void checkDoubledIsARepeat(const std::vector<std::string>& args, Parse parse) {
    if (args.empty()) return;
    std::vector<std::string> doubled = args;
    doubled.insert(doubled.end(), args.begin(), args.end());
    try {
        parse(doubled);
    } catch (const app::UsageError& e) {
        fuzz::checkMessage(e.what());
        check(std::string_view(e.what()).ends_with(": given more than once"), "doubled list: not a repeat");
        return;
    }
    fuzz::violated("an option given twice was accepted");
}

void checkCapture(const std::vector<std::string>& args) {
    const app::CaptureOptions o = app::parseCaptureOptions(args);
    if (o.help) return;
    check(!o.output.empty(), "no output");
    check(o.scale >= app::kMinScale && o.scale <= app::kMaxScale, "--scale out of range");
    check(o.size.width >= 1 && o.size.height >= 1, "--size below 1");
    check(!o.alpha || (*o.alpha >= 0.0 && *o.alpha <= 1.0), "--alpha out of range");
    check(!o.fontSize || (*o.fontSize >= 10.0f && *o.fontSize <= 48.0f), "--font-size out of range");
    check(!o.frames || (*o.frames >= 1 && *o.frames <= 10000), "--frames out of range");
    check(!o.fps || (*o.fps >= app::kMinFps && *o.fps <= app::kMaxFps), "--fps out of range");
    check(!o.loop || (*o.loop >= 0 && *o.loop <= app::kMaxLoop), "--loop out of range");
    check(!o.turns || *o.turns == app::kTurnsSweep || (*o.turns >= 0.0 && *o.turns <= 3.0), "--turns out of range");
    check(!(o.statePath && o.demo), "--state with --demo");
    check(!(o.frames && o.sheet), "--frames with --sheet");
    check(!(o.alpha && o.time), "--alpha with --time");
    check(!(o.keysPath && (o.from || o.to)), "--keys with --from/--to");
    check(!o.fixFlips || o.keysPath, "--fix-flips without --keys");
    check(!(o.frames && o.format == app::OutputFormat::Png && app::isDeviceOrFifo(o.output)),
          "a sequence onto a device or FIFO");
    if (o.from) fuzz::checkUnit(*o.from, "--from");
    if (o.to) fuzz::checkUnit(*o.to, "--to");
    checkDoubledIsARepeat(args, [](const std::vector<std::string>& a) { app::parseCaptureOptions(a); });
}

void checkWindow(const std::vector<std::string>& args) {
    const app::WindowOptions o = app::parseWindowOptions(args);
    check(!(o.statePath && o.demo), "--state with --demo");
    check(!o.fixFlips || o.keysPath, "--fix-flips without --keys");
    check(!o.frames || (*o.frames >= 1 && *o.frames <= 10000), "--frames out of range");
    check(!o.screenshotPath || app::outputFormatOf(*o.screenshotPath) == app::OutputFormat::Png,
          "--screenshot not a PNG");
    checkDoubledIsARepeat(args, [](const std::vector<std::string>& a) { app::parseWindowOptions(a); });
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    if (size == 0) return 0;
    const bool window = data[0] == 'w';
    const std::vector<std::string> args =
        splitArguments(std::string_view(reinterpret_cast<const char*>(data + 1), size - 1));
    try {
        if (window) checkWindow(args);
        else checkCapture(args);
    } catch (const app::UsageError& e) {
        fuzz::checkMessage(e.what());
    } catch (const MathError& e) {
        fuzz::checkMessage(e.what());
    }
    return 0;
}
