// OsMesaHost: a GL host with no display — an OSMesa context drawing into a buffer in memory
// (Mesa's llvmpipe on the CPU). The capture command and the render tests use it; the window
// uses the GLFW host. Both hand render::loadGl their own get-proc-address. Its input is a
// script's: the mouse events capture queues for each frame, fed to the Dear ImGui context
// the caller made as the GLFW backend would feed it.
//
// libOSMesa is opened at run time (dlopen), not linked: the binary starts (and the window
// runs) where it is missing, capture reports "OSMesa unavailable" instead of failing to load,
// and its exported gl* symbols never enter rotlab's symbol table.
#pragma once

#include "app/hosts/host.h"
#include "render/gl_context.h"
#include "render/image.h"
#include "sandbox/frame_input.h"

#include <array>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

namespace rotlab::app {

// libOSMesa missing, too old, or refusing a 3.3 core context.
class OsMesaUnavailable : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

// Every headless frame is one 60th of a second.
inline constexpr double kHeadlessFrameSeconds = 1.0 / 60.0;

class OsMesaHost final : public Host {
public:
    // The library dlopen() tries: $ROTLAB_OSMESA_LIBRARY when set (tests use it to simulate a
    // machine without OSMesa), else libOSMesa.so.8, then libOSMesa.so.
    static std::string libraryName();

    // Creates a core-profile context (≥ 3.3; Mesa 22.3 gives 4.5) with 24-bit depth and 8-bit
    // stencil over a width × height RGBA8 buffer, makes it current and loads GL through
    // OSMesaGetProcAddress. Throws OsMesaUnavailable, or std::invalid_argument for a
    // non-positive size.
    OsMesaHost(int width, int height);
    ~OsMesaHost() override;
    OsMesaHost(const OsMesaHost&) = delete;
    OsMesaHost& operator=(const OsMesaHost&) = delete;

    // The largest framebuffer this context can draw: min(GL_MAX_VIEWPORT_DIMS,
    // OSMESA_MAX_WIDTH/HEIGHT) per axis.
    int maxWidth() const { return maxWidth_; }
    int maxHeight() const { return maxHeight_; }

    // Re-binds the context to a new width × height buffer (contents undefined until drawn).
    // Throws std::invalid_argument outside 1..max.
    void resize(int width, int height);

    // The buffer's pixels, top-down, after glFinish (OSMesa copies the frame into the buffer
    // when GL finishes): the same pixels as render::readFramebuffer, read in place — no
    // glReadPixels, no copy. Valid until the next frame or resize.
    render::RgbaView finishedPixels() const;

    // Device pixels per logical pixel (capture --scale): a frame's window is the buffer's
    // size over it, in the frame's and the script's coordinates.
    void setPixelRatio(double ratio) { pixelRatio_ = ratio; }
    // The next frame's mouse events, in logical pixels (capture's --input script).
    void queueMouse(const std::vector<sandbox::MouseEvent>& events);
    // The input of a frame of width × height device pixels at `ratio` before its events (what
    // beginFrame hands out), for a layout wanted before the buffer has that size.
    static sandbox::FrameInput frameInputAt(int width, int height, double ratio);

    void makeCurrent() override;
    int framebufferWidth() const override { return width_; }
    int framebufferHeight() const override { return height_; }
    // frameInputAt this buffer and ratio, kHeadlessFrameSeconds long, with the queued events
    // those the arcball takes (the window's rule, sandbox::ArcballMouseRouter); the current
    // Dear ImGui context sees the pointer where the last event left it and a button down
    // while held or when pressed within the frame (as Dear ImGui's GLFW backend shows a click).
    sandbox::FrameInput beginFrame() override;
    // Nothing to show: the frame stays in the buffer.
    void endFrame() override {}

private:
    struct Library;
    std::unique_ptr<Library> library_;
    void* context_ = nullptr;
    std::unique_ptr<unsigned char[]> buffer_;
    int width_ = 0, height_ = 0;
    int maxWidth_ = 0, maxHeight_ = 0;
    double pixelRatio_ = 1.0;
    // The script's pointer: the next frame's events, where the pointer is, the buttons held.
    std::vector<sandbox::MouseEvent> queued_;
    Vec2 pointer_{0.0};
    bool hasPointer_ = false;
    std::array<bool, 3> buttonsDown_{};
    sandbox::ArcballMouseRouter arcballRouter_;
};

}  // namespace rotlab::app
