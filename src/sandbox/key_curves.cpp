#include "sandbox/key_curves.h"

#include "sandbox/keyframes.h"
#include "sandbox/pane_view.h"

#include <cstring>
#include <type_traits>

namespace rotlab::sandbox {

namespace {

// Bit for bit (a key whose −0 became +0 is rebuilt, which changes nothing): one memcmp, as the
// panels ask for the curves several times a frame and a recording has thousands of keys.
static_assert(std::is_trivially_copyable_v<Rbt> && sizeof(Rbt) == 7 * sizeof(double));
template <class T>
bool sameBits(const std::vector<T>& a, const std::vector<T>& b) {
    return a.size() == b.size() && (a.empty() || std::memcmp(a.data(), b.data(), a.size() * sizeof(T)) == 0);
}

}  // namespace

KeyCurves buildKeyCurves(const AppState& state) {
    KeyCurves c;
    c.scheme = state.scheme;
    if (state.scheme == SplineScheme::Slerp) return c;
    if (hasKeyTimes(state)) c.times = state.keyTimes;
    std::vector<Quat> rotations;
    rotations.reserve(state.keys.size());
    for (const Rbt& key : state.keys) {
        rotations.push_back(key.r);
        c.matrices.push_back(toMat3(key.r));
        c.angles.push_back(toEuler(key.r, state.euler));
        c.eulerAngles.push_back(c.angles.back().angles);
        c.translations.push_back(key.t);
    }
    c.quat = makeQuatSpline(rotations, state.scheme, c.times);
    return c;
}

KeyCurveCache::Source KeyCurveCache::sourceOf(const AppState& state) {
    Source source;
    source.built = true;
    source.keys = state.keys;
    if (hasKeyTimes(state)) source.times = state.keyTimes;
    source.scheme = state.scheme;
    source.euler = state.euler;
    source.path = state.path;
    return source;
}

bool KeyCurveCache::sameTimesAndScheme(const Source& source, const AppState& state) {
    return source.built && source.scheme == state.scheme &&
           (hasKeyTimes(state) ? sameBits(source.times, state.keyTimes) : source.times.empty());
}

bool KeyCurveCache::sameKeysAndScheme(const Source& source, const AppState& state) {
    return sameTimesAndScheme(source, state) && sameBits(source.keys, state.keys);
}

std::optional<std::size_t> KeyCurveCache::onlyChangedKey(const Source& source, const AppState& state) {
    if (!sameTimesAndScheme(source, state) || source.keys.size() != state.keys.size()) return std::nullopt;
    std::optional<std::size_t> changed;
    for (std::size_t k = 0; k < state.keys.size(); ++k) {
        if (std::memcmp(&source.keys[k], &state.keys[k], sizeof(Rbt)) == 0) continue;
        if (changed) return std::nullopt;  // a second one
        changed = k;
    }
    return changed;
}

const KeyCurves& KeyCurveCache::curves(const AppState& state) {
    static const KeyCurves kSlerp{};  // piecewise slerp's: nothing to build
    if (state.scheme == SplineScheme::Slerp) return kSlerp;
    if (curvesSource_.euler == state.euler) {
        if (sameKeysAndScheme(curvesSource_, state)) return curves_;
        // One key changed (a key dragged in a recording of thousands): that key's entries and
        // its neighbours' control points, O(1), as buildKeyCurves would make them.
        if (const std::optional<std::size_t> k = onlyChangedKey(curvesSource_, state)) {
            const Rbt& key = state.keys[*k];
            if (replaceSplineKey(curves_.quat, *k, key.r)) {
                curves_.matrices[*k] = toMat3(key.r);
                curves_.angles[*k] = toEuler(key.r, state.euler);
                curves_.eulerAngles[*k] = curves_.angles[*k].angles;
                curves_.translations[*k] = key.t;
                curvesSource_.keys[*k] = key;
                return curves_;
            }
        }
    }
    curves_ = buildKeyCurves(state);
    curvesSource_ = sourceOf(state);
    return curves_;
}

const AccelerationPlot& KeyCurveCache::accelerationPlot(const AppState& state) {
    if (const AccelerationPlot* standIn = accelerationPlotStandIn(state)) return *standIn;
    if (!sameKeysAndScheme(plotSource_, state) || plotSource_.path != state.path) {
        plot_ = sandbox::accelerationPlot(state);
        plotSource_ = sourceOf(state);
    }
    return plot_;
}

const SpeedCurve& KeyCurveCache::speedCurve(const AppState& state, PaneKind pane) {
    const auto index = static_cast<std::size_t>(pane);
    Source& source = speedSources_[index];
    if (!sameKeysAndScheme(source, state) || source.euler != state.euler || source.path != state.path) {
        speeds_[index] = angularSpeedCurve(state, curves(state), pane);
        source = sourceOf(state);
    }
    return speeds_[index];
}

}  // namespace rotlab::sandbox
