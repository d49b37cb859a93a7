// The state file: AppState as one versioned JSON object, shared by the window (--state,
// --state-out) and capture: the codec and its versions.
//
//   {"version": 3,
//    "keys": [{"t": [x,y,z], "q": [w,x,y,z]}, …]   (2 … sandbox::kMaxKeys keys, at times 0 … N−1),
//    "key_times": [0, 0.033, …] (optional: the keys' times in seconds, one per key, from 0),
//    "eye": {"t": [...], "q": [...]},
//    "time": 0.5 (T ∈ [0, N−1], or [0, the last key_time]), "target": "key"|"eye", "selected": 1 (the key, 0 … N−1),
//    "scheme": "slerp"|"catmull-rom"|"squad" (math/spline.h; read in version 1 too),
//    "frame": "object-eye"|"world-eye",
//    "path": "short"|"long", "euler_order": "XYZ" (any of the 12 orders),
//    "euler_extrinsic": false (optional: true for turns about the fixed axes),
//    "last_drag": {"v0": [...], "v1": [...], "quat": [w,x,y,z], "mode": "object"|"eye"} | null,
//    "font_size": 18, "show_formulas": false,
//    "card": {"title": "...", "text": "...", "claim": "..."}}   (read, never written)
//    (optional, written only when not the default: "drag_style", "constraint_axes",
//    "constraint_pick", "s3_view", "euler_turns": 0 … 3 — the Euler pane's 1-by-1 turns shown
//    at that step; absent or null: hidden)
// Only "version" is required: a missing member keeps the `defaults` value (time and selected
// clamped into the keys' range), a present one must be well formed, unknown members are
// ignored. "path" also reads "direct" (PowerPath).
// Version 1 (still read, as two keys): "keys": {"a": Rbt, "b": Rbt}, "alpha" ∈ [0, 1] for
// "time", "target": "a"|"b"|"eye" (a: key 0 selected, b: key 1).
// Versioning: a member added as optional, with a default that means what older files meant,
// keeps version 1 (older files load unchanged, and older rotlabs read newer files, ignoring
// what they do not know; tests/app/data has such a file). A change that old readers would
// misread is a new version: the list of keys and "time" is version 2; "key_times" (which a
// version 2 reader would ignore, putting the keys at 0 … N−1) is version 3. Versions 1 and 2
// still read (tests/app/data has a file of each).
// "card" is a demo's card (app/files/demo.h): read into AppState::card, not serialized.
#pragma once

#include "sandbox/app_state.h"

#include <cstddef>
#include <string>

namespace rotlab::app {

// The state's ranges, checked at load (the names are the JSON members):
// A state file or a pasted state: room for kMaxKeys keys and their times at 17 digits (at
// most about 210 bytes a key; tests/app/files/state_file_test.cpp checks the bound).
inline constexpr std::size_t kMaxStateBytes = std::size_t{32} << 20;
// Arrays and objects nested in a state's text at most (the depth 1 MiB could hold; a state
// itself is 4 deep): memory for the nesting stays what a 1 MiB text would need.
inline constexpr std::size_t kMaxStateDepth = std::size_t{1} << 19;
inline constexpr double kMinStateFontSize = 10.0;       // font_size, as --font-size and the
inline constexpr double kMaxStateFontSize = 48.0;       //   window's +/- (ui kMin/kMaxFontSize)
inline constexpr double kMaxStateTranslation = 1e6;     // |each coordinate| of keys.*.t, eye.t
// A card's strings, in bytes: each is drawn as one text item, and Dear ImGui writes one item
// as one run of vertices with 16-bit indices (4 a glyph: at most 16,383 glyphs), whatever
// the renderer's vertex offsets; together they keep the card's window within 65,535 too.
inline constexpr std::size_t kMaxCardTitleBytes = 256;   // card.title
inline constexpr std::size_t kMaxCardTextBytes = 4096;   // card.text
inline constexpr std::size_t kMaxCardClaimBytes = 1024;  // card.claim
// keys: 2 … sandbox::kMaxKeys (sandbox::kMinKeys, kMaxKeys; kMaxStateBytes holds that many at
// 17 digits); key_times (version 3): null or one per key, 0 first, strictly
// increasing; time ∈ [0, N−1] or [0, the last key time] (version 1's alpha ∈ [0, 1], as
// --alpha); selected a whole number in [0, N−1]; quaternions non-zero (normalized);
// last_drag.v0/v1 non-zero (normalized); every number finite; at most kMaxStateDepth levels
// of nesting; no member given twice in one object (refused naming it: "state: version: given twice").

// Parses the JSON text and validates the whole state (one place for --state, the window's
// Ctrl+V and any other way a state comes in); throws UsageError naming the field ("state: keys.a.q: expected 4
// numbers") for anything malformed. Quaternions are normalized; a zero one is an error.
sandbox::AppState parseState(const std::string& jsonText, const sandbox::AppState& defaults = {});
// parseState, handing back also the top-level member `name` the state itself ignores, as JSON
// text ("" when absent): a demo's "input" (app/files/demo.h), read from the same one parse.
sandbox::AppState parseStateWithMember(const std::string& jsonText, const sandbox::AppState& defaults,
                                  const char* name, std::string& memberJson);
// Reads FILE (app/files/bounded_read.h: at most kMaxStateBytes) and parses it; UsageError names the
// file when it cannot be read or is too large.
sandbox::AppState loadStateFile(const std::string& path, const sandbox::AppState& defaults = {});
// The JSON text (17 significant digits).
std::string serializeState(const sandbox::AppState& state);
// A state file's bytes: serializeState(state) and a newline (what --state-out writes).
std::string stateFileText(const sandbox::AppState& state);
// Writes stateFileText to `path` atomically (app/files/output_files.h writeFileAtomically);
// UsageError when the path is unwritable.
void saveStateFile(const std::string& path, const sandbox::AppState& state);

}  // namespace rotlab::app
