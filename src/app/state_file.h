// The state file: AppState as one versioned JSON object, shared by the window (--state,
// --state-out) and capture (the calc work owns the implementation).
//
//   {"version": 1,
//    "keys": {"a": {"t": [x,y,z], "q": [w,x,y,z]}, "b": {...}},
//    "eye": {"t": [...], "q": [...]},
//    "alpha": 0.5, "target": "a"|"b"|"eye", "frame": "object-eye"|"world-eye",
//    "path": "short"|"long", "euler_order": "XYZ",
//    "last_drag": {"v0": [...], "v1": [...], "quat": [w,x,y,z], "mode": "object"|"eye"} | null,
//    "font_size": 18, "show_formulas": false,
//    "card": {"title": "...", "text": "...", "claim": "..."}}   (read, never written)
// Only "version" (1) is required: a missing member keeps the `defaults` value, a present one
// must be well formed, unknown members are ignored. "path" also reads "direct" (PowerPath).
// "card" is a demo's card (app/demo.h): read into AppState::card, not serialized.
#pragma once

#include "ui/app_state.h"

#include <string>

namespace rotlab::app {

// Parses the JSON text; throws UsageError naming the field ("state: keys.a.q: expected 4
// numbers") for anything malformed. Quaternions are normalized; a zero one is an error.
ui::AppState parseState(const std::string& jsonText, const ui::AppState& defaults = {});
// Reads and parses FILE; UsageError names the file when it cannot be read.
ui::AppState loadStateFile(const std::string& path, const ui::AppState& defaults = {});
// The JSON text (17 significant digits).
std::string serializeState(const ui::AppState& state);
// Writes atomically (temporary file + rename); UsageError when the path is unwritable.
void saveStateFile(const std::string& path, const ui::AppState& state);

// Writes `bytes` to `path` atomically: a temporary file in the same folder, then rename.
// Nothing appears at `path` on failure. UsageError naming the path and the reason.
void writeFileAtomically(const std::string& path, const std::string& bytes);

}  // namespace rotlab::app
