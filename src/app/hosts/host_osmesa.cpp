// OsMesaHost: dlopen libOSMesa, create a core context, bind it to a buffer in memory.
#include "app/hosts/host_osmesa.h"
#include "app/hosts/heap_tuning.h"

#include "render/gl.h"
// After glad: osmesa.h includes <GL/gl.h>, which glad's header has already stood in for.
#include <GL/osmesa.h>
#include <dlfcn.h>
#include <imgui.h>

#include <algorithm>
#include <cstdlib>
#include <cstring>
#include <stdexcept>

namespace rotlab::app {

// The OSMesa entry points, looked up with dlsym. The library stays loaded for the life of
// the process (no dlclose): Mesa registers exit-time cleanup that must find its code mapped.
struct OsMesaHost::Library {
    void* handle = nullptr;
    decltype(&OSMesaCreateContextAttribs) createContextAttribs = nullptr;
    decltype(&OSMesaDestroyContext) destroyContext = nullptr;
    decltype(&OSMesaMakeCurrent) makeCurrent = nullptr;
    decltype(&OSMesaGetProcAddress) getProcAddress = nullptr;
    decltype(&OSMesaGetIntegerv) getIntegerv = nullptr;
};

namespace {

// dlsym returns an object pointer; POSIX guarantees it converts to a function pointer.
template <typename Fn>
Fn lookUp(void* handle, const char* name) {
    void* symbol = dlsym(handle, name);
    if (symbol == nullptr) {
        throw OsMesaUnavailable(std::string("OSMesa unavailable: ") + name + " not found");
    }
    return reinterpret_cast<Fn>(symbol);
}

}  // namespace

std::string OsMesaHost::libraryName() {
    const char* override = std::getenv("ROTLAB_OSMESA_LIBRARY");
    return override != nullptr ? override : "libOSMesa.so.8";
}

OsMesaHost::OsMesaHost(int width, int height) : library_(std::make_unique<Library>()) {
    if (width <= 0 || height <= 0) throw std::invalid_argument("OSMesa buffer size must be positive");
    retainFreedHeapMemory();
    const std::string name = libraryName();
    // RTLD_LAZY: libOSMesa pulls in libLLVM; resolving all their functions up front (RTLD_NOW)
    // costs a noticeable share of a capture's start-up.
    library_->handle = dlopen(name.c_str(), RTLD_LAZY | RTLD_LOCAL);
    if (library_->handle == nullptr && std::getenv("ROTLAB_OSMESA_LIBRARY") == nullptr) {
        library_->handle = dlopen("libOSMesa.so", RTLD_LAZY | RTLD_LOCAL);
    }
    if (library_->handle == nullptr) {
        throw OsMesaUnavailable("OSMesa unavailable: cannot load " + name +
                                " (install libosmesa6)");
    }
    auto& lib = *library_;
    lib.createContextAttribs =
        lookUp<decltype(lib.createContextAttribs)>(lib.handle, "OSMesaCreateContextAttribs");
    lib.destroyContext = lookUp<decltype(lib.destroyContext)>(lib.handle, "OSMesaDestroyContext");
    lib.makeCurrent = lookUp<decltype(lib.makeCurrent)>(lib.handle, "OSMesaMakeCurrent");
    lib.getProcAddress = lookUp<decltype(lib.getProcAddress)>(lib.handle, "OSMesaGetProcAddress");
    lib.getIntegerv = lookUp<decltype(lib.getIntegerv)>(lib.handle, "OSMesaGetIntegerv");

    const int attributes[] = {OSMESA_FORMAT,
                              OSMESA_RGBA,
                              OSMESA_DEPTH_BITS,
                              24,
                              OSMESA_STENCIL_BITS,
                              8,
                              OSMESA_PROFILE,
                              OSMESA_CORE_PROFILE,
                              OSMESA_CONTEXT_MAJOR_VERSION,
                              3,
                              OSMESA_CONTEXT_MINOR_VERSION,
                              3,
                              0};
    context_ = lib.createContextAttribs(attributes, nullptr);
    if (context_ == nullptr) {
        throw OsMesaUnavailable("OSMesa unavailable: no OpenGL 3.3 core context");
    }
    resize(width, height);
    // OSMesaGetProcAddress is exactly a render::GetProcAddress: GlProc (*)(const char*).
    if (!render::loadGl(lib.getProcAddress)) {
        throw OsMesaUnavailable("OSMesa unavailable: loading OpenGL 3.3 core functions failed");
    }
    GLint viewportDims[2] = {0, 0};
    glGetIntegerv(GL_MAX_VIEWPORT_DIMS, viewportDims);
    GLint osmesaMaxWidth = 0, osmesaMaxHeight = 0;
    lib.getIntegerv(OSMESA_MAX_WIDTH, &osmesaMaxWidth);
    lib.getIntegerv(OSMESA_MAX_HEIGHT, &osmesaMaxHeight);
    maxWidth_ = std::min(viewportDims[0], osmesaMaxWidth > 0 ? osmesaMaxWidth : viewportDims[0]);
    maxHeight_ = std::min(viewportDims[1], osmesaMaxHeight > 0 ? osmesaMaxHeight : viewportDims[1]);
}

OsMesaHost::~OsMesaHost() {
    if (context_ != nullptr) library_->destroyContext(static_cast<OSMesaContext>(context_));
}

void OsMesaHost::resize(int width, int height) {
    if (width <= 0 || height <= 0 || (maxWidth_ > 0 && (width > maxWidth_ || height > maxHeight_))) {
        throw std::invalid_argument("OSMesa buffer size out of range");
    }
    // Not zero-filled: GL owns the contents, and touching 4·w·h fresh bytes costs page faults.
    auto buffer = std::make_unique_for_overwrite<unsigned char[]>(
        static_cast<std::size_t>(width) * static_cast<std::size_t>(height) * 4);
    if (!library_->makeCurrent(static_cast<OSMesaContext>(context_), buffer.get(),
                               GL_UNSIGNED_BYTE, width, height)) {
        throw OsMesaUnavailable("OSMesa unavailable: OSMesaMakeCurrent failed");
    }
    buffer_ = std::move(buffer);
    width_ = width;
    height_ = height;
}

render::RgbaView OsMesaHost::finishedPixels() const {
    glFinish();
    // OSMESA_Y_UP (the default): the buffer's first row is the bottom one.
    const std::ptrdiff_t rowBytes = 4 * static_cast<std::ptrdiff_t>(width_);
    return {buffer_.get() + rowBytes * (height_ - 1), width_, height_, -rowBytes};
}

void OsMesaHost::makeCurrent() {
    library_->makeCurrent(static_cast<OSMesaContext>(context_), buffer_.get(), GL_UNSIGNED_BYTE,
                          width_, height_);
}

void OsMesaHost::queueMouse(const std::vector<sandbox::MouseEvent>& events) {
    queued_.insert(queued_.end(), events.begin(), events.end());
}

sandbox::FrameInput OsMesaHost::frameInputAt(int width, int height, double ratio) {
    sandbox::FrameInput input;
    input.dtSeconds = kHeadlessFrameSeconds;
    input.windowSize = Vec2{static_cast<double>(width), static_cast<double>(height)} / ratio;
    input.framebufferWidth = width;
    input.framebufferHeight = height;
    return input;
}

sandbox::FrameInput OsMesaHost::beginFrame() {
    sandbox::FrameInput input = frameInputAt(width_, height_, pixelRatio_);
    ImGuiIO& io = ImGui::GetIO();
    std::array<bool, 3> pressedThisFrame{};
    for (const sandbox::MouseEvent& event : queued_) {
        pointer_ = event.position;
        hasPointer_ = true;
        const auto button = static_cast<std::size_t>(event.button);
        if (event.kind == sandbox::MouseEvent::Kind::Press) {
            buttonsDown_[button] = true;
            pressedThisFrame[button] = true;
        } else if (event.kind == sandbox::MouseEvent::Kind::Release) {
            buttonsDown_[button] = false;
        }
        if (arcballRouter_.accept(event, io.WantCaptureMouse)) input.mouse.push_back(event);
    }
    queued_.clear();
    io.DeltaTime = static_cast<float>(kHeadlessFrameSeconds);
    if (hasPointer_) io.MousePos = {static_cast<float>(pointer_.x), static_cast<float>(pointer_.y)};
    for (std::size_t b = 0; b < 3; ++b) io.MouseDown[b] = buttonsDown_[b] || pressedThisFrame[b];
    return input;
}

}  // namespace rotlab::app
