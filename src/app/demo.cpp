// Demos: read (built in or from a file), parsed by the state codec, the drag replayed.
#include "app/demo.h"

#include "app/cli_args.h"
#include "app/demo_sources.h"
#include "app/state_file.h"
#include "ui/frame.h"
#include "ui/layout.h"

#include <nlohmann/json.hpp>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>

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

// "input": an array of strings, each one line of the input script, joined for its parser
// (so its messages say "input:3" for the third string).
std::vector<ScriptedMouseEvent> readInput(const json& input, const std::string& sourceName) {
    if (input.is_null()) return {};  // absent
    const std::string field = sourceName + ": input";
    if (!input.is_array()) {
        throw UsageError(field + ": expected an array of strings, one event each");
    }
    std::string script;
    for (std::size_t i = 0; i < input.size(); ++i) {
        const json& line = input[i];
        if (!line.is_string()) {
            throw UsageError(field + ":" + std::to_string(i + 1) + ": expected a string, got " +
                             std::string(line.type_name()));
        }
        const std::string text = line.get<std::string>();
        if (text.find('\n') != std::string::npos) {
            throw UsageError(field + ":" + std::to_string(i + 1) + ": one event per string");
        }
        script += text + "\n";
    }
    return parseInputScript(script, field);
}

// The events, frame by frame, through ui::applyInput in the reference window (dt = 0: no
// playback); a button still down at the end is released where it is.
void replay(ui::AppState& state, const std::vector<ScriptedMouseEvent>& script) {
    if (script.empty()) return;
    state.inspector = ui::InspectorVisibility::Shown;
    ui::FrameInput input;
    input.dtSeconds = 0.0;
    input.windowSize = kDemoWindowSize;
    for (std::size_t i = 0; i < script.size();) {
        input.mouse.clear();
        const int frame = script[i].frame;
        for (; i < script.size() && script[i].frame == frame; ++i)
            input.mouse.push_back(script[i].event);
        ui::applyInput(state, input);
    }
    if (state.drag) {
        ui::MouseEvent release;
        release.kind = ui::MouseEvent::Kind::Release;
        release.button = 0;
        input.mouse = {release};
        ui::applyInput(state, input);
    }
}

std::string readFile(const std::string& path, const std::string& sourceName) {
    std::error_code ec;
    if (std::filesystem::is_directory(path, ec)) throw UsageError(sourceName + ": is a directory");
    std::ifstream in(path, std::ios::binary);
    if (!in) throw UsageError("cannot read " + sourceName + ": " + std::strerror(errno));
    std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    if (in.bad()) throw UsageError("cannot read " + sourceName + ": " + std::strerror(errno));
    return text;
}

}  // namespace

std::vector<DemoInfo> listDemos() {
    std::vector<DemoInfo> demos;
    for (const EmbeddedDemo& d : embeddedDemos()) {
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
    // "input" is the demo's own member, not the state's: the state codec sees the text without
    // it (text that is not a JSON object goes to it as it is, for its own message).
    json root = json::parse(jsonText, nullptr, /*allow_exceptions=*/false);
    const bool object = root.is_object();
    const json input = object && root.contains("input") ? root["input"] : json();
    if (object) root.erase("input");
    try {
        demo.state = parseState(object ? root.dump() : jsonText, ui::AppState{});
    } catch (const UsageError& e) {
        rethrowNamed(e, sourceName);
    }
    if (!demo.state.card) throw UsageError(sourceName + ": card: missing (a demo needs a card)");
    replay(demo.state, readInput(input, sourceName));
    demo.state.demo = name;
    demo.state.playback.playing = false;
    return demo;
}

Demo loadDemo(const std::string& nameOrPath) {
    if (isDemoPath(nameOrPath)) {
        const std::string sourceName = "demo file " + quotedForMessage(nameOrPath);
        return parseDemo(readFile(nameOrPath, sourceName), nameOrPath, sourceName);
    }
    for (const EmbeddedDemo& d : embeddedDemos()) {
        if (d.name == nameOrPath) {
            return parseDemo(
                std::string(d.text), nameOrPath,
                "demo " + quotedForMessage(nameOrPath) + " (demos/" + nameOrPath + ".json)");
        }
    }
    throw UsageError("unknown demo " + quotedForMessage(nameOrPath) +
                     " (rotlab --list-demos lists them; a file needs a '/' or .json)");
}

ui::DemoLibrary demoLibrary() {
    ui::DemoLibrary library;
    for (const DemoInfo& d : listDemos()) library.entries.push_back({d.name, d.title});
    library.load = [](const std::string& name, const ui::AppState& current) {
        ui::AppState state = loadDemo(name).state;
        state.fontSize = current.fontSize;
        state.inspector = current.inspector;
        state.showHelp = current.showHelp;
        return state;
    };
    return library;
}

}  // namespace rotlab::app
