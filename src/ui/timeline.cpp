// The timeline under the toolbar, shown with more than two keys (with two the toolbar's α
// slider is the whole story): "+ key" (at the current pose), "− key" (the selected one), then
// the track from time 0 to N−1 with a marker per key (the selected one ringed) and the time
// cursor. Click a marker to select its key, drag it along the track to move the key to
// another place in the order; click or drag elsewhere on the track to set the time.
// A handful of draw calls: the frame's budget is tight (bench/ui_frame_bench).
#include "render/scene.h"
#include "ui/keyframes.h"
#include "ui/panel_style.h"
#include "ui/panels.h"

#include <algorithm>
#include <cmath>
#include <string>

namespace rotlab::ui {

namespace {

constexpr ImU32 kTrack = IM_COL32(120, 126, 140, 255);
constexpr ImU32 kMarker = IM_COL32(210, 214, 224, 255);
constexpr ImU32 kSelected = IM_COL32(255, 217, 51, 255);
constexpr ImU32 kCursor = IM_COL32(120, 200, 255, 230);

}  // namespace

void drawTimeline(AppState& state, const Layout& layout, const UiFonts& fonts) {
    (void)fonts;
    if (!(layout.timeline.height > 0.0) || state.keys.size() <= 2) {
        state.timelineDrag.reset();
        return;
    }
    if (beginPanel("##timeline", layout.timeline)) {
        const float font = ImGui::GetFontSize();
        const TimelineTrack track = timelineTrack(layout.timeline, font);
        if (state.keys.size() >= kMaxKeys) ImGui::BeginDisabled();
        if (ImGui::Button(track.compact ? "+##addkey" : "+ key")) addKeyAtCurrentPose(state);
        if (state.keys.size() >= kMaxKeys) ImGui::EndDisabled();
        ImGui::SameLine();
        if (ImGui::Button(track.compact ? "−##deletekey" : "− key")) deleteSelectedKey(state);
        if (!track.compact) {
            ImGui::SameLine();
            ImGui::Text("key %s of %zu", keyName(std::min(state.selectedKey, state.keys.size() - 1)).c_str(),
                        state.keys.size());
        }
        ImGui::SameLine();

        // The track where timelineTrack says (so a script can click a key's marker), its
        // button reaching 0.6 font sizes past the end markers.
        const std::size_t n = state.keys.size();
        const double x0 = track.x0, x1 = track.x1;
        const float height = ImGui::GetFrameHeight();
        const ImVec2 lo{toFloat(x0 - 0.6 * font), toFloat(track.y) - 0.5f * height};
        ImGui::SetCursorScreenPos(lo);
        ImGui::InvisibleButton("##track", {toFloat(x1 - x0 + 1.2 * font), height});
        const double mouseX = ImGui::GetIO().MousePos.x;
        if (ImGui::IsItemActivated()) {
            state.timelineDrag = timelineKeyAt(x0, x1, n, mouseX, 0.5 * font);
            if (state.timelineDrag) selectKey(state, *state.timelineDrag);
        }
        if (ImGui::IsItemActive()) {
            if (state.timelineDrag) {
                const auto to = static_cast<std::size_t>(std::lround(timelineTime(x0, x1, n, mouseX)));
                if (to != *state.timelineDrag) {
                    moveKey(state, *state.timelineDrag, to);
                    state.timelineDrag = to;
                }
            } else {
                state.time = timelineTime(x0, x1, n, mouseX);
            }
        } else {
            state.timelineDrag.reset();
        }

        ImDrawList* draw = ImGui::GetWindowDrawList();
        const float midY = lo.y + 0.5f * height;
        draw->AddLine({toFloat(x0), midY}, {toFloat(x1), midY}, kTrack, 2.0f);
        // Letters under the markers only when they do not crowd (more than 2 fonts apart).
        const bool labels = (x1 - x0) / static_cast<double>(n - 1) > 2.0 * font;
        const float r = 0.3f * font;
        for (std::size_t k = 0; k < n; ++k) {
            const float x = toFloat(timelineX(x0, x1, n, static_cast<double>(k)));
            const bool selected = k == state.selectedKey;
            draw->AddCircleFilled({x, midY}, selected ? 1.3f * r : r, selected ? kSelected : kMarker, 12);
            if (labels) {
                // Right of the marker (left of the last one, at the track's end), on a patch of
                // the background that breaks the track, so the letter is not struck through.
                const std::string name = keyName(k);
                const ImVec2 size = ImGui::CalcTextSize(name.c_str());
                const float left = k + 1 == n ? x - 1.4f * r - size.x : x + 1.4f * r;
                const ImVec2 at{left, midY - 0.5f * size.y};
                const glm::vec4& bg = render::kSceneBackground;  // the panels' background
                draw->AddRectFilled({at.x - 0.15f * font, at.y}, {at.x + size.x + 0.15f * font, at.y + size.y},
                                    ImGui::GetColorU32(ImVec4{bg.r, bg.g, bg.b, bg.a}));
                draw->AddText(at, selected ? kSelected : kMarker, name.c_str());
            }
        }
        const float cx = toFloat(timelineX(x0, x1, n, clampTime(state, state.time)));
        draw->AddLine({cx, lo.y}, {cx, lo.y + height}, kCursor, 2.0f);
    }
    ImGui::End();
}

}  // namespace rotlab::ui
