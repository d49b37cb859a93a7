#include "sandbox/input.h"

#include "sandbox/keyframes.h"
#include "sandbox/pane_view.h"
#include "sandbox/s3_view.h"

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>
#include <optional>
#include <utility>

namespace rotlab::sandbox {

void advancePlayback(AppState& state, double dt) {
    Playback& p = state.playback;
    if (!p.playing || !(dt > 0.0)) return;
    const double step = std::max(p.speed, 0.0) * dt;
    const double end = endTime(state);  // N − 1: 1 with two keys (T = α)
    const double time = clampTime(state, state.time);
    if (p.pingPong) {
        // Phase φ ∈ [0, 2E): going up T = φ, coming down T = 2E − φ (E = N − 1).
        double phase = p.direction > 0 ? time : 2.0 * end - time;
        phase += step;
        if (phase >= 2.0 * end) {
            if (p.loop) {
                phase = std::fmod(phase, 2.0 * end);
            } else {
                state.time = 0.0;
                p.direction = +1;
                p.playing = false;
                return;
            }
        }
        p.direction = phase < end ? +1 : -1;
        state.time = phase < end ? phase : 2.0 * end - phase;
        return;
    }
    double next = time + step;
    if (next > end) {
        if (p.loop) {
            next = std::fmod(next, end);
        } else {
            next = end;
            p.playing = false;
        }
    }
    state.time = next;
}

void togglePlayback(AppState& state) {
    Playback& p = state.playback;
    if (p.playing) {
        p.playing = false;
        return;
    }
    const bool atEnd =
        p.pingPong ? (state.time <= 0.0 && p.direction < 0) : state.time >= endTime(state);
    if (!p.loop && atEnd) {
        state.time = 0.0;
        p.direction = +1;
    }
    p.playing = true;
}

namespace {

// Appends the pointer's new point on the sphere to the drag's path, keeping at most
// kMaxPointerPathPoints: when full, every other point is dropped (the path's shape stays, its
// memory is bounded however long the drag).
void recordPointerPath(ActiveDrag& drag) {
    std::vector<Vec3>& path = drag.pointerPath;
    if (!path.empty() && path.back() == drag.arcball.v1()) return;
    if (path.size() >= kMaxPointerPathPoints) {
        std::size_t kept = 0;
        for (std::size_t i = 0; i < path.size(); i += 2) path[kept++] = path[i];
        path.resize(kept);
    }
    path.push_back(drag.arcball.v1());
}

LastDrag::Frames lastDragFrames(const ActiveDrag& drag) {
    return {drag.auxiliaryFrame, drag.targetAtPress,
            drag.target != DragTarget::Eye && drag.frame == ArcballFrame::ObjectEye};
}

// What the inspector reads of a drag: its ends, the applied Q, the constrained ends and the
// frames of A Q A⁻¹ O.
LastDrag lastDragOf(const ActiveDrag& drag, const Quat& q) {
    const ArcballDrag& d = drag.arcball;
    LastDrag last;
    last.v0 = d.v0();
    last.v1 = d.v1();
    last.quat = q;
    last.mode = d.mode();
    last.frames = lastDragFrames(drag);
    last.axis = d.axis();
    last.c0 = d.constrainedV0();
    last.c1 = d.constrainedV1();
    return last;
}

}  // namespace

void applyMouseEvent(AppState& state, const Layout& layout, const MouseEvent& event) {
    switch (event.kind) {
        case MouseEvent::Kind::Press: {
            if (event.button != 0 || state.drag) return;
            const std::optional<PaneKind> pane = paneAt(layout, event.position);
            if (!pane) return;
            if (state.showS3 && *pane == PaneKind::QuatPower) {  // the S³ view turns itself
                if (!state.s3Drag) beginS3Drag(state, layout.panes[paneIndex(*pane)], event.position);
                return;
            }
            const std::optional<PaneTap> tap = std::exchange(state.lastTap, std::nullopt);
            if (tap && tap->seconds <= kDoubleTapSeconds &&
                glm::length(event.position - tap->position) <= kDoubleTapPixels) {
                state.eye = framingEye(state);
                state.lastDrag = tap->lastDragBefore;
                return;
            }
            const std::optional<ScreenCircle> circle =
                arcballCircle(state, layout.panes[paneIndex(*pane)]);
            if (!circle || !(circle->radius > 0.0)) return;  // the sphere is behind the eye
            const ArcballSetup setup = arcballSetup(state);
            ActiveDrag drag;
            drag.pane = *pane;
            drag.arcball = ArcballDrag(*circle, setup.mode, state.dragStyle,
                                       dragConstraint(state, event.shift, event.ctrl));
            drag.arcball.begin(event.position);
            drag.target = state.target;
            drag.key = std::min(state.selectedKey, state.keys.size() - 1);
            drag.targetAtPress = targetRbt(state, drag.target, drag.key);
            drag.auxiliaryFrame = setup.auxiliaryFrame;
            drag.frame = state.frame;
            drag.constraintAxes = activeConstraintAxes(state, event.shift, event.ctrl);
            drag.pointerPath.push_back(drag.arcball.v0());
            drag.pressPosition = event.position;
            drag.lastDragBefore = state.lastDrag;
            state.lastDrag = lastDragOf(drag, Quat::identity());
            state.drag = drag;
            return;
        }
        case MouseEvent::Kind::Move: {
            if (state.s3Drag) return moveS3Drag(state, event.position);
            if (!state.drag) return;
            ActiveDrag& drag = *state.drag;
            if (glm::length(event.position - drag.pressPosition) > kTapSlopPixels) drag.leftTapSlop = true;
            drag.arcball.drag(event.position);
            recordPointerPath(drag);
            // Q is already renormalized by arcballRotation; the result's rotation is
            // renormalized too, so |r| = 1 however long the drag.
            const Quat q = drag.arcball.rotation();
            Rbt& target = targetRbt(state, drag.target, drag.key);
            if (q == Quat::identity()) {
                // Back where it was pressed (v1 = v0): the target as it was, bit for bit. A Q A⁻¹ O
                // with Q = 1 is O only up to rounding, and rounding noise can move an Euler
                // readout across a branch cut.
                target = drag.targetAtPress;
            } else {
                Rbt moved = doQtoOwrtA(Rbt::fromRotation(q), drag.targetAtPress, drag.auxiliaryFrame);
                moved.r = normalize(moved.r);
                target = moved;
            }
            state.lastDrag = lastDragOf(drag, q);
            return;
        }
        case MouseEvent::Kind::Release:
            if (event.button == 0 && state.s3Drag) return endS3Drag(state);
            if (event.button != 0 || !state.drag) return;
            state.drag->arcball.end();
            if (!state.drag->leftTapSlop &&
                glm::length(event.position - state.drag->pressPosition) <= kTapSlopPixels) {
                state.lastTap = PaneTap{state.drag->pressPosition, 0.0, state.drag->lastDragBefore};
            }
            state.drag.reset();
            return;
    }
}

void zoomEye(AppState& state, double clicks) {
    const double distance = glm::length(state.eye.t);
    if (!(distance > 0.0) || !std::isfinite(clicks)) return;
    // An eye already past a bound (F framing a recording metres across, a state file's eye)
    // is not pulled across the range by a scroll: the bound holds only what the scroll moves.
    const double wanted = std::clamp(distance * std::pow(0.9, clicks), std::min(kMinEyeDistance, distance),
                                     std::max(kMaxEyeDistance, distance));
    state.eye.t *= wanted / distance;
}

float pixelRatio(const FrameInput& input) {
    if (!(input.windowSize.x >= 1.0) || input.framebufferWidth < 1) return 1.0f;
    const double ratio = std::round(100.0 * input.framebufferWidth / input.windowSize.x) / 100.0;
    return static_cast<float>(std::clamp(ratio, 0.25, 8.0));
}

void applyInput(AppState& state, const FrameInput& input, const Layout& layout) {
    advancePlayback(state, input.dtSeconds);
    if (state.lastTap) state.lastTap->seconds += std::max(input.dtSeconds, 0.0);
    for (const MouseEvent& event : input.mouse) applyMouseEvent(state, layout, event);
    if (input.scrollY != 0.0) zoomEye(state, input.scrollY);
}

void applyInput(AppState& state, const FrameInput& input) {
    applyInput(state, input, frameLayout(state, input));
}

bool ArcballMouseRouter::accept(const MouseEvent& event, bool widgetWantsMouse) {
    switch (event.kind) {
        case MouseEvent::Kind::Press:
            if (widgetWantsMouse) return false;  // the widget under the pointer takes it
            ++buttonsDown_;
            return true;
        case MouseEvent::Kind::Release:
            if (buttonsDown_ == 0) return false;
            --buttonsDown_;
            return true;
        case MouseEvent::Kind::Move: break;
    }
    return buttonsDown_ > 0;
}

}  // namespace rotlab::sandbox
