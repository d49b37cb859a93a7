// The state's keys as a timeline: their names, the time range, the segment at a time T, and
// the edits the timeline makes (select, add, delete, move). Keys c_0 … c_{N−1} sit at times
// 0 … N−1, or at AppState::keyTimes (seconds, a recording's); at T the segment is the i with
// t_i ≤ T < t_{i+1} (i ≤ N−2, binary search) and u = (T − t_i)/(t_{i+1} − t_i)
// (math/spline.h's splineTime; uniform: i = min(⌊T⌋, N−2), u = T − i). With two keys and no
// times T is α and the one segment is A → B. Pure: no GL, no ImGui.
#pragma once

#include "sandbox/app_state.h"

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

namespace rotlab::sandbox {

// "A", "B", … "Z" for the first 26 keys, then their numbers from 1: "27", …, "100000".
std::string keyName(std::size_t index);
// Whether the keys carry their own times (keyTimes, one per key).
bool hasKeyTimes(const AppState& state);
// t_k: keyTimes[k], or k.
double keyTime(const AppState& state, std::size_t index);
// The time of the last key: N − 1 (1 with two keys), or keyTimes' last.
double endTime(const AppState& state);
// T clamped to [0, endTime] (a NaN to 0).
double clampTime(const AppState& state, double time);
// The last key whose time is ≤ T (clamped), by binary search: O(log N).
std::size_t keyAtOrBefore(const AppState& state, double time);

// The unit of a rate over T, as the plots and readouts print it: "rad per unit α" (two keys),
// "rad/s" (the keys carry their own times, in seconds), else "rad per unit T"; and of a rate
// of a rate: "rad per unit α²", "rad/s²", "rad per unit T²".
std::string rateUnit(const AppState& state);
std::string rateRateUnit(const AppState& state);
// The least spacing t_{k+1} − t_k between neighbouring keys (1 without keyTimes, or with fewer
// than two keys): where markers at the keys' times crowd. O(N).
double shortestKeySpacing(const AppState& state);
// The interior keys' times t_1 … t_{N−2}, thinned so that each is at least `minGap` after the
// one before (the first kept is t_1): where keys crowd (a recording's thousands across a plot)
// one tick stands for a run of them. O(M log N) for M kept, by binary search.
std::vector<double> interiorKeyTimes(const AppState& state, double minGap);

// Segment i (keys i and i+1) and u at the clamped time.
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
// Each keeps 2 ≤ N ≤ kMaxKeys, selectedKey < N, T ∈ [0, endTime] and keyTimes (when there
// are any) one per key, increasing from 0, and ends any arcball drag of a key.

// Adds a key at the current pose, the quaternion pane's Rbt at T (paneTranslationAt,
// paneQuatAt): inserted after segment i's first key, at index i+1 (later keys move one later),
// so at T = i + u the new key sits at time i+1; T becomes i+1 (the picture stays), and the new
// key is selected. At T = N−1 it is appended after the last key. With keyTimes the new key
// sits at T itself (the others keep their times); at a key's own time, halfway to the next
// (one last spacing past the end after the last key), T moving there. False (and nothing
// changes) when N = kMaxKeys.
bool addKeyAtCurrentPose(AppState& state);
// Deletes the selected key; the next one (or the new last) is selected, T is clamped to the
// shorter timeline (with keyTimes, deleting key 0 shifts the times and T so the first is 0
// again). False when N = 2 (two keys are the least).
bool deleteSelectedKey(AppState& state);
// Selects key `index` (clamped to N − 1): the arcball's target becomes that key.
void selectKey(AppState& state, std::size_t index);
// Moves key `from` to index `to` (both clamped; the keys between shift by one), keeping it
// selected: a marker dragged along the timeline. keyTimes stay where they are (the key takes
// the time of its new place).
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
// The same three for the state's own times (keyTimes or 0 … N−1): T at x0 + T (x1 − x0)/end;
// the key nearest x by binary search (O(log N)).
double timelineX(const AppState& state, double x0, double x1, double time);
double timelineTime(const AppState& state, double x0, double x1, double x);
std::optional<std::size_t> timelineKeyAt(const AppState& state, double x0, double x1, double x, double radius);

// keys[selectedKey] (selectedKey clamped to N − 1).
Rbt& selectedKeyRbt(AppState& state);
const Rbt& selectedKeyRbt(const AppState& state);

}  // namespace rotlab::sandbox
