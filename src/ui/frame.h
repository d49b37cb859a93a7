// One frame of rotlab: state × input → state, pixels (CONTRACT between ui/ and the hosts in
// app/; ui/ owns the implementation). The window host and the headless capture host both
// call exactly this; only how they fill FrameInput and where the pixels go differ.
#pragma once

#include "sandbox/app_state.h"
#include "sandbox/frame_input.h"
#include "sandbox/demo_library.h"

#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace rotlab::ui {

// The drawing half. Needs a current GL context loaded with render::loadGl and a current
// Dear ImGui context whose platform side (display size, mouse, keys, time) the host has
// filled for this frame; the constructor initializes the ImGui OpenGL3 backend.
class Frame {
public:
    Frame();                          // copy/paste disabled
    explicit Frame(sandbox::StateCodec codec);  // copy/paste through `codec` (Ctrl+C / Ctrl+V, buttons)
    Frame(sandbox::StateCodec codec, sandbox::DemoLibrary demos);  // and the Demos menu, ←/→ through `demos`
    ~Frame();
    Frame(const Frame&) = delete;
    Frame& operator=(const Frame&) = delete;

    // applyInput, then ImGui::NewFrame, the three panes and the panels, ImGui::Render, and
    // the GL draw into the default framebuffer of the current context.
    void run(sandbox::AppState& state, const sandbox::FrameInput& input);

    // The fixed panels (toolbar, inspector, numbers) whose content did not fit in the last
    // frame and has no scrollbar to reach it, each as "name: what overflowed". Empty when every
    // word is on screen or a scroll away. Tests call it after a few settled frames.
    std::vector<std::string> clippedPanels() const;

    // True when the last frame laid every fixed panel out as the frame before it had: each
    // panel's content is the size Dear ImGui sized its scrollbars for, so the next frame of
    // the same state draws the same pixels. Dear ImGui sizes scrollbars from the previous
    // frame's content, so a change of α that changes a panel's content (a line grows) takes a
    // second frame to show steady; headless capture draws until this holds.
    bool layoutSettled() const;

private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

}  // namespace rotlab::ui
