#include "sandbox/key_curves.h"

#include "sandbox/keyframes.h"
#include "sandbox/pane_view.h"

namespace rotlab::sandbox {

namespace {

bool sameKeys(const std::vector<Rbt>& a, const std::vector<Rbt>& b) {
    if (a.size() != b.size()) return false;
    for (std::size_t i = 0; i < a.size(); ++i)
        if (a[i].t != b[i].t || !(a[i].r == b[i].r)) return false;
    return true;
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

bool KeyCurveCache::sameKeysAndScheme(const Source& source, const AppState& state) {
    return source.built && source.scheme == state.scheme && sameKeys(source.keys, state.keys) &&
           (hasKeyTimes(state) ? source.times == state.keyTimes : source.times.empty());
}

const KeyCurves& KeyCurveCache::curves(const AppState& state) {
    static const KeyCurves kSlerp{};  // piecewise slerp's: nothing to build
    if (state.scheme == SplineScheme::Slerp) return kSlerp;
    if (!sameKeysAndScheme(curvesSource_, state) || curvesSource_.euler != state.euler) {
        curves_ = buildKeyCurves(state);
        curvesSource_ = sourceOf(state);
    }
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

}  // namespace rotlab::sandbox
