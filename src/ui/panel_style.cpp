#include "ui/panel_style.h"

#include "sandbox/polyline.h"
#include "sandbox/text_wrap.h"

#include <imgui_internal.h>

#include <cstdarg>
#include <cstdio>

namespace rotlab::ui {

void drawPolyline(ImDrawList* draw, const std::vector<Vec2>& points, ImU32 colour, float thickness) {
    constexpr double kTolerancePixels = 0.25;
    const std::vector<Vec2> kept = sandbox::simplifiedPolyline(points, kTolerancePixels);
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

float buttonWidth(const char* label) {
    return ImGui::CalcTextSize(label, nullptr, true).x + 2.0f * ImGui::GetStyle().FramePadding.x;
}

float toggleWidth(const char* label) {
    return ImGui::GetFrameHeight() + ImGui::GetStyle().ItemInnerSpacing.x +
           ImGui::CalcTextSize(label, nullptr, true).x;
}

void spacedText(std::string_view text) {
    const float right = ImGui::GetWindowContentRegionMax().x + ImGui::GetScrollX();
    const auto width = [](std::string_view s) {
        return static_cast<double>(ImGui::CalcTextSize(s.data(), s.data() + s.size()).x);
    };
    for (const std::string_view line : sandbox::spacedLines(text, right - ImGui::GetCursorPosX(), width)) {
        ImGui::TextUnformatted(line.data(), line.data() + line.size());
    }
}

void spacedTextColored(const ImVec4& colour, std::string_view text) {
    ImGui::PushStyleColor(ImGuiCol_Text, colour);
    spacedText(text);
    ImGui::PopStyleColor();
}

void textf(const char* format, ...) {
    char buffer[512];
    va_list args;
    va_start(args, format);
    std::vsnprintf(buffer, sizeof buffer, format, args);
    va_end(args);
    spacedText(buffer);
}

void textColoredf(const ImVec4& colour, const char* format, ...) {
    char buffer[512];
    va_list args;
    va_start(args, format);
    std::vsnprintf(buffer, sizeof buffer, format, args);
    va_end(args);
    spacedTextColored(colour, buffer);
}

void quatText(const char* label, const Quat& q) {
    textf("%s[%6.3f %6.3f %6.3f %6.3f]", label, shown(q.w), shown(q.x), shown(q.y), shown(q.z));
}

void vecText(const char* label, const Vec3& v) {
    textf("%s(%6.3f %6.3f %6.3f)", label, shown(v.x), shown(v.y), shown(v.z));
}

}  // namespace rotlab::ui
