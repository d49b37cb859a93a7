// The link is the state: a page address's fragment `#state=` + encodeURIComponent(state JSON),
// the JSON being the state file's (app/files/state_file.h: parseState, serializeState), and with
// `&pane=NAME` when one pane fills the page (UI-only, so beside the state, not in it). Pure
// string work, no browser: the web host (app/hosts/host_web.cpp) reads and writes location.hash with
// it, and the native tests check it.
#pragma once

#include "sandbox/app_state.h"

#include <functional>
#include <optional>
#include <string>
#include <string_view>

namespace rotlab::app {

inline constexpr std::string_view kStateLinkPrefix = "#state=";
// `#demo=NAME`: the page opens the built-in demo NAME (encodeURIComponent), its card shown.
inline constexpr std::string_view kDemoLinkPrefix = "#demo=";
// A fragment is `#` + `name=value` parts joined by `&` (each value encodeURIComponent'd, the
// parts in any order): state=, demo= (not both) and pane=, each at most once.
//   pane=matrix|euler|quat|s3   that pane alone fills the page (AppState::soloPane, shownPane;
//                               s3: the quaternion pane showing the S³ view), as capture's --pane

// JavaScript's encodeURIComponent over UTF-8 bytes: A–Z a–z 0–9 - _ . ! ~ * ' ( ) stay, every
// other byte becomes %XX (upper-case hex).
std::string encodeUriComponent(std::string_view text);
// The inverse: %XX → byte, everything else as is; nullopt when a % is not followed by two hex
// digits (a truncated link) or the bytes are not UTF-8 (what decodeURIComponent rejects).
std::optional<std::string> decodeUriComponent(std::string_view text);

// The pane= value for a state showing one pane alone (matrix, euler, quat or s3), or empty
// when it shows every pane (soloPane false).
std::string_view linkPaneName(const sandbox::AppState& state);

// "#state=" + encodeUriComponent(serializeState(state)), then "&pane=" + linkPaneName(state)
// when the state shows one pane alone.
std::string stateLinkHash(const sandbox::AppState& state);

// The longest address fragment the page writes (Chromium keeps addresses up to 2 MiB): past it
// a state, a recording's thousands of keys, stays out of the address.
inline constexpr std::size_t kMaxLinkBytes = std::size_t{1} << 20;
// stateLinkHash(state) when it is at most `maxBytes` long, else nullopt; a state whose keys alone
// could not fit (27 bytes a key at the least) is not serialized at all.
std::optional<std::string> stateLinkHashWithin(const sandbox::AppState& state, std::size_t maxBytes = kMaxLinkBytes);

struct LinkedState {
    sandbox::AppState state;
    // Empty when the hash was empty or read; otherwise one line for the page saying what was
    // wrong and that the default state is shown.
    std::string message;
};
// A demo for a link: the whole state of the demo named, or a std::exception whose what() is
// one line (the web page passes app::loadDemo's built-in demos; app/files/demo.h).
using LinkDemoLoader = std::function<sandbox::AppState(const std::string& name)>;
// The state a page address's fragment `hash` (location.hash, with its '#') starts from:
//   ""  or "#"             → `defaults`, no message
//   state= + encoded       → parseState(decoded, defaults)
//   demo= + encoded        → loadDemo(decoded)
//   pane= + NAME           → that state with soloPane = true, shownPane (and showS3) as NAME
//   anything else (a part that is not state=, demo= or pane=, one given twice, state= with
//   demo=, an unknown pane), a bad escape, a state parseState rejects or a demo loadDemo
//   refuses (or no loader) → `defaults` and the first problem's message: nothing of the link.
LinkedState stateFromLinkHash(std::string_view hash, const sandbox::AppState& defaults = {},
                              const LinkDemoLoader& loadDemo = {});

}  // namespace rotlab::app
