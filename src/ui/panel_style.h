// What every panel shares: its colours, the fixed-panel window flags, and the few helpers
// that place a panel over its layout rectangle and print numbers the same way everywhere.
// Each panel is its own file (toolbar.cpp, pane_numbers.cpp, inspector.cpp, overlay.cpp,
// help.cpp); this header is all they have in common.
#pragma once

#include "math/quat.h"
#include "sandbox/layout.h"

#include <imgui.h>

#include <numbers>
#include <string_view>
#include <string>
#include <vector>

namespace rotlab::ui {

inline constexpr double kDegPerRad = 180.0 / std::numbers::pi;

inline constexpr ImU32 kRed = IM_COL32(255, 90, 80, 255);
inline constexpr ImU32 kSeparator = IM_COL32(87, 92, 107, 255);
inline constexpr ImU32 kGreenTextU32 = IM_COL32(128, 224, 128, 255);
inline const ImVec4 kRedText{1.0f, 0.38f, 0.33f, 1.0f};
inline const ImVec4 kGreenText{0.5f, 0.88f, 0.5f, 1.0f};
inline const ImVec4 kDimText{0.7f, 0.72f, 0.76f, 1.0f};
// A drag's axis constraint: its circle, c0 and c1 in the overlay, its lines in the inspector
// (orange: apart from the pointer path's green).
inline constexpr ImU32 kConstraintColour = IM_COL32(255, 170, 60, 255);
inline const ImVec4 kConstraintText{1.0f, 170.0f / 255.0f, 60.0f / 255.0f, 1.0f};

// The fixed panels draw no background (and so, in Dear ImGui, no border): the frame clears the
// whole window to render::kSceneBackground first (a clear is a fill llvmpipe does at memset
// speed; a blended window quad is not), and drawSeparators draws the lines between them.
inline constexpr ImGuiWindowFlags kFixedPanel =
    ImGuiWindowFlags_NoTitleBar | ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoMove |
    ImGuiWindowFlags_NoCollapse | ImGuiWindowFlags_NoSavedSettings |
    ImGuiWindowFlags_NoBringToFrontOnFocus | ImGuiWindowFlags_NoBackground;

inline float toFloat(double v) { return static_cast<float>(v); }
inline ImVec2 toImVec(const Vec2& v) { return {toFloat(v.x), toFloat(v.y)}; }

// A fixed panel exactly over a layout rectangle (ImGui::Begin; the caller calls End).
bool beginPanel(const char* name, const Viewport& rect, ImGuiWindowFlags extra = 0);

// SameLine only if a widget `width` wide still fits on this row, else a new row.
void sameLineIfFits(float width);
// The width of a checkbox or radio button with this label: its box, the inner spacing, the text.
float toggleWidth(const char* label);
// The width of a button with this label: the text and its frame padding on both sides.
float buttonWidth(const char* label);

// Rounds what would print as "-0.000" to 0, so signs shown are signs that matter.
inline double shown(double v, double halfUlpOfFormat = 5e-4) {
    return std::abs(v) < halfUlpOfFormat ? 0.0 : v;
}

// An anti-aliased polyline through `points` (window pixels), drawn through the fewest of them
// that keep its shape within a quarter pixel (simplifiedPolyline).
void drawPolyline(ImDrawList* draw, const std::vector<Vec2>& points, ImU32 colour, float thickness);

// A line of text that, where it does not fit the visible width, wraps only at its spaces
// (Dear ImGui's own wrapping also breaks after '.', ',' and ';', which split "max 0.99" into
// "max 0." and "99"). A single word wider than the room stays whole, past the edge.
void spacedText(std::string_view text);
void spacedTextColored(const ImVec4& colour, std::string_view text);
// The same, printf-style.
void textf(const char* format, ...) IM_FMTARGS(1);
void textColoredf(const ImVec4& colour, const char* format, ...) IM_FMTARGS(2);

// "label[ w  x  y  z]" and "label( x  y  z)", three decimals, no "-0.000".
void quatText(const char* label, const Quat& q);
void vecText(const char* label, const Vec3& v);

}  // namespace rotlab::ui
