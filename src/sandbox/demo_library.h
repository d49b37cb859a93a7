// The Demos menu's contract between ui/ and the hosts: the demo files belong to the app layer
// (app/files/demo.h), which ui/ must not include, so the host hands down the list and a loader, the
// way it hands down sandbox::StateCodec. The pure helpers below step through the menu's order.
#pragma once

#include "sandbox/app_state.h"

#include <cstddef>
#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace rotlab::sandbox {

struct DemoMenuEntry {
    std::string name;   // what `rotlab --demo` takes
    std::string title;  // what the menu shows
};

struct DemoLibrary {
    std::vector<DemoMenuEntry> entries;  // the menu's order
    // The whole state of demo `name` (its card set), keeping the presenter's settings from
    // `current`; throws a std::exception whose what() is one line.
    std::function<AppState(const std::string& name, const AppState& current)> load;
    // Set by a host that opens key files from a file picker (the web page): the Demos menu's
    // "Open keys…" calls it; the host then loads the chosen file into the state. Unset, no
    // such item (the window and capture take --keys FILE).
    std::function<void()> openKeys;
};

// The entry `step` places after `current` in the menu (step < 0: before), clamped to the
// menu's ends; from a demo not in the menu (or none), Right starts at the first and Left at the
// last. nullopt when the menu is empty or the step stays where it is.
std::optional<std::size_t> steppedDemo(const std::vector<DemoMenuEntry>& entries,
                                       const std::string& current, int step);

// Loads demo `name` into `state`; a failure leaves the state and says why in statusMessage.
void openDemo(AppState& state, const DemoLibrary& demos, const std::string& name);
// Restart: the open demo (state.demo) loaded again from its start, keys, α, input replayed
// and card (openDemo); false, and nothing changed, when no demo is open. (The inspector's
// Reset, the sandbox's default keys, is another thing.)
bool restartDemo(AppState& state, const DemoLibrary& demos);
// The Demos menu's label for `entry`: "● title" for the open demo (state.demo), else the title
// indented as far, so the mark is the difference.
std::string demoMenuLabel(const DemoMenuEntry& entry, const AppState& state);
// A card's text as drawn: every decimal point between two digits becomes U+2024 (one dot
// leader, the same dot), which Dear ImGui's word wrap does not break after; "0.840 sr" then
// wraps before or after the number, never inside it.
std::string cardTextKeepingNumbersWhole(std::string_view text);

}  // namespace rotlab::sandbox
