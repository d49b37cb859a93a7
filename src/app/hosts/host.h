// What every host of ui::Frame is: the window (app/hosts/host_glfw.h), capture's offscreen
// buffer (host_osmesa.h) and the page's canvas (host_web.h) each own a GL context with a
// default framebuffer and turn their platform's events into the frame's input, so the window's,
// capture's and the page's loops run a frame alike:
//   const sandbox::FrameInput input = host.beginFrame();
//   frame.run(state, input);          // ui::Frame, the same pixels on every host
//   host.endFrame();
#pragma once

#include "sandbox/frame_input.h"

namespace rotlab::app {

class Host {
public:
    virtual ~Host() = default;

    // Makes the host's GL context current on this thread.
    virtual void makeCurrent() = 0;
    // The default framebuffer's size in device pixels.
    virtual int framebufferWidth() const = 0;
    virtual int framebufferHeight() const = 0;

    // Takes the platform's events since the last frame and begins Dear ImGui's platform frame
    // (display, pointer, buttons, time): this frame's FrameInput, in logical pixels, its mouse
    // events those the arcball takes (sandbox::ArcballMouseRouter).
    virtual sandbox::FrameInput beginFrame() = 0;
    // Shows the frame drawn since beginFrame: the window swaps its buffers; the page's browser
    // and capture's buffer need nothing.
    virtual void endFrame() = 0;
};

}  // namespace rotlab::app
