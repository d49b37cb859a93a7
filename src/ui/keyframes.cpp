#include "ui/keyframes.h"

#include <algorithm>
#include <cmath>

namespace rotlab::ui {

std::string keyName(std::size_t index) {
    if (index < 26) return std::string(1, static_cast<char>('A' + index));
    return std::to_string(index + 1);
}

double endTime(const AppState& state) {
    return state.keys.empty() ? 0.0 : static_cast<double>(state.keys.size() - 1);
}

double clampTime(const AppState& state, double time) {
    if (!(time >= 0.0)) return 0.0;  // NaN too
    return std::min(time, endTime(state));
}

KeySegment keySegment(const AppState& state, double time) {
    KeySegment s;
    if (state.keys.size() < 2) return s;
    const double t = clampTime(state, time);
    s.index = std::min(static_cast<std::size_t>(std::floor(t)), state.keys.size() - 2);
    s.u = t - static_cast<double>(s.index);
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
    return "showing key " + name + " (dragging; T = " + std::to_string(index) + ")";
}

Rbt& selectedKeyRbt(AppState& state) {
    return state.keys[std::min(state.selectedKey, state.keys.size() - 1)];
}

const Rbt& selectedKeyRbt(const AppState& state) {
    return selectedKeyRbt(const_cast<AppState&>(state));
}

}  // namespace rotlab::ui
