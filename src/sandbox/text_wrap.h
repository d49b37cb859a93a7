// Wrapping a line of text at its spaces only, as the panels show numbers: Dear ImGui's own
// wrapping also breaks after '.', ',' and ';', which would split "max 0.99" into "max 0." and
// "99". Pure: the width of a piece of text is the caller's (Dear ImGui's font in the panels).
#pragma once

#include <functional>
#include <string_view>
#include <vector>

namespace rotlab::sandbox {

// The lines of `text` no wider than `room` each, broken only where a run of spaces starts (the
// spaces dropped at the break, a leading indent kept on the first line). A word wider than the
// room alone stays whole on its own line. One line, `text` itself, when it fits.
std::vector<std::string_view> spacedLines(std::string_view text, double room,
                                          const std::function<double(std::string_view)>& width);

}  // namespace rotlab::sandbox
