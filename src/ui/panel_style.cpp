#include "ui/panel_style.h"

#include "ui/polyline.h"

#include <imgui_internal.h>

namespace rotlab::ui {

void drawPolyline(ImDrawList* draw, const std::vector<Vec2>& points, ImU32 colour, float thickness) {
    constexpr double kTolerancePixels = 0.25;
    const std::vector<Vec2> kept = simplifiedPolyline(points, kTolerancePixels);
    if (kept.size() < 2) return;
    std::vector<ImVec2> pixels;
    pixels.reserve(kept.size());
    for (const Vec2& p : kept) pixels.push_back(toImVec(p));
    draw->AddPolyline(pixels.data(), static_cast<int>(pixels.size()), colour, 0, thickness);
}

bool beginPanel(const char* name, const Viewport& rect, ImGuiWindowFlags extra) {
    ImGui::SetNextWindowPos({toFloat(rect.x), toFloat(rect.y)});
    ImGui::SetNextWindowSize({toFloat(rect.width), toFloat(rect.height)});
    // Dear ImGui 1.86 decides the vertical scrollbar against the window's height without the
    // horizontal scrollbar: content that fits only with that height hides behind the horizontal
    // scrollbar, unreachable. When last frame's content did not fit above it, ask for the
    // vertical scrollbar explicitly.
    if ((extra & ImGuiWindowFlags_HorizontalScrollbar) != 0) {
        if (const ImGuiWindow* last = ImGui::FindWindowByName(name);
            last != nullptr && last->ScrollbarX &&
            last->ContentSize.y + 2.0f * last->WindowPadding.y > last->InnerRect.GetHeight()) {
            extra |= ImGuiWindowFlags_AlwaysVerticalScrollbar;
        }
    }
    return ImGui::Begin(name, nullptr, kFixedPanel | extra);
}

void sameLineIfFits(float width) {
    // Decided before SameLine: SameLine then NewLine would leave the cursor's widest reach (the
    // window's content width) at the end of the row, past the edge, and a scrollbar with it.
    const float right = ImGui::GetWindowPos().x + ImGui::GetWindowContentRegionMax().x;
    if (ImGui::GetItemRectMax().x + ImGui::GetStyle().ItemSpacing.x + width <= right) ImGui::SameLine();
}

float toggleWidth(const char* label) {
    return ImGui::GetFrameHeight() + ImGui::GetStyle().ItemInnerSpacing.x +
           ImGui::CalcTextSize(label, nullptr, true).x;
}

void quatText(const char* label, const Quat& q) {
    ImGui::Text("%s[%6.3f %6.3f %6.3f %6.3f]", label, shown(q.w), shown(q.x), shown(q.y),
                shown(q.z));
}

void vecText(const char* label, const Vec3& v) {
    ImGui::Text("%s(%6.3f %6.3f %6.3f)", label, shown(v.x), shown(v.y), shown(v.z));
}

// `text` wrapped at its spaces only (Dear ImGui's own wrap may also break after a '.', which
// cut "0.336" into "0." and "336"): each line as many words as fit the panel, a word wider
// than the panel on a line of its own. One measurement when the whole line fits.
void textAtSpaces(const std::string& text, const ImVec4* colour) {
    if (colour) ImGui::PushStyleColor(ImGuiCol_Text, *colour);
    const float room = ImGui::GetContentRegionAvail().x;
    const char* begin = text.data();
    const char* const end = begin + text.size();
    while (begin < end) {
        const char* lineEnd = end;
        if (ImGui::CalcTextSize(begin, end).x > room) {
            // The longest run of whole words that fits, or the first word alone.
            const char* fits = nullptr;
            for (const char* p = begin; p < end; ++p) {
                if (*p != ' ' || p == begin) continue;
                if (ImGui::CalcTextSize(begin, p).x > room) break;
                fits = p;
            }
            if (!fits) {
                fits = begin;
                while (fits < end && *fits == ' ') ++fits;
                while (fits < end && *fits != ' ') ++fits;
            }
            lineEnd = fits;
        }
        ImGui::TextUnformatted(begin, lineEnd);
        begin = lineEnd;
        while (begin < end && *begin == ' ') ++begin;
    }
    if (colour) ImGui::PopStyleColor();
}

}  // namespace rotlab::ui
