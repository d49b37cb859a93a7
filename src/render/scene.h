// SceneRenderer: draws one pane's 3D scene (CONTRACT between render/ and ui/; render/ owns
// the implementation). GL only: no GLFW, no ImGui. Needs a current GL 3.3 core context whose
// functions were loaded with loadGl().
#pragma once

#include "math/quat.h"
#include "render/geometry.h"  // the cube's colours and sizes (kTriadLength for the trail)

#include <array>
#include <glm/vec4.hpp>
#include <memory>
#include <vector>

namespace rotlab::render {

// A GL viewport in framebuffer pixels, origin bottom-left (glViewport's convention).
struct PixelRect {
    int x = 0, y = 0, width = 1, height = 1;
};

// The panes' background (and the sandbox window's, under its panels): a dark slate.
inline constexpr glm::vec4 kSceneBackground{0.11f, 0.12f, 0.14f, 1.0f};

// Clears colour to `color`, depth to 1 and stencil to 0 (inside the scissor when it is on).
// Stencil always, though nothing uses it: a depth-only clear of a packed depth-stencil
// buffer keeps each texel's stencil bits, a read-modify-write llvmpipe does 2–3× slower
// than the fill it does for both.
void clearColorDepthStencil(const glm::vec4& color);

// One gimbal ring (the Euler pane): a circle of `radius` about its turn's `axis` (0 x, 1 y,
// 2 z; coloured as the triad), in the world frame `frame`; highlighted rings are drawn wider
// with a light halo (the two that fall into one plane near gimbal lock).
struct GimbalRingDraw {
    Mat4 frame{1.0};
    int axis = 0;
    float radius = 1.3f;
    bool highlighted = false;
};

// Everything one pane shows, in world coordinates.
struct PaneScene {
    PixelRect viewport;             // where in the framebuffer (also the scissor)
    Mat4 view{1.0};                 // world → eye (the inverse of the eye's Rbt matrix)
    Mat4 projection{1.0};           // eye → clip
    Mat4 object{1.0};               // the interpolated object (may be a non-rotation: matrix lerp)
    Mat4 ghostA{1.0}, ghostB{1.0};  // key A and key B, drawn faint
    std::vector<Vec3> trail;        // a polyline (the tip of one axis for α ∈ [0, 1])
    Vec3 trailCurrent{0.0};         // the current point on it, marked
    glm::vec4 trailColor{1.0f, 0.85f, 0.2f, 1.0f};
    glm::vec4 clearColor = kSceneBackground;
    // Clear the viewport (clearColorDepthStencil) first. The sandbox's frame clears the whole window
    // once instead and sets false: llvmpipe fills a full clear at memset speed, but Mesa
    // draws a scissored clear as a quad, shaded and depth-tested.
    bool clearViewport = true;
    bool drawGrid = true;
    bool drawGhosts = true;
    // Gimbal rings (outermost first), drawn when ringCount > 0.
    std::array<GimbalRingDraw, 3> rings{};
    int ringCount = 0;
    // Extra ghost frames (the three turns one by one), drawn as the key ghosts are.
    std::array<Mat4, 3> extraGhosts{};
    int extraGhostCount = 0;
    // An axis drawn as a line through the object's centre (the turn in progress), when set.
    bool drawTurnAxis = false;
    Vec3 turnAxis{0.0};
    glm::vec4 turnAxisColor{1.0f, 1.0f, 1.0f, 0.9f};
};

class SceneRenderer {
public:
    // Compiles the programs (shaders/*.vert, *.frag, embedded at build time) and uploads the
    // meshes: a cube with six distinctly coloured faces, an axis triad, a ground grid.
    // Throws std::runtime_error with the GL info log on failure.
    SceneRenderer();
    ~SceneRenderer();
    SceneRenderer(const SceneRenderer&) = delete;
    SceneRenderer& operator=(const SceneRenderer&) = delete;

    // Clears the pane's viewport and draws grid, ghosts, object with triad, trail.
    // Leaves GL state as Dear ImGui's backend expects it to find it (no depth test,
    // scissor off, viewport = whole framebuffer restored by the caller).
    void drawPane(const PaneScene& pane);

private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

}  // namespace rotlab::render
