// Captions: one line of host-given text drawn over the frame (`rotlab capture --caption`, the
// contact sheet's α labels) with the frame's own fonts, so there is one text renderer.
#pragma once

#include "math/arcball.h"  // Vec2
#include "sandbox/frame_input.h"  // Caption

#include <string>
#include <vector>

struct ImFont;

namespace rotlab::ui {

// The box's size for `text` in `font`: (text width + 2m, line height + 2m), m = round(0.3·size).
Vec2 captionBoxSize(const ImFont& font, const std::string& text);

// Draws every caption on Dear ImGui's foreground draw list (over the panels and the panes),
// box corners and text on whole pixels. Between ImGui::NewFrame and ImGui::Render.
void drawCaptions(const std::vector<sandbox::Caption>& captions, ImFont& font);

}  // namespace rotlab::ui
