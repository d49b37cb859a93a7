// Captions over the frame: a dark box and light text on Dear ImGui's foreground draw list.
#include "ui/caption.h"

#include <imgui.h>

#include <cfloat>
#include <cmath>

namespace rotlab::ui {
namespace {

constexpr ImU32 kBoxColor = IM_COL32(12, 12, 16, 255);
constexpr ImU32 kTextColor = IM_COL32(255, 214, 64, 255);
constexpr float kMarginScale = 0.3f;  // the box's margin around the text, in font sizes

// The font's size in logical pixels (its atlas is rasterized at the pixel ratio).
float logicalSize(const ImFont& font) { return font.FontSize * ImGui::GetIO().FontGlobalScale; }
float margin(const ImFont& font) { return std::round(kMarginScale * logicalSize(font)); }

}  // namespace

Vec2 captionBoxSize(const ImFont& font, const std::string& text) {
    ImFont& mutableFont = const_cast<ImFont&>(font);  // CalcTextSizeA is not const in 1.86
    const ImVec2 size = mutableFont.CalcTextSizeA(logicalSize(font), FLT_MAX, 0.0f, text.c_str(),
                                                  text.c_str() + text.size());
    const float m = margin(font);
    return {std::ceil(size.x) + 2.0f * m, std::ceil(logicalSize(font)) + 2.0f * m};
}

void drawCaptions(const std::vector<sandbox::Caption>& captions, ImFont& font) {
    ImDrawList* list = ImGui::GetForegroundDrawList();
    for (const sandbox::Caption& caption : captions) {
        const Vec2 box = captionBoxSize(font, caption.text);
        const bool right = caption.corner == sandbox::Caption::Corner::TopRight ||
                           caption.corner == sandbox::Caption::Corner::BottomRight;
        const bool bottom = caption.corner == sandbox::Caption::Corner::BottomLeft ||
                            caption.corner == sandbox::Caption::Corner::BottomRight;
        const float x = static_cast<float>(std::round(right ? caption.position.x - box.x
                                                            : caption.position.x));
        const float y = static_cast<float>(std::round(bottom ? caption.position.y - box.y
                                                             : caption.position.y));
        const float m = margin(font);
        list->AddRectFilled({x, y}, {x + static_cast<float>(box.x), y + static_cast<float>(box.y)},
                            kBoxColor);
        list->AddText(&font, logicalSize(font), {x + m, y + m}, kTextColor, caption.text.c_str(),
                      caption.text.c_str() + caption.text.size());
    }
}

}  // namespace rotlab::ui
