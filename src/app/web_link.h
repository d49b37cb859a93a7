// The link is the state: a page address's fragment `#state=` + encodeURIComponent(state JSON),
// the JSON being the state file's (app/state_file.h: parseState, serializeState). Pure string
// work, no browser: the web host (app/host_web.cpp) reads and writes location.hash with it,
// and the native tests check it.
#pragma once

#include "ui/app_state.h"

#include <functional>
#include <optional>
#include <string>
#include <string_view>

namespace rotlab::app {

inline constexpr std::string_view kStateLinkPrefix = "#state=";
// `#demo=NAME`: the page opens the built-in demo NAME (encodeURIComponent), its card shown.
inline constexpr std::string_view kDemoLinkPrefix = "#demo=";

// JavaScript's encodeURIComponent over UTF-8 bytes: A–Z a–z 0–9 - _ . ! ~ * ' ( ) stay, every
// other byte becomes %XX (upper-case hex).
std::string encodeUriComponent(std::string_view text);
// The inverse: %XX → byte, everything else as is; nullopt when a % is not followed by two hex
// digits (a truncated link) or the bytes are not UTF-8 (what decodeURIComponent rejects).
std::optional<std::string> decodeUriComponent(std::string_view text);

// "#state=" + encodeUriComponent(serializeState(state)).
std::string stateLinkHash(const ui::AppState& state);

struct LinkedState {
    ui::AppState state;
    // Empty when the hash was empty or read; otherwise one line for the page saying what was
    // wrong and that the default state is shown.
    std::string message;
};
// A demo for a link: the whole state of the demo named, or a std::exception whose what() is
// one line (the web page passes app::loadDemo's built-in demos; app/demo.h).
using LinkDemoLoader = std::function<ui::AppState(const std::string& name)>;
// The state a page address's fragment `hash` (location.hash, with its '#') starts from:
//   ""  or "#"             → `defaults`, no message
//   "#state=" + encoded    → parseState(decoded, defaults)
//   "#demo=" + encoded     → loadDemo(decoded)
//   anything else, a bad escape, a state parseState rejects or a demo loadDemo refuses (or no
//   loader) → `defaults` and the message.
LinkedState stateFromLinkHash(std::string_view hash, const ui::AppState& defaults = {},
                              const LinkDemoLoader& loadDemo = {});

}  // namespace rotlab::app
