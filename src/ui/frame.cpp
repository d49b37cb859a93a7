// ui::Frame: one frame of the sandbox. Set up (fonts, style), the panels, the three panes'
// 3D scenes, then Dear ImGui's draw data — in that order, every frame.
#include "ui/frame.h"

#include "render/gl.h"
#include "render/scene.h"
#include "ui/caption.h"
#include "ui/euler_scene.h"
#include "ui/demo_card.h"
#include "sandbox/input.h"
#include "sandbox/layout.h"
#include "ui/panel_style.h"
#include "ui/panels.h"
#include "sandbox/pane_view.h"
#include "sandbox/s3_view.h"

#include <backends/imgui_impl_opengl3.h>
#include <imgui.h>
#include <imgui_internal.h>

#include <cmath>
#include <cstdio>
#include <cstdint>
#include <filesystem>
#include <stdexcept>
#include <string_view>

namespace rotlab::ui {

namespace {

constexpr const char* kSansPath = "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf";
constexpr const char* kMonoPath = "/usr/share/fonts/truetype/dejavu/DejaVuSansMono.ttf";
constexpr const char* kBoldPath = "/usr/share/fonts/truetype/dejavu/DejaVuSans-Bold.ttf";
constexpr float kTitleScale = 1.25f;
// ImGui's default style is sized for its 13 px font; scale it with ours.
constexpr float kStyleBaseFont = 13.0f;

// Latin-1, Greek (α φ θ ω), punctuation (‖ −), super/subscripts (⁻¹ ᵀ), arrows, math
// operators (× · ≤), geometric shapes; zero-terminated, alive as long as the atlas.
constexpr ImWchar kGlyphRanges[] = {
    0x0020, 0x00FF, 0x0370, 0x03FF, 0x1D40, 0x1D40, 0x2000, 0x206F, 0x2070, 0x209F,
    0x2190, 0x21FF, 0x2200, 0x22FF, 0x25A0, 0x25FF, 0};

ImFont* addFont(const char* path, float size) {
    ImGuiIO& io = ImGui::GetIO();
    if (std::filesystem::exists(path)) {
        // One texel per pixel, glyphs on whole pixels: the atlas is then drawn texel for
        // pixel, so nearest sampling (rebuildFonts) shows exactly what bilinear would.
        ImFontConfig config;
        config.OversampleH = 1;
        config.PixelSnapH = true;
        return io.Fonts->AddFontFromFileTTF(path, size, &config, kGlyphRanges);
    }
    // fonts-dejavu-core missing: Dear ImGui's built-in font, scaled (ASCII only).
    ImFontConfig config;
    config.SizePixels = size;
    return io.Fonts->AddFontDefault(&config);
}

}  // namespace

struct Frame::Impl {
    render::SceneRenderer scene;
    sandbox::KeyCurveCache curveCache;  // the state's curves and |ω⃗′| plot, kept between frames
    sandbox::StateCodec codec;
    sandbox::DemoLibrary demos;
    UiFonts fonts;
    float builtFontSize = 0.0f;
    float builtPixelRatio = 0.0f;
    bool deviceObjectsCreated = false;  // the backend's shaders and buffers (rebuildFonts)
    std::vector<std::string> overwideToolbarGroups;  // the last frame's (drawToolbar)
    // Whether the S³ view was open, and for which demo, when last drawn: opening it (key S,
    // its toggle, a state or demo that has it) turns it to lay the path across the screen.
    bool s3Open = false;
    std::string s3Demo;
    void faceS3WhenOpened(sandbox::AppState& state) {
        if (state.showS3 && (!s3Open || state.demo != s3Demo)) {
            state.s3View =
                sandbox::s3ViewFacing(sandbox::buildS3View(state, curveCache.curves(state)), state.s3View);
        }
        s3Open = state.showS3;
        s3Demo = state.demo;
    }

    // Rebuild the font atlas and the backend's font texture for `size` logical pixels drawn at
    // `pixelRatio` device pixels each (between frames): the glyphs are rasterized at
    // size × pixelRatio and drawn at 1/pixelRatio, so text is sharp on a HiDPI screen while
    // every length the panels use stays logical.
    void rebuildFonts(float size, float pixelRatio) {
        ImGuiIO& io = ImGui::GetIO();
        io.Fonts->Clear();
        const float logicalSize = size;
        size = logicalSize * pixelRatio;
        // No baked anti-aliased line textures: they need bilinear sampling, the atlas is
        // sampled nearest (below); lines get their anti-aliasing from geometry instead.
        io.Fonts->Flags |= ImFontAtlasFlags_NoBakedLines;
        fonts.text = addFont(kSansPath, size);
        fonts.mono = addFont(kMonoPath, size);
        fonts.title = addFont(kBoldPath, std::round(size * kTitleScale));
        if (!io.Fonts->Build()) throw std::runtime_error("Dear ImGui: cannot build the font atlas");
        io.FontDefault = fonts.text;
        io.FontGlobalScale = 1.0f / pixelRatio;
        // The first build creates the backend's device objects, font texture included (left
        // to the first NewFrame, it would upload the atlas a second time and lose the texture
        // made here). Later builds replace only the font texture: the backend keeps the sizes
        // of its vertex and index buffers across DestroyDeviceObjects, so recreated buffers
        // would have no storage until a frame outgrew the old sizes, and every panel would
        // draw nothing (glBufferSubData past the end of an empty buffer).
        if (!deviceObjectsCreated) {
            if (!ImGui_ImplOpenGL3_CreateDeviceObjects()) {
                throw std::runtime_error("Dear ImGui: cannot create the OpenGL3 backend's objects");
            }
            deviceObjectsCreated = true;
        } else {
            ImGui_ImplOpenGL3_DestroyFontsTexture();
            if (!ImGui_ImplOpenGL3_CreateFontsTexture()) {
                throw std::runtime_error("Dear ImGui: cannot upload the font atlas");
            }
        }
        // Nearest sampling: llvmpipe fetches one texel per fragment instead of four, and every
        // Dear ImGui fragment samples the atlas (its solid shapes sample its white texel).
        glBindTexture(GL_TEXTURE_2D, static_cast<GLuint>(reinterpret_cast<std::intptr_t>(io.Fonts->TexID)));
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
        glBindTexture(GL_TEXTURE_2D, 0);
        ImGuiStyle style;
        ImGui::StyleColorsDark(&style);
        style.WindowRounding = 0.0f;
        style.WindowBorderSize = 1.0f;
        style.AntiAliasedLinesUseTex = false;  // see ImFontAtlasFlags_NoBakedLines above
        style.ScaleAllSizes(logicalSize / kStyleBaseFont);
        ImGui::GetStyle() = style;
        builtFontSize = logicalSize;
        builtPixelRatio = pixelRatio;
    }

    render::PaneScene paneScene(const sandbox::AppState& state, const sandbox::KeyCurves& curves,
                                sandbox::PaneKind pane, const sandbox::Layout& layout,
                                const sandbox::FrameInput& input) const {
        const Viewport& vp = layout.panes[sandbox::paneIndex(pane)];
        const sandbox::PaneCamera camera = sandbox::paneCamera(state.eye, vp);
        render::PaneScene s;
        s.viewport = sandbox::toFramebufferRect(vp, input.windowSize, input.framebufferWidth,
                                       input.framebufferHeight);
        s.clearViewport = false;  // run() has cleared the whole window
        s.view = camera.view;
        s.projection = camera.projection;
        s.object = sandbox::paneObjectMatrix(state, curves, pane, sandbox::shownTime(state));
        s.ghostA = state.keys.front().matrix();
        s.ghostB = state.keys.back().matrix();
        s.trail = sandbox::paneTrail(state, curves, pane);
        Vec3 tip{0.0};
        tip[sandbox::trailAxis(state)] = sandbox::kTrailAxisLength;
        s.trailCurrent = Vec3(s.object * glm::dvec4(tip, 1.0));
        if (pane == sandbox::PaneKind::EulerLerp) addEulerPaneExtras(state, curves, s);
        return s;
    }
};

Frame::Frame() : Frame(sandbox::StateCodec{}) {}

Frame::Frame(sandbox::StateCodec codec) : Frame(std::move(codec), sandbox::DemoLibrary{}) {}

Frame::Frame(sandbox::StateCodec codec, sandbox::DemoLibrary demos) {
    if (!ImGui_ImplOpenGL3_Init(render::kGlslVersion)) {
        throw std::runtime_error("Dear ImGui: the OpenGL3 backend did not initialize");
    }
    try {
        impl_ = std::make_unique<Impl>();
    } catch (...) {
        ImGui_ImplOpenGL3_Shutdown();
        throw;
    }
    impl_->codec = std::move(codec);
    impl_->demos = std::move(demos);
}

Frame::~Frame() {
    impl_.reset();
    ImGui_ImplOpenGL3_Shutdown();
}

void Frame::run(sandbox::AppState& state, const sandbox::FrameInput& input) {
    impl_->faceS3WhenOpened(state);  // before the input: a drag of the view starts from it
    state.fontSize = std::clamp(state.fontSize, kMinFontSize, kMaxFontSize);
    // The frame's layout, once: the arcball's presses, the shortcuts and the panels use it.
    sandbox::Layout layout = sandbox::frameLayout(state, input);
    sandbox::applyInput(state, input, layout);
    const float ratio = sandbox::pixelRatio(input);
    if (state.fontSize != impl_->builtFontSize || ratio != impl_->builtPixelRatio) {
        impl_->rebuildFonts(state.fontSize, ratio);
    }
    // Dear ImGui works in logical pixels, as the layout does; its backend scales the draw
    // lists to the framebuffer.
    ImGuiIO& io = ImGui::GetIO();
    io.DisplaySize = {toFloat(input.windowSize.x), toFloat(input.windowSize.y)};
    io.DisplayFramebufferScale = {ratio, ratio};

    ImGui_ImplOpenGL3_NewFrame();
    ImGui::NewFrame();
    handleShortcuts(state, impl_->codec, layout);
    handleDemoKeys(state, impl_->demos);
    // A key that changed what the layout depends on (the font, the inspector, the keys, the
    // pane, a pasted state or a demo) shows in this frame's panels.
    if (sandbox::layoutRequest(input.windowSize, state) != layout.request) {
        layout = sandbox::frameLayout(state, input);
    }

    // The panels first, so this frame's edits show in this frame's panes.
    impl_->overwideToolbarGroups = drawToolbar(state, layout, impl_->fonts, impl_->demos);
    drawTimeline(state, layout, impl_->fonts);
    drawPaneTabs(state, layout);
    drawInspector(state, impl_->curveCache, layout, impl_->fonts, impl_->codec);
    drawNumbers(state, impl_->curveCache, layout, impl_->fonts);
    if (input.drawCard) drawDemoCard(state, layout, impl_->fonts, impl_->demos);
    drawHelp(state, impl_->fonts);
    impl_->faceS3WhenOpened(state);  // opened by this frame's keys or toolbar
    drawOverlay(state, impl_->curveCache, layout, impl_->fonts);
    drawCaptions(input.captions, *impl_->fonts.title);
    ImGui::Render();

    glViewport(0, 0, input.framebufferWidth, input.framebufferHeight);
    glDisable(GL_SCISSOR_TEST);
    // One clear for the whole window, panes and panels alike (the panels draw no background;
    // drawOverlay's separator lines part them): cheaper under llvmpipe than one per pane.
    render::clearColorDepthStencil(render::kSceneBackground);
    const sandbox::KeyCurves& curves = impl_->curveCache.curves(state);  // after every panel's edits
    for (const sandbox::PaneKind pane : sandbox::kAllPanes) {
        if (!sandbox::isShown(layout, pane)) continue;
        if (state.showS3 && pane == sandbox::PaneKind::QuatPower) continue;  // the S³ view is drawn there
        impl_->scene.drawPane(impl_->paneScene(state, curves, pane, layout, input));
    }
    glViewport(0, 0, input.framebufferWidth, input.framebufferHeight);
    ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
}

namespace {

// The fixed panels are the "##" windows drawn this frame (Help sizes itself to its table).
bool isFixedPanel(const ImGuiWindow& window) {
    return window.WasActive && std::string_view(window.Name).substr(0, 2) == "##";
}

// What the window's items reached this frame (Dear ImGui's next ContentSize).
ImVec2 contentReached(const ImGuiWindow& window) {
    return {window.DC.CursorMaxPos.x - window.DC.CursorStartPos.x,
            window.DC.CursorMaxPos.y - window.DC.CursorStartPos.y};
}

}  // namespace

bool Frame::layoutSettled() const {
    for (const ImGuiWindow* window : ImGui::GetCurrentContext()->Windows) {
        if (!isFixedPanel(*window)) continue;
        const ImVec2 reached = contentReached(*window);
        // Dear ImGui floors the content size it keeps.
        if (IM_FLOOR(reached.x) != window->ContentSize.x || IM_FLOOR(reached.y) != window->ContentSize.y) {
            return false;
        }
    }
    return true;
}

std::vector<std::string> Frame::clippedPanels() const {
    std::vector<std::string> clipped = impl_->overwideToolbarGroups;
    const ImGuiContext& g = *ImGui::GetCurrentContext();
    for (const ImGuiWindow* window : g.Windows) {
        if (!isFixedPanel(*window)) continue;
        // What the items reached this frame, against the room inside the padding.
        const ImVec2 content = contentReached(*window);
        const float roomX = window->InnerRect.GetWidth() - 2.0f * window->WindowPadding.x;
        const float roomY = window->InnerRect.GetHeight() - 2.0f * window->WindowPadding.y;
        constexpr float kSlack = 1.0f;  // a pixel of rounding
        char what[160];
        if (content.x > roomX + kSlack && !window->ScrollbarX) {
            std::snprintf(what, sizeof what, "%s: %.0f px wide in %.0f, no horizontal scrollbar",
                          window->Name, static_cast<double>(content.x), static_cast<double>(roomX));
            clipped.emplace_back(what);
        }
        if (content.y > roomY + kSlack && !window->ScrollbarY) {
            std::snprintf(what, sizeof what, "%s: %.0f px tall in %.0f, no vertical scrollbar",
                          window->Name, static_cast<double>(content.y), static_cast<double>(roomY));
            clipped.emplace_back(what);
        }
    }
    return clipped;
}

}  // namespace rotlab::ui
