// Demos: read (built in or from a file), parsed by the state codec, the drag replayed.
#include "app/files/demo.h"

#include "app/files/bounded_read.h"
#include "app/cli/cli_args.h"
#include "app/files/demo_sources.h"
#include "app/files/input_script.h"
#include "app/files/state_file.h"
#include "sandbox/frame_input.h"
#include "sandbox/input.h"
#include "sandbox/layout.h"
#include "sandbox/pane_view.h"
#include "sandbox/s3_view.h"

#include <nlohmann/json.hpp>

#include <cctype>
#include <charconv>
#include <cmath>
#include <optional>
#include <utility>

namespace rotlab::app {
namespace {

using nlohmann::json;

// parseState's message names "state"; a demo's names the demo: "state: card: ..." becomes
// "demo file 'x.json': card: ...". The field and the reason stay the state codec's own.
[[noreturn]] void rethrowNamed(const UsageError& e, const std::string& sourceName) {
    constexpr std::string_view kPrefix = "state: ";
    const std::string_view what = e.what();
    if (what.starts_with(kPrefix)) {
        throw UsageError(sourceName + ": " + std::string(what.substr(kPrefix.size())));
    }
    throw UsageError(sourceName + ": " + std::string(what));
}

// One event of a demo's "input": the script's event and, in the circle form, the pane whose
// arcball circle it is measured from and its offset in radii (x right, y up).
struct DemoEvent {
    ScriptedMouseEvent scripted;
    std::optional<sandbox::PaneKind> pane;  // nullopt: pixels of the reference window
    Vec2 offset{0.0};
};

constexpr std::pair<std::string_view, sandbox::PaneKind> kPaneNames[] = {
    {"matrix", sandbox::PaneKind::MatrixLerp}, {"euler", sandbox::PaneKind::EulerLerp}, {"quat", sandbox::PaneKind::QuatPower}};

std::optional<sandbox::PaneKind> paneNamed(std::string_view name) {
    for (const auto& [n, pane] : kPaneNames)
        if (n == name) return pane;
    return std::nullopt;
}

// A circle-form offset: a finite number within ±kMaxDemoOffsetRadii.
bool parseOffset(std::string_view text, double& value) {
#if defined(__cpp_lib_to_chars)
    const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
    if (error != std::errc{} || end != text.data() + text.size()) return false;
#else
    // libc++ 14 (the web build) has no floating-point from_chars: cli_args' parser.
    try {
        value = parseNumber("X", text);
    } catch (const UsageError&) {
        return false;
    }
#endif
    return std::isfinite(value) && std::abs(value) <= kMaxDemoOffsetRadii;
}

// "input": an array of strings, each one event (app/files/demo.h: the circle form
// "FRAME BUTTON ACTION PANE X Y [MODS]", or the script's pixel form), joined for the input
// script's parser (so its messages say "input:3" for the third string). A circle-form line
// goes to it with its pane and offset read here and 0 0 in their place.
std::vector<DemoEvent> readInput(const json& input, const std::string& sourceName) {
    if (input.is_null()) return {};  // absent
    const std::string field = sourceName + ": input";
    if (!input.is_array()) {
        throw UsageError(field + ": expected an array of strings, one event each");
    }
    std::string script;
    std::vector<std::optional<std::pair<sandbox::PaneKind, Vec2>>> circleForm(input.size() + 1);
    for (std::size_t i = 0; i < input.size(); ++i) {
        const json& line = input[i];
        const std::string where = field + ":" + std::to_string(i + 1) + ": ";
        if (!line.is_string()) {
            throw UsageError(where + "expected a string, got " + std::string(line.type_name()));
        }
        std::string text = line.get<std::string>();
        if (text.find('\n') != std::string::npos) throw UsageError(where + "one event per string");
        const std::vector<std::string_view> fields =
            splitFields(std::string_view(text).substr(0, text.find('#')));
        if (fields.size() >= 4 && paneNamed(fields[3])) {
            if (fields.size() != 6 && fields.size() != 7) {
                throw UsageError(where + "expected FRAME BUTTON ACTION PANE X Y (and optional MODS), got '" +
                                 text + "'");
            }
            Vec2 offset{0.0};
            if (!parseOffset(fields[4], offset.x))
                throw UsageError(where + "X must be a number of radii in [-100, 100], got '" + std::string(fields[4]) + "'");
            if (!parseOffset(fields[5], offset.y))
                throw UsageError(where + "Y must be a number of radii in [-100, 100], got '" + std::string(fields[5]) + "'");
            circleForm[i + 1] = std::pair{*paneNamed(fields[3]), offset};
            std::string rewritten = std::string(fields[0]) + " " + std::string(fields[1]) + " " +
                                    std::string(fields[2]) + " 0 0";
            if (fields.size() == 7) rewritten += " " + std::string(fields[6]);
            text = rewritten;
        }
        script += text + "\n";
    }
    std::vector<DemoEvent> events;
    for (const ScriptedMouseEvent& scripted : parseInputScript(script, field)) {
        DemoEvent event{scripted, std::nullopt, {}};
        if (const auto& circle = circleForm[static_cast<std::size_t>(scripted.line)]) {
            event.pane = circle->first;
            event.offset = circle->second;
        }
        events.push_back(event);
    }
    return events;
}

// The circle a circle-form event in `pane` is measured from: the drag's own (fixed at its
// press) while one runs in that pane, else the pane's arcball circle now (the S³ view's ball
// in the quaternion pane when it is shown).
std::optional<ScreenCircle> replayCircle(const sandbox::AppState& state, const sandbox::Layout& layout,
                                         sandbox::PaneKind pane) {
    const Viewport& viewport = layout.panes[sandbox::paneIndex(pane)];
    const bool s3 = state.showS3 && pane == sandbox::PaneKind::QuatPower;
    if (s3) return state.s3Drag ? state.s3Drag->circle() : sandbox::s3Circle(viewport, state.fontSize);
    if (state.drag && state.drag->pane == pane) return state.drag->arcball.circle();
    return sandbox::arcballCircle(state, viewport);
}

// The events one by one through sandbox::applyInput in the reference window (dt = 0: no
// playback), a circle-form event placed at centre + r (X, −Y) of its circle just before it is
// applied; a button still down at the end is released where it is.
void replay(sandbox::AppState& state, const std::vector<DemoEvent>& script, const std::string& sourceName) {
    if (script.empty()) return;
    state.inspector = sandbox::InspectorVisibility::Shown;
    sandbox::FrameInput input;
    input.dtSeconds = 0.0;
    input.windowSize = kDemoWindowSize;
    for (const DemoEvent& e : script) {
        sandbox::MouseEvent event = e.scripted.event;
        // The frame's layout for this state (its keys too: more than two show the timeline),
        // for the circle an event is measured from and for the press it then is.
        const sandbox::Layout layout = sandbox::frameLayout(state, input);
        if (e.pane) {
            const std::optional<ScreenCircle> circle = replayCircle(state, layout, *e.pane);
            if (!circle || !(circle->radius > 0.0)) {
                throw UsageError(sourceName + ": input:" + std::to_string(e.scripted.line) +
                                 ": the pane's arcball sphere is behind the eye");
            }
            event.position = {circle->center.x + circle->radius * e.offset.x,
                              circle->center.y - circle->radius * e.offset.y};
        }
        input.mouse = {event};
        sandbox::applyInput(state, input, layout);
    }
    if (state.drag || state.s3Drag) {
        sandbox::MouseEvent release;
        release.kind = sandbox::MouseEvent::Kind::Release;
        release.button = 0;
        input.mouse = {release};
        sandbox::applyInput(state, input);
    }
}

}  // namespace

std::vector<DemoInfo> listDemos() {
    std::vector<DemoInfo> demos;
    for (const EmbeddedText& d : embeddedDemos()) {
        const std::string name(d.name);
        demos.push_back(
            {name, parseDemo(std::string(d.text), name, "demo " + quotedForMessage(name))
                       .state.card->title});
    }
    return demos;
}

bool isDemoPath(std::string_view nameOrPath) {
    return nameOrPath.find('/') != std::string_view::npos || nameOrPath.ends_with(".json");
}

Demo parseDemo(const std::string& jsonText, const std::string& name,
               const std::string& sourceName) {
    Demo demo;
    demo.name = name;
    // The state codec reads the text as it is (its size, every member once); "input" is the
    // demo's own member, which the state ignores and hands back.
    std::string inputJson;
    try {
        demo.state = parseStateWithMember(jsonText, sandbox::AppState{}, "input", inputJson);
    } catch (const UsageError& e) {
        rethrowNamed(e, sourceName);
    }
    const json input = inputJson.empty() ? json() : json::parse(inputJson);
    if (!demo.state.card) throw UsageError(sourceName + ": card: missing (a demo needs a card)");
    replay(demo.state, readInput(input, sourceName), sourceName);
    demo.state.demo = name;
    demo.state.playback.playing = false;
    return demo;
}

Demo loadDemo(const std::string& nameOrPath) {
    if (isDemoPath(nameOrPath)) {
        const std::string sourceName = "demo file " + quotedForMessage(nameOrPath);
        return parseDemo(readFileBounded(nameOrPath, kMaxDemoBytes, sourceName, "a demo file"),
                         nameOrPath, sourceName);
    }
    for (const EmbeddedText& d : embeddedDemos()) {
        if (d.name == nameOrPath) {
            return parseDemo(
                std::string(d.text), nameOrPath,
                "demo " + quotedForMessage(nameOrPath) + " (demos/" + nameOrPath + ".json)");
        }
    }
    throw UsageError("unknown demo " + quotedForMessage(nameOrPath) +
                     " (rotlab --list-demos lists them; a file needs a '/' or .json)");
}

sandbox::DemoLibrary demoLibrary() {
    sandbox::DemoLibrary library;
    for (const DemoInfo& d : listDemos()) library.entries.push_back({d.name, d.title});
    library.load = [](const std::string& name, const sandbox::AppState& current) {
        sandbox::AppState state = loadDemo(name).state;
        state.fontSize = current.fontSize;
        state.inspector = current.inspector;
        state.showHelp = current.showHelp;
        return state;
    };
    return library;
}

}  // namespace rotlab::app
