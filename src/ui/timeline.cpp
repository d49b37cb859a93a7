// The timeline under the toolbar, shown with more than two keys (with two the toolbar's α
// slider is the whole story): "+ key" (at the current pose), "− key" (the selected one), then
// the track from time 0 to the last key's (N−1, or a recording's seconds) with a marker per key
// at its time (the selected one ringed) and the time cursor. Click a marker to select its key,
// drag it along the track to move the key to another place in the order; click or drag
// elsewhere on the track to set the time. Keys closer than kDenseMarkerPixels (a recording's
// thousands) are drawn as a strip, one rectangle per run of pixel columns holding keys, and
// labelled every m-th key only; markers cannot be dragged then (a click sets the time).
// A bounded number of draw calls whatever N: the frame's budget is tight (bench/ui_frame_bench).
#include "render/scene.h"
#include "sandbox/keyframes.h"
#include "ui/panel_style.h"
#include "ui/panels.h"

#include <algorithm>
#include <cmath>
#include <optional>
#include <string>

namespace rotlab::ui {

namespace {

constexpr ImU32 kTrack = IM_COL32(120, 126, 140, 255);
constexpr ImU32 kMarker = IM_COL32(210, 214, 224, 255);
constexpr ImU32 kSelected = IM_COL32(255, 217, 51, 255);
constexpr ImU32 kCursor = IM_COL32(120, 200, 255, 230);
constexpr double kDenseMarkerPixels = 6.0;  // closer keys: the strip

// 1, 2, 5, 10, 20, 50, … : the smallest at least `at_least`.
std::size_t niceStep(double atLeast) {
    std::size_t step = 1;
    for (;;) {
        for (std::size_t m : {1u, 2u, 5u})
            if (static_cast<double>(step * m) >= atLeast) return step * m;
        step *= 10;
    }
}

}  // namespace

void drawTimeline(sandbox::AppState& state, const sandbox::Layout& layout, const UiFonts& fonts) {
    (void)fonts;
    if (!(layout.timeline.height > 0.0) || state.keys.size() <= 2) {
        state.timelineDrag.reset();
        return;
    }
    if (beginPanel("##timeline", layout.timeline)) {
        const float font = ImGui::GetFontSize();
        const sandbox::TimelineTrack track = sandbox::timelineTrack(layout.timeline, font);
        if (state.keys.size() >= sandbox::kMaxKeys) ImGui::BeginDisabled();
        if (ImGui::Button(track.compact ? "+##addkey" : "+ key")) sandbox::addKeyAtCurrentPose(state);
        if (state.keys.size() >= sandbox::kMaxKeys) ImGui::EndDisabled();
        ImGui::SameLine();
        if (ImGui::Button(track.compact ? "−##deletekey" : "− key")) sandbox::deleteSelectedKey(state);
        if (!track.compact) {
            ImGui::SameLine();
            ImGui::Text("key %s of %zu", sandbox::keyName(std::min(state.selectedKey, state.keys.size() - 1)).c_str(),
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
        const double end = sandbox::endTime(state);
        // The narrowest gap between neighbouring keys, in pixels (uniform: all equal).
        const double minGap = sandbox::shortestKeySpacing(state) * (x1 - x0) / end;
        const bool dense = minGap < kDenseMarkerPixels;
        if (ImGui::IsItemActivated()) {
            state.timelineDrag = dense ? std::nullopt : sandbox::timelineKeyAt(state, x0, x1, mouseX, 0.5 * font);
            if (state.timelineDrag) sandbox::selectKey(state, *state.timelineDrag);
        }
        if (ImGui::IsItemActive()) {
            if (state.timelineDrag) {
                const std::optional<std::size_t> near = sandbox::timelineKeyAt(state, x0, x1, mouseX, 1e9);
                const std::size_t to = near ? *near : *state.timelineDrag;
                if (to != *state.timelineDrag) {
                    sandbox::moveKey(state, *state.timelineDrag, to);
                    state.timelineDrag = to;
                }
            } else {
                state.time = sandbox::timelineTime(state, x0, x1, mouseX);
            }
        } else {
            state.timelineDrag.reset();
        }

        ImDrawList* draw = ImGui::GetWindowDrawList();
        const float midY = lo.y + 0.5f * height;
        draw->AddLine({toFloat(x0), midY}, {toFloat(x1), midY}, kTrack, 2.0f);
        const float r = 0.3f * font;
        const glm::vec4& bg = render::kSceneBackground;  // the panels' background
        const ImU32 background = ImGui::GetColorU32(ImVec4{bg.r, bg.g, bg.b, bg.a});
        const auto label = [&](std::size_t k, float x, bool selected) {
            // Right of the marker (left of the last one, at the track's end), on a patch of
            // the background that breaks the track, so the letter is not struck through.
            const std::string name = sandbox::keyName(k);
            const ImVec2 size = ImGui::CalcTextSize(name.c_str());
            const float left = k + 1 == n ? x - 1.4f * r - size.x : x + 1.4f * r;
            const ImVec2 at{left, midY - 0.5f * size.y};
            draw->AddRectFilled({at.x - 0.15f * font, at.y}, {at.x + size.x + 0.15f * font, at.y + size.y}, background);
            draw->AddText(at, selected ? kSelected : kMarker, name.c_str());
        };
        if (!dense) {
            // Letters under the markers only when they do not crowd (more than 2 fonts apart).
            const bool labels = minGap > 2.0 * font;
            for (std::size_t k = 0; k < n; ++k) {
                const float x = toFloat(sandbox::timelineX(state, x0, x1, sandbox::keyTime(state, k)));
                const bool selected = k == state.selectedKey;
                draw->AddCircleFilled({x, midY}, selected ? 1.3f * r : r, selected ? kSelected : kMarker, 12);
                if (labels) label(k, x, selected);
            }
        } else {
            // The strip: per pixel column, whether a key falls in it (binary search), merged
            // into runs; O(width log N) and at most one rectangle a run.
            const int columns = std::max(1, static_cast<int>(x1 - x0));
            const double perColumn = end / columns;
            int runStart = -1;
            for (int c = 0; c <= columns; ++c) {
                bool hasKey = false;
                if (c < columns) {
                    const double a = c * perColumn, b = (c + 1) * perColumn;
                    const std::size_t k = sandbox::keyAtOrBefore(state, b);
                    hasKey = sandbox::keyTime(state, k) >= a || (c + 1 == columns);
                }
                if (hasKey && runStart < 0) runStart = c;
                if (!hasKey && runStart >= 0) {
                    draw->AddRectFilled({toFloat(x0 + runStart), midY - 0.6f * r}, {toFloat(x0 + c), midY + 0.6f * r},
                                        kMarker);
                    runStart = -1;
                }
            }
            // Every m-th key labelled, m a round number keeping labels 4 fonts apart.
            const double keysPerPixel = static_cast<double>(n - 1) / (x1 - x0);
            const std::size_t every = niceStep(4.0 * font * keysPerPixel);
            for (std::size_t k = 0; k < n; k += every) {
                const float x = toFloat(sandbox::timelineX(state, x0, x1, sandbox::keyTime(state, k)));
                draw->AddLine({x, midY - 1.2f * r}, {x, midY + 1.2f * r}, kMarker, 1.0f);
                label(k, x, false);
            }
            const std::size_t selected = std::min(state.selectedKey, n - 1);
            draw->AddCircleFilled({toFloat(sandbox::timelineX(state, x0, x1, sandbox::keyTime(state, selected))), midY}, 1.3f * r,
                                  kSelected, 12);
        }
        const float cx = toFloat(sandbox::timelineX(state, x0, x1, sandbox::clampTime(state, state.time)));
        draw->AddLine({cx, lo.y}, {cx, lo.y + height}, kCursor, 2.0f);
    }
    ImGui::End();
}

}  // namespace rotlab::ui
