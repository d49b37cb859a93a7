// The state's keys as a timeline: their names, the time range, the segment at a time T, and
// the edits the timeline makes (select, add, delete, move). Keys c_0 … c_{N−1} sit at times
// 0 … N−1; at T the segment is i = min(⌊T⌋, N−2) and u = T − i (math/spline.h's splineTime).
// With two keys T is α and the one segment is A → B. Pure: no GL, no ImGui.
#pragma once

#include "ui/app_state.h"

#include <cstddef>
#include <optional>
#include <string>

namespace rotlab::ui {

// "A", "B", … "Z" for the first 26 keys, then their numbers from 1: "27", …, "64".
std::string keyName(std::size_t index);
// N − 1: the time of the last key (1 with two keys).
double endTime(const AppState& state);
// T clamped to [0, N−1] (a NaN to 0).
double clampTime(const AppState& state, double time);

// Segment i (keys i and i+1) and u = T − i at the clamped time.
struct KeySegment {
    std::size_t index = 0;
    double u = 0.0;
};
KeySegment keySegment(const AppState& state, double time);

// The arcball's target becomes key `index` (clamped to N − 1), which is also selected.
void selectKeyTarget(AppState& state, std::size_t index);
// What the panes say while key `index` is dragged: "showing key A (dragging; α = 0)" (two
// keys: A at α = 0, B at α = 1), "showing key C (dragging; T = 2)" with more.
std::string draggedKeyText(const AppState& state, std::size_t index);

// ---- the timeline's edits (ui/timeline.cpp, the K / Delete shortcuts) ---------------------
// Each keeps 2 ≤ N ≤ 64, selectedKey < N and T ∈ [0, N−1], and ends any arcball drag of a key.

// Adds a key at the current pose, the quaternion pane's Rbt at T (paneTranslationAt,
// paneQuatAt): inserted after segment i's first key, at index i+1 (later keys move one later),
// so at T = i + u the new key sits at time i+1; T becomes i+1 (the picture stays), and the new
// key is selected. At T = N−1 it is appended after the last key. False (and nothing changes)
// when N = 64.
bool addKeyAtCurrentPose(AppState& state);
// Deletes the selected key; the next one (or the new last) is selected, T is clamped to the
// shorter timeline. False when N = 2 (two keys are the least).
bool deleteSelectedKey(AppState& state);
// Selects key `index` (clamped to N − 1): the arcball's target becomes that key.
void selectKey(AppState& state, std::size_t index);
// Moves key `from` to index `to` (both clamped; the keys between shift by one), keeping it
// selected: a marker dragged along the timeline.
void moveKey(AppState& state, std::size_t from, std::size_t to);

// Where the timeline strip (Layout::timeline) draws its track, in window pixels: key 0 at
// x0 = left + 16 font sizes (after "+ key", "− key" and "key C of 5"), key N−1 at x1 = right −
// 1.5 font sizes, at the strip's middle height y. Tests script clicks with it. A strip narrower
// than kTimelineCompactFonts (a phone) is compact: "+" and "−" only, the track from 5 font sizes.
inline constexpr double kTimelineCompactFonts = 36.0;
struct TimelineTrack {
    double x0 = 0.0, x1 = 1.0, y = 0.0;
    bool compact = false;
};
TimelineTrack timelineTrack(const Viewport& strip, double fontSize);

// The timeline's track from x0 to x1 (pixels, x0 < x1): time T at x0 + T (x1 − x0)/(N−1), key
// k at its time k.
double timelineX(double x0, double x1, std::size_t keyCount, double time);
// The inverse, clamped to [0, N−1].
double timelineTime(double x0, double x1, std::size_t keyCount, double x);
// The key whose marker is nearest x, if within `radius` pixels.
std::optional<std::size_t> timelineKeyAt(double x0, double x1, std::size_t keyCount, double x,
                                         double radius);

// keys[selectedKey] (selectedKey clamped to N − 1).
Rbt& selectedKeyRbt(AppState& state);
const Rbt& selectedKeyRbt(const AppState& state);

}  // namespace rotlab::ui
