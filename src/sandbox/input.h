// Input to state: playback, the arcball events and zoom, applied without drawing (pure).
#pragma once

#include "sandbox/app_state.h"
#include "sandbox/frame_input.h"
#include "sandbox/layout.h"

namespace rotlab::sandbox {

// Advance the state by the input without drawing anything: playback of α, arcball drags
// (press in a pane begins one, moves rotate the target, release ends it), scroll zoom.
// `layout` is the frame's (frameLayout(state, input)): none of these change what it depends on.
// Pure: no GL, no ImGui; the frame, the tests and a demo's replay use it directly.
void applyInput(AppState& state, const FrameInput& input, const Layout& layout);
// applyInput against frameLayout(state, input).
void applyInput(AppState& state, const FrameInput& input);

// α += direction·speed·dt. Plain: past 1 it wraps to 0 (loop) or stops at 1. Ping-pong: α
// runs a triangle wave of period 2 in phase φ (α = φ on [0,1], 2 − φ on [1,2]); at the end of
// a period it wraps (loop) or stops at 0. Nothing happens while paused or for dt ≤ 0.
void advancePlayback(AppState& state, double dtSeconds);
// Play/pause; playing again from the end of a non-looping run restarts at α = 0.
void togglePlayback(AppState& state);

// One arcball event against the layout: button-0 press in a pane begins a drag on the sphere's
// circle for the state's target and frame; a move sets target = A Q A⁻¹ target₀ with
// Q = [v0·v1, v0×v1] (or the eye's swapped order) and records lastDrag; release ends it.
// A double tap (or double click) in a pane frames the keys as key F does (framingEye): its
// second press begins no drag, and lastDrag is again the one before the first tap. Both taps are a press and release within kTapSlopPixels, the
// second press within kDoubleTapSeconds (AppState::lastTap, aged by applyInput) and
// kDoubleTapPixels of the first tap.
void applyMouseEvent(AppState& state, const Layout& layout, const MouseEvent& event);
inline constexpr double kTapSlopPixels = 8.0;
inline constexpr double kDoubleTapSeconds = 0.3;
inline constexpr double kDoubleTapPixels = 24.0;

// Scroll zooms: the eye moves toward (scroll > 0) or away from the world origin, its distance
// multiplied by 0.9^clicks and clamped to [kMinEyeDistance, kMaxEyeDistance]; an eye already
// outside that range (key F's framing can put it there) only moves back toward it.
inline constexpr double kMinEyeDistance = 1.5;
inline constexpr double kMaxEyeDistance = 60.0;
void zoomEye(AppState& state, double scrollClicks);

}  // namespace rotlab::sandbox
