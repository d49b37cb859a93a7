#include "ui/euler_scene.h"

#include "sandbox/euler_view.h"

#include <algorithm>

namespace rotlab::ui {
namespace {

Mat4 withTranslation(const Mat3& r, const Vec3& t) {
    Mat4 m(r);
    m[3] = glm::dvec4(t, 1.0);
    return m;
}

}  // namespace

void addEulerPaneExtras(const sandbox::AppState& state, const sandbox::KeyCurves& curves, render::PaneScene& scene) {
    const sandbox::EulerReadout readout = sandbox::eulerReadout(state, curves);
    const Vec3 centre(scene.object[3]);
    Vec3 angles = readout.lerp.angles;
    if (state.turns.shown) {
        const sandbox::TurnStep t = sandbox::turnsOneByOne(state.euler, angles, state.turns.step);
        scene.object = withTranslation(toMat3(t.rotation), centre);
        scene.drawGhosts = false;
        scene.trail.clear();  // the α trail belongs to the lerp, not to the turns
        scene.extraGhostCount = 0;
        for (int n = 0; n < std::min(t.current, 3); ++n)
            scene.extraGhosts[static_cast<std::size_t>(scene.extraGhostCount++)] =
                withTranslation(toMat3(t.after[static_cast<std::size_t>(n)]), centre);
        if (t.current < 3) {
            scene.drawTurnAxis = true;
            scene.turnAxis = t.axis;
            scene.turnAxisColor = glm::vec4(glm::vec3(render::triadColor(eulerAxis(state.euler.order, t.current))), 1.0f);
        }
        // The rings follow the turns applied so far.
        for (int turn = 0; turn < 3; ++turn)
            angles[turn] *= std::clamp(state.turns.step - turn, 0.0, 1.0);
    }
    if (!state.showGimbalRings) return;
    const auto rings = sandbox::gimbalRings(state.euler, angles, readout.nearLock);
    scene.ringCount = 3;
    for (std::size_t n = 0; n < 3; ++n) {
        render::GimbalRingDraw& d = scene.rings[n];
        d.frame = withTranslation(rings[n].frame, centre);
        d.axis = rings[n].axis;
        d.radius = kGimbalRingRadii[n];
        d.highlighted = rings[n].highlighted;
    }
}

}  // namespace rotlab::ui
