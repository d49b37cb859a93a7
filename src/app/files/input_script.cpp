// Parsing the capture's mouse script.
#include "app/files/input_script.h"

#include "app/files/bounded_read.h"
#include "app/cli/cli_args.h"

#include <cctype>
#include <charconv>
#include <cmath>

namespace rotlab::app {
namespace {

bool parseWhole(std::string_view text, int& value) {
    const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
    return error == std::errc{} && end == text.data() + text.size();
}

bool parseFinite(std::string_view text, double& value) {
#if defined(__cpp_lib_to_chars)
    const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
    return error == std::errc{} && end == text.data() + text.size() && std::isfinite(value);
#else
    // libc++ 14 (emscripten's, the web build: the demos replay there too) has no
    // floating-point from_chars: cli_args' number parser (strtod with from_chars's rules).
    try {
        value = parseNumber("X", text);
        return true;
    } catch (const UsageError&) {
        return false;
    }
#endif
}

}  // namespace

std::vector<ScriptedMouseEvent> parseInputScript(std::string_view text,
                                                 std::string_view sourceName) {
    std::vector<ScriptedMouseEvent> events;
    int lineNumber = 0;
    std::size_t position = 0;
    while (position <= text.size()) {
        std::size_t end = text.find('\n', position);
        if (end == std::string_view::npos) end = text.size();
        std::string_view line = text.substr(position, end - position);
        position = end + 1;
        ++lineNumber;
        if (const std::size_t hash = line.find('#'); hash != std::string_view::npos) {
            line = line.substr(0, hash);
        }
        const std::vector<std::string_view> fields = splitFields(line);
        if (fields.empty()) continue;
        const std::string where = std::string(sourceName) + ":" + std::to_string(lineNumber) + ": ";
        auto fail = [&](const std::string& what, std::string_view got) {
            throw UsageError(where + what + ", got '" + std::string(got) + "'");
        };
        if (fields.size() != 5 && fields.size() != 6) {
            const std::size_t first = line.find_first_not_of(" \t\r");
            const std::size_t last = line.find_last_not_of(" \t\r");
            fail("expected 5 fields FRAME BUTTON ACTION X Y (and optional MODS)",
                 line.substr(first, last - first + 1));
        }
        ScriptedMouseEvent scripted;
        scripted.line = lineNumber;
        if (!parseWhole(fields[0], scripted.frame) || scripted.frame < 0 ||
            scripted.frame > kMaxScriptFrame) {
            fail("FRAME must be a whole number in 0.." + std::to_string(kMaxScriptFrame),
                 fields[0]);
        }
        if (!events.empty() && scripted.frame < events.back().frame) {
            fail("FRAME must not decrease (previous event is in frame " +
                     std::to_string(events.back().frame) + ")",
                 fields[0]);
        }
        if (fields[1] == "left") {
            scripted.event.button = 0;
        } else if (fields[1] == "right") {
            scripted.event.button = 1;
        } else if (fields[1] == "middle") {
            scripted.event.button = 2;
        } else {
            fail("BUTTON must be left, right or middle", fields[1]);
        }
        if (fields[2] == "press") {
            scripted.event.kind = sandbox::MouseEvent::Kind::Press;
        } else if (fields[2] == "move") {
            scripted.event.kind = sandbox::MouseEvent::Kind::Move;
        } else if (fields[2] == "release") {
            scripted.event.kind = sandbox::MouseEvent::Kind::Release;
        } else {
            fail("ACTION must be press, move or release", fields[2]);
        }
        if (!parseFinite(fields[3], scripted.event.position.x)) fail("X must be a number", fields[3]);
        if (!parseFinite(fields[4], scripted.event.position.y)) fail("Y must be a number", fields[4]);
        if (fields.size() == 6) {
            if (fields[5] == "shift" || fields[5] == "shift+ctrl" || fields[5] == "ctrl+shift") {
                scripted.event.shift = true;
            }
            if (fields[5] == "ctrl" || fields[5] == "shift+ctrl" || fields[5] == "ctrl+shift") {
                scripted.event.ctrl = true;
            }
            if (!scripted.event.shift && !scripted.event.ctrl) {
                fail("MODS must be shift, ctrl or shift+ctrl", fields[5]);
            }
        }
        events.push_back(scripted);
    }
    return events;
}

std::vector<ScriptedMouseEvent> loadInputScript(const std::string& path) {
    const std::string text =
        readFileBounded(path, kMaxScriptBytes, "--input " + quotedForMessage(path), "a script");
    return parseInputScript(text, "--input " + path);
}

std::vector<std::string_view> splitFields(std::string_view line) {
    std::vector<std::string_view> fields;
    std::size_t i = 0;
    while (i < line.size()) {
        while (i < line.size() && std::isspace(static_cast<unsigned char>(line[i]))) ++i;
        const std::size_t start = i;
        while (i < line.size() && !std::isspace(static_cast<unsigned char>(line[i]))) ++i;
        if (i > start) fields.push_back(line.substr(start, i - start));
    }
    return fields;
}

}  // namespace rotlab::app
