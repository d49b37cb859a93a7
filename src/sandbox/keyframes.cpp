#include "sandbox/keyframes.h"

#include "sandbox/pane_view.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace rotlab::sandbox {

std::string keyName(std::size_t index) {
    if (index < 26) return std::string(1, static_cast<char>('A' + index));
    return std::to_string(index + 1);
}

bool hasKeyTimes(const AppState& state) {
    return !state.keyTimes.empty() && state.keyTimes.size() == state.keys.size();
}

double keyTime(const AppState& state, std::size_t index) {
    return hasKeyTimes(state) ? state.keyTimes[index] : static_cast<double>(index);
}

double endTime(const AppState& state) {
    if (hasKeyTimes(state)) return state.keyTimes.back();
    return state.keys.empty() ? 0.0 : static_cast<double>(state.keys.size() - 1);
}

double clampTime(const AppState& state, double time) {
    if (!(time >= 0.0)) return 0.0;  // NaN too
    return std::min(time, endTime(state));
}

std::size_t keyAtOrBefore(const AppState& state, double time) {
    if (state.keys.empty()) return 0;
    const double t = clampTime(state, time);
    if (!hasKeyTimes(state)) return std::min(static_cast<std::size_t>(std::floor(t)), state.keys.size() - 1);
    const auto above = std::upper_bound(state.keyTimes.begin(), state.keyTimes.end(), t);
    return above == state.keyTimes.begin() ? 0 : static_cast<std::size_t>(above - state.keyTimes.begin()) - 1;
}

std::string rateUnit(const AppState& state) {
    if (state.keys.size() == 2) return "rad per unit α";
    return hasKeyTimes(state) ? "rad/s" : "rad per unit T";
}

std::string rateRateUnit(const AppState& state) {
    if (state.keys.size() == 2) return "rad per unit α²";
    return hasKeyTimes(state) ? "rad/s²" : "rad per unit T²";
}

double shortestKeySpacing(const AppState& state) {
    if (!hasKeyTimes(state) || state.keyTimes.size() < 2) return 1.0;
    double shortest = state.keyTimes[1] - state.keyTimes[0];
    for (std::size_t k = 2; k < state.keyTimes.size(); ++k)
        shortest = std::min(shortest, state.keyTimes[k] - state.keyTimes[k - 1]);
    return shortest;
}

std::vector<double> interiorKeyTimes(const AppState& state, double minGap) {
    std::vector<double> times;
    const std::size_t n = state.keys.size();
    if (n < 3) return times;
    if (!hasKeyTimes(state)) {
        // Uniform: every m-th key, m the least whole number with m ≥ minGap.
        const std::size_t every =
            minGap >= static_cast<double>(n) ? n : std::max<std::size_t>(1, static_cast<std::size_t>(std::ceil(minGap)));
        for (std::size_t k = 1; k + 1 < n; k += every) times.push_back(static_cast<double>(k));
        return times;
    }
    auto k = state.keyTimes.begin() + 1;
    const auto last = state.keyTimes.end() - 1;  // interior keys only
    while (k < last) {
        times.push_back(*k);
        k = std::lower_bound(k + 1, last, *k + minGap);
    }
    return times;
}

KeySegment keySegment(const AppState& state, double time) {
    KeySegment s;
    if (state.keys.size() < 2) return s;
    const double t = clampTime(state, time);
    if (!hasKeyTimes(state)) {
        s.index = std::min(static_cast<std::size_t>(std::floor(t)), state.keys.size() - 2);
        s.u = t - static_cast<double>(s.index);
        return s;
    }
    s.index = std::min(keyAtOrBefore(state, t), state.keys.size() - 2);
    const double a = state.keyTimes[s.index], b = state.keyTimes[s.index + 1];
    s.u = std::clamp((t - a) / (b - a), 0.0, 1.0);
    return s;
}

void selectKeyTarget(AppState& state, std::size_t index) {
    state.target = DragTarget::Key;
    state.selectedKey = std::min(index, state.keys.size() - 1);
}

std::string draggedKeyText(const AppState& state, std::size_t index) {
    const std::string name = keyName(index);
    if (state.keys.size() == 2) {
        return "showing key " + name + " (dragging; α = " + (index == 0 ? "0" : "1") + ")";
    }
    if (hasKeyTimes(state)) {
        char text[40];
        std::snprintf(text, sizeof text, "%.6g s", keyTime(state, index));
        return "showing key " + name + " (dragging; T = " + text + ")";
    }
    return "showing key " + name + " (dragging; T = " + std::to_string(index) + ")";
}

bool addKeyAtCurrentPose(AppState& state) {
    if (state.keys.size() >= kMaxKeys) return false;
    double time = clampTime(state, state.time);
    if (hasKeyTimes(state)) {
        const std::size_t before = keyAtOrBefore(state, time);
        const std::size_t n = state.keys.size();
        if (time == state.keyTimes[before]) {  // on a key: halfway on, or past the end
            time = before + 1 < n ? 0.5 * (state.keyTimes[before] + state.keyTimes[before + 1])
                                  : state.keyTimes[n - 1] + (state.keyTimes[n - 1] - state.keyTimes[n - 2]);
        }
        const bool pastEnd = time > state.keyTimes.back();
        const KeyCurves curves = buildKeyCurves(state);
        const Rbt pose = pastEnd ? state.keys.back()
                                 : Rbt{paneTranslationAt(state, curves, time), normalize(paneQuatAt(state, curves, time))};
        const std::size_t index = before + 1;
        state.drag.reset();
        state.keys.insert(state.keys.begin() + static_cast<std::ptrdiff_t>(index), pose);
        state.keyTimes.insert(state.keyTimes.begin() + static_cast<std::ptrdiff_t>(index), time);
        state.time = time;
        selectKey(state, index);
        return true;
    }
    const KeyCurves curves = buildKeyCurves(state);
    const Rbt pose{paneTranslationAt(state, curves, time), normalize(paneQuatAt(state, curves, time))};
    const std::size_t index = std::min(static_cast<std::size_t>(std::floor(time)) + 1, state.keys.size());
    state.drag.reset();
    state.keys.insert(state.keys.begin() + static_cast<std::ptrdiff_t>(index), pose);
    state.time = static_cast<double>(index);
    selectKey(state, index);
    return true;
}

bool deleteSelectedKey(AppState& state) {
    if (state.keys.size() <= kMinKeys) return false;
    state.drag.reset();
    const std::size_t index = std::min(state.selectedKey, state.keys.size() - 1);
    if (hasKeyTimes(state)) {
        state.keyTimes.erase(state.keyTimes.begin() + static_cast<std::ptrdiff_t>(index));
        const double first = state.keyTimes.front();  // 0 again: the times start at the first key
        if (first != 0.0) {
            for (double& t : state.keyTimes) t -= first;
            state.time -= first;
        }
    }
    state.keys.erase(state.keys.begin() + static_cast<std::ptrdiff_t>(index));
    state.selectedKey = std::min(index, state.keys.size() - 1);
    state.snippet.key = std::min(state.snippet.key, state.keys.size() - 1);
    state.time = clampTime(state, state.time);
    return true;
}

void selectKey(AppState& state, std::size_t index) { selectKeyTarget(state, index); }

void moveKey(AppState& state, std::size_t from, std::size_t to) {
    const std::size_t last = state.keys.size() - 1;
    from = std::min(from, last);
    to = std::min(to, last);
    if (from != to) {
        state.drag.reset();
        const Rbt key = state.keys[from];
        state.keys.erase(state.keys.begin() + static_cast<std::ptrdiff_t>(from));
        state.keys.insert(state.keys.begin() + static_cast<std::ptrdiff_t>(to), key);
    }
    selectKey(state, to);
}

TimelineTrack timelineTrack(const Viewport& strip, double fontSize) {
    TimelineTrack t;
    t.compact = strip.width < kTimelineCompactFonts * fontSize;
    t.x0 = strip.x + (t.compact ? 5.0 : 16.0) * fontSize;
    t.x1 = std::max(strip.x + strip.width - 1.5 * fontSize, t.x0 + 1.0);
    t.y = strip.y + 0.5 * strip.height;
    return t;
}

double timelineX(double x0, double x1, std::size_t keyCount, double time) {
    const double end = keyCount > 1 ? static_cast<double>(keyCount - 1) : 1.0;
    return x0 + time * (x1 - x0) / end;
}

double timelineTime(double x0, double x1, std::size_t keyCount, double x) {
    const double end = keyCount > 1 ? static_cast<double>(keyCount - 1) : 1.0;
    if (!(x1 > x0)) return 0.0;
    const double t = (x - x0) / (x1 - x0) * end;
    return t >= 0.0 ? std::min(t, end) : 0.0;  // NaN to 0 as well
}

std::optional<std::size_t> timelineKeyAt(double x0, double x1, std::size_t keyCount, double x,
                                         double radius) {
    if (keyCount == 0) return std::nullopt;
    const double nearest = std::round(timelineTime(x0, x1, keyCount, x));
    const auto k = static_cast<std::size_t>(nearest);
    if (std::abs(timelineX(x0, x1, keyCount, nearest) - x) <= radius) return k;
    return std::nullopt;
}

double timelineX(const AppState& state, double x0, double x1, double time) {
    const double end = endTime(state);
    return x0 + time * (x1 - x0) / (end > 0.0 ? end : 1.0);
}

double timelineTime(const AppState& state, double x0, double x1, double x) {
    if (!(x1 > x0)) return 0.0;
    return clampTime(state, (x - x0) / (x1 - x0) * endTime(state));
}

std::optional<std::size_t> timelineKeyAt(const AppState& state, double x0, double x1, double x, double radius) {
    if (state.keys.empty()) return std::nullopt;
    const std::size_t before = keyAtOrBefore(state, timelineTime(state, x0, x1, x));
    std::optional<std::size_t> best;
    double bestDistance = radius;
    for (std::size_t k = before; k <= std::min(before + 1, state.keys.size() - 1); ++k) {
        const double d = std::abs(timelineX(state, x0, x1, keyTime(state, k)) - x);
        if (d <= bestDistance) {
            best = k;
            bestDistance = d;
        }
    }
    return best;
}

Rbt& selectedKeyRbt(AppState& state) {
    return state.keys[std::min(state.selectedKey, state.keys.size() - 1)];
}

const Rbt& selectedKeyRbt(const AppState& state) {
    return selectedKeyRbt(const_cast<AppState&>(state));
}

}  // namespace rotlab::sandbox
