// The mouse script `rotlab capture --input FILE` replays: one event per line,
//   FRAME BUTTON ACTION X Y [MODS]      e.g.  "3 left move 812 455"
// FRAME the frame it happens in (0, 1, ...; never decreasing), BUTTON left|right|middle,
// ACTION press|move|release, X Y window pixels (origin top-left, y down), and optionally
// MODS, the modifier keys held: shift, ctrl or shift+ctrl (a press with them constrains the
// drag to an axis). Fields are separated by whitespace; `#` starts a comment; blank lines
// are skipped. A five-field line is exactly what it always was.
#pragma once

#include "app/cli/limits.h"
#include "sandbox/frame_input.h"

#include <string>
#include <string_view>
#include <vector>

namespace rotlab::app {


struct ScriptedMouseEvent {
    int frame = 0;
    sandbox::MouseEvent event;
    int line = 0;  // 1-based, for messages
};

// Parses the script text. `sourceName` prefixes messages: UsageError("<sourceName>:<line>:
// <what is wrong>, got '<text>'").
std::vector<ScriptedMouseEvent> parseInputScript(std::string_view text,
                                                 std::string_view sourceName);
// Reads FILE (app/files/bounded_read.h: at most kMaxScriptBytes) and parses it; UsageError naming
// it when it cannot be read or is too large.
std::vector<ScriptedMouseEvent> loadInputScript(const std::string& path);

// The whitespace-separated fields of one line, in order (the scripts' and demos' "input" lines).
std::vector<std::string_view> splitFields(std::string_view line);

}  // namespace rotlab::app
