// Captions: one line of host-given text drawn over the frame (`rotlab capture --caption`, the
// contact sheet's α labels) with the frame's own fonts, so there is one text renderer.
#pragma once

#include "math/arcball.h"  // Vec2

#include <string>
#include <vector>

struct ImFont;

namespace rotlab::ui {

// Light text on a dark box. `position` (window pixels) is the box's corner that `corner`
// names: the box is the text's size plus a margin of 0.3 font sizes on each side.
struct Caption {
    enum class Corner { TopLeft, TopRight, BottomLeft, BottomRight };
    std::string text;  // UTF-8, one line
    Vec2 position{0.0};
    Corner corner = Corner::TopLeft;
};

// The box's size for `text` in `font`: (text width + 2m, line height + 2m), m = round(0.3·size).
Vec2 captionBoxSize(const ImFont& font, const std::string& text);

// Draws every caption on Dear ImGui's foreground draw list (over the panels and the panes),
// box corners and text on whole pixels. Between ImGui::NewFrame and ImGui::Render.
void drawCaptions(const std::vector<Caption>& captions, ImFont& font);

}  // namespace rotlab::ui
