// The state's keys as a timeline: their names, the time range, the segment at a time T, and
// the edits the timeline makes (select, add, delete, move). Keys c_0 … c_{N−1} sit at times
// 0 … N−1; at T the segment is i = min(⌊T⌋, N−2) and u = T − i (math/spline.h's splineTime).
// With two keys T is α and the one segment is A → B. Pure: no GL, no ImGui.
#pragma once

#include "ui/app_state.h"

#include <cstddef>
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

// keys[selectedKey] (selectedKey clamped to N − 1).
Rbt& selectedKeyRbt(AppState& state);
const Rbt& selectedKeyRbt(const AppState& state);

}  // namespace rotlab::ui
