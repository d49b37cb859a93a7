// Demos: the lessons a lecturer opens in one click. Each is one readable JSON file under
// demos/, listed in menu order in demos/demos.txt and embedded into the binary at build time
// (src/embed_text.cmake), so `--demo NAME` works from any folder with no files beside it.
//
// A demo file is a state file (app/files/state_file.h, with its own "version") carrying a "card"
// (title, text, claim) and, optionally, "input": the pointer events of a replayed drag, one
// event per string, measured from a pane's arcball circle (the circle form):
//   "input": ["0 left press quat -0.95 0.02", "1 left move quat -0.7 0.03", ...]
//   FRAME BUTTON ACTION PANE X Y [MODS]   PANE matrix|euler|quat; X, Y the pointer's offset
//   from the circle's centre in units of its radius, x right, y up (the arcball's own lift:
//   v = (X, Y, √(1 − X² − Y²)) inside), so a layout change (a taller toolbar, another font)
//   leaves the replay as it was. The circle is the drag's own from its press on (the S³
//   ball's in the quaternion pane while the S³ view is shown). FRAME, BUTTON, ACTION and MODS
//   are the input script's (app/files/input_script.h). A line in the script's pixel form
//   ("0 left press 896 390") is still read, in pixels of the reference window kDemoWindowSize
//   at the demo's font size with the inspector shown, but it moves with the layout.
// The loader replays the events with sandbox::applyInput in that window and releases the button at
// the end, so the demo's state (the keys, the eye, last_drag) is the same whatever window
// later shows it.
//
// Any host calls loadDemo: the window (--demo, the Demos menu), capture (--demo) and the web
// page (#demo=NAME). A bad member is the state file's own one-line error naming the demo.
#pragma once

#include "app/files/input_script.h"
#include "app/files/state_file.h"
#include "sandbox/app_state.h"
#include "sandbox/demo_library.h"

#include <string>
#include <string_view>
#include <vector>

namespace rotlab::app {

inline constexpr Vec2 kDemoWindowSize{1600.0, 900.0};
// A demo file is a state file of a lesson: at most 1 MiB, checked on its raw bytes (its
// "input" included, so no demo file can hold a script past kMaxScriptBytes either).
inline constexpr std::size_t kMaxDemoBytes = std::size_t{1} << 20;
// A circle-form offset is at most this many radii from the centre.
inline constexpr double kMaxDemoOffsetRadii = 100.0;

struct DemoInfo {
    std::string name;   // "matrix-squash": what --demo takes
    std::string title;  // the card's title
};

struct Demo {
    std::string name;    // the built-in name, or the path as given
    sandbox::AppState state;  // the whole state: card set, input replayed, state.demo = name
};

// The built-in demos in menu order (demos/demos.txt).
std::vector<DemoInfo> listDemos();

// A path rather than a built-in name: it contains '/' or ends in ".json".
bool isDemoPath(std::string_view nameOrPath);

// The demo NAME (built in) or the demo file at a path (read by app/files/bounded_read.h, at most
// kMaxDemoBytes). UsageError, one line: "unknown demo 'x' (rotlab --list-demos lists them)",
// "cannot read demo file 'x': ...", "demo file 'x': too large (...)", or the state
// file's own error naming it: "demo file 'x.json': card.title: expected a string, got a
// number". A demo must have a card.
Demo loadDemo(const std::string& nameOrPath);

// The demo in `jsonText`; `sourceName` names it in messages ("demo file 'x.json'").
Demo parseDemo(const std::string& jsonText, const std::string& name, const std::string& sourceName);

// The Demos menu for ui::Frame: listDemos() and a loader that keeps the presenter's settings
// (font size, inspector, help) from the current state.
sandbox::DemoLibrary demoLibrary();

}  // namespace rotlab::app
