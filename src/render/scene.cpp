// SceneRenderer: one pane's 3D scene — opaque object, triad, edges, trail and its marker;
// then the translucent grid and the ghosts (key A, key B) as lines — inside the pane's viewport and scissor.
#include "render/scene.h"

#include "render/geometry.h"
#include "render/gl.h"
#include "render/gpu_mesh.h"
#include "render/shader_program.h"

#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/mat3x3.hpp>

namespace rotlab::render {
namespace {

// A key light above, right of and in front of the eye and a weaker fill from the left, so
// the faces a view shows differ in brightness and none is left at bare ambient. The largest
// total, 0.25 + |0.6 l_key + 0.22 l_fill| ≈ 0.88, stays below 1: no channel clips, so a
// pixel keeps its face's hue.
const glm::vec3 kKeyDirectionEye = glm::normalize(glm::vec3(0.35f, 0.75f, 0.55f));
const glm::vec3 kFillDirectionEye = glm::normalize(glm::vec3(-0.75f, -0.1f, 0.45f));
const glm::vec3 kLitStrengths{0.25f, 0.60f, 0.22f};     // ambient, key, fill
const glm::vec3 kUnlitStrengths{1.0f, 0.0f, 0.0f};      // the trail marker: its flat colour
constexpr float kGhostTriadOpacity = 0.75f;
constexpr float kGhostTriadWidthPixels = 2.0f;
constexpr float kEdgeWidthPixels = 1.5f;
constexpr float kTrailWidthPixels = 3.0f;
constexpr float kMarkerHalfExtent = 0.05f;
constexpr float kGridRadius = 3.0f;
constexpr float kGridStep = 0.5f;
const glm::vec4 kObjectEdgeColor{0.04f, 0.04f, 0.05f, 1.0f};
const glm::vec4 kGhostEdgeColor{0.92f, 0.92f, 0.95f, 0.45f};
const glm::vec4 kGridColor{0.62f, 0.64f, 0.68f, 0.55f};
constexpr int kRingSegments = 72;
constexpr float kRingWidthPixels = 3.0f;
constexpr float kRingHighlightWidthPixels = 5.0f;
constexpr float kRingHaloWidthPixels = 11.0f;
const glm::vec4 kRingHaloColor{1.0f, 0.95f, 0.55f, 0.45f};
constexpr float kTurnAxisWidthPixels = 2.5f;
constexpr double kTurnAxisHalfLength = 1.9;

// The rotation taking the circle's z = 0 plane (normal z) to the plane normal to `axis`.
glm::dmat4 ringBasis(int axis) {
    if (axis == 0) return glm::dmat4(glm::dvec4(0, 1, 0, 0), glm::dvec4(0, 0, 1, 0), glm::dvec4(1, 0, 0, 0), glm::dvec4(0, 0, 0, 1));
    if (axis == 1) return glm::dmat4(glm::dvec4(0, 0, 1, 0), glm::dvec4(1, 0, 0, 0), glm::dvec4(0, 1, 0, 0), glm::dvec4(0, 0, 0, 1));
    return glm::dmat4(1.0);
}

// cof(M) = det(M) M⁻ᵀ, columns (c1 × c2, c2 × c0, c0 × c1): the normal matrix without the
// division by det, so it stays finite when a matrix lerp is singular. Its sign flips with
// det; lit.vert normalizes and turns normals toward the eye.
glm::mat3 cofactor(const glm::dmat3& m) {
    return glm::mat3(glm::dmat3(glm::cross(m[1], m[2]), glm::cross(m[2], m[0]),
                                glm::cross(m[0], m[1])));
}

}  // namespace

struct SceneRenderer::Impl {
    ShaderProgram lit{"lit.vert", "lit.frag"};
    ShaderProgram line{"line.vert", "line.frag"};
    ShaderProgram gridLine{"grid.vert", "line.frag"};
    GpuMesh cube{cubeTriangles(kCubeHalfExtent)};
    GpuMesh objectEdges{wideLineQuads(cubeEdges(kCubeHalfExtent, kObjectEdgeColor))};
    GpuMesh ghostEdges{wideLineQuads(cubeEdges(kCubeHalfExtent, kGhostEdgeColor))};
    GpuMesh triad{triadTriangles(kTriadLength, kTriadHalfThickness)};
    GpuMesh ghostTriad{wideLineQuads(triadLines(kTriadLength, kGhostTriadOpacity))};
    GpuMesh grid{groundGrid(kGridRadius, kGridStep, kGroundHeight, kGridColor)};
    GpuMesh trail{std::vector<WideLineVertex>{}};
    std::array<GpuMesh, 3> rings{GpuMesh{wideLineQuads(ringCircle(kRingSegments, glm::vec4(triadColor(0), 1.0f)))},
                                 GpuMesh{wideLineQuads(ringCircle(kRingSegments, glm::vec4(triadColor(1), 1.0f)))},
                                 GpuMesh{wideLineQuads(ringCircle(kRingSegments, glm::vec4(triadColor(2), 1.0f)))}};
    GpuMesh ringHalo{wideLineQuads(ringCircle(kRingSegments, kRingHaloColor))};
    GpuMesh turnAxis{std::vector<WideLineVertex>{}};
    std::vector<glm::vec3> trailPoints;  // this frame's trail, reused from frame to frame

    // Draws `mesh` with the lit program: model M, opacity, optional solid colour, lighting.
    void drawLit(const GpuMesh& mesh, const PaneScene& pane, const glm::dmat4& model,
                 float opacity, const glm::vec4& solidColor,
                 const glm::vec3& strengths = kLitStrengths) const {
        const glm::dmat4 modelView = pane.view * model;
        lit.use();
        lit.set("uModelView", glm::mat4(modelView));
        lit.set("uProjection", glm::mat4(pane.projection));
        lit.set("uNormalMatrix", cofactor(glm::dmat3(modelView)));
        lit.set("uKeyDirectionEye", kKeyDirectionEye);
        lit.set("uFillDirectionEye", kFillDirectionEye);
        lit.set("uLightStrengths", strengths);
        lit.set("uOpacity", opacity);
        lit.set("uSolidColor", solidColor);
        mesh.draw();
    }

    // Draws the wide-line `mesh` with the line program, `widthPixels` wide, its alpha faded
    // to 0 at r = fadeRadius in its model's xz plane (0: no fade).
    void drawLines(const GpuMesh& mesh, const PaneScene& pane, const glm::dmat4& model,
                   float widthPixels, float fadeRadius = 0.0f) const {
        line.use();
        line.set("uModelViewProjection", glm::mat4(pane.projection * pane.view * model));
        line.set("uViewportSize", glm::vec2(static_cast<float>(pane.viewport.width),
                                            static_cast<float>(pane.viewport.height)));
        line.set("uWidthPixels", widthPixels);
        line.set("uFadeRadius", fadeRadius);
        mesh.draw();
    }
};

void clearColorDepthStencil(const glm::vec4& color) {
    glClearColor(color.r, color.g, color.b, color.a);
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    glDepthMask(GL_TRUE);
    glStencilMask(0xFF);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
}

SceneRenderer::SceneRenderer() : impl_(std::make_unique<Impl>()) {}
SceneRenderer::~SceneRenderer() = default;

void SceneRenderer::drawPane(const PaneScene& pane) {
    const PixelRect& v = pane.viewport;
    glViewport(v.x, v.y, v.width, v.height);
    glEnable(GL_SCISSOR_TEST);
    glScissor(v.x, v.y, v.width, v.height);
    if (pane.clearViewport) clearColorDepthStencil(pane.clearColor);

    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    glDisable(GL_CULL_FACE);
    // Blend colour only; keep the framebuffer's alpha (1 after the clear) for the ImGui pass.
    // The opaque part below (alpha 1 everywhere) draws unblended: the same pixels, without
    // reading the framebuffer back under every fragment.
    glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ZERO, GL_ONE);
    glDisable(GL_BLEND);
    const glm::vec4 vertexColors{0.0f};

    // Opaque: the object (faces pushed back so its edges win the depth test), triad, edges.
    glEnable(GL_POLYGON_OFFSET_FILL);
    glPolygonOffset(1.0f, 1.0f);
    impl_->drawLit(impl_->cube, pane, pane.object, 1.0f, vertexColors);
    glDisable(GL_POLYGON_OFFSET_FILL);
    impl_->drawLit(impl_->triad, pane, pane.object, 1.0f, vertexColors);
    impl_->drawLines(impl_->objectEdges, pane, pane.object, kEdgeWidthPixels);

    // The gimbal rings, opaque, around the object; a highlighted ring's translucent halo
    // first, depth-tested but not written, so the ring itself draws over it (at the same
    // depth the halo would z-fight the ring drawn first).
    for (int n = 0; n < pane.ringCount; ++n) {
        const GimbalRingDraw& ring = pane.rings[static_cast<std::size_t>(n)];
        const glm::dmat4 model = ring.frame * ringBasis(ring.axis) *
                                 glm::scale(glm::dmat4(1.0), glm::dvec3(ring.radius));
        if (ring.highlighted) {
            // Each pixel of the halo blends once: its segments' square caps overlap at every
            // joint, and blended twice there the halo would be beaded with darker dots. The
            // stencil marks this ring's pixels (the frame's clear zeroed it).
            glDepthMask(GL_FALSE);
            glEnable(GL_BLEND);
            glEnable(GL_STENCIL_TEST);
            glStencilMask(0xFF);
            glStencilFunc(GL_NOTEQUAL, n + 1, 0xFF);
            glStencilOp(GL_KEEP, GL_KEEP, GL_REPLACE);
            impl_->drawLines(impl_->ringHalo, pane, model, kRingHaloWidthPixels);
            glDisable(GL_STENCIL_TEST);
            glDisable(GL_BLEND);
            glDepthMask(GL_TRUE);
        }
        impl_->drawLines(impl_->rings[static_cast<std::size_t>(ring.axis)], pane, model,
                         ring.highlighted ? kRingHighlightWidthPixels : kRingWidthPixels);
    }

    // The trail and the marker at its current point.
    if (pane.trail.size() >= 2) {
        impl_->trailPoints.assign(pane.trail.begin(), pane.trail.end());
        impl_->trail.upload(wideLineQuads(polylineSegments(impl_->trailPoints, pane.trailColor)));
        impl_->drawLines(impl_->trail, pane, glm::dmat4(1.0), kTrailWidthPixels);
    }
    if (!pane.trail.empty()) {
        const glm::dmat4 marker =
            glm::scale(glm::translate(glm::dmat4(1.0), pane.trailCurrent),
                       glm::dvec3(kMarkerHalfExtent / kCubeHalfExtent));
        impl_->drawLit(impl_->cube, pane, marker, 1.0f, pane.trailColor, kUnlitStrengths);
    }

    // Translucent, after everything opaque, without writing depth.
    glDepthMask(GL_FALSE);
    glEnable(GL_BLEND);
    if (pane.drawGrid) {
        impl_->gridLine.use();
        impl_->gridLine.set("uModelViewProjection", glm::mat4(pane.projection * pane.view));
        impl_->gridLine.set("uFadeRadius", kGridRadius);
        impl_->grid.draw();
    }
    // The ghosts: key A's and key B's edges and triad as lines. Lines, not faces: the keys
    // share the object's centre, so translucent faces would band the object's own faces.
    if (pane.drawGhosts) {
        for (const glm::dmat4* ghost : {&pane.ghostA, &pane.ghostB}) {
            impl_->drawLines(impl_->ghostEdges, pane, *ghost, kEdgeWidthPixels);
            impl_->drawLines(impl_->ghostTriad, pane, *ghost, kGhostTriadWidthPixels);
        }
    }

    // The one-by-one ghosts and the turn's axis.
    for (int n = 0; n < pane.extraGhostCount; ++n) {
        const glm::dmat4& ghost = pane.extraGhosts[static_cast<std::size_t>(n)];
        impl_->drawLines(impl_->ghostEdges, pane, ghost, kEdgeWidthPixels);
        impl_->drawLines(impl_->ghostTriad, pane, ghost, kGhostTriadWidthPixels);
    }
    if (pane.drawTurnAxis) {
        const glm::vec3 centre(pane.object[3]);
        const glm::vec3 half(pane.turnAxis * kTurnAxisHalfLength);
        impl_->trailPoints.assign({centre - half, centre + half});
        impl_->turnAxis.upload(wideLineQuads(polylineSegments(impl_->trailPoints, pane.turnAxisColor)));
        impl_->drawLines(impl_->turnAxis, pane, glm::dmat4(1.0), kTurnAxisWidthPixels);
    }

    // Leave GL as Dear ImGui's backend expects to find it.
    glDepthMask(GL_TRUE);
    glDisable(GL_DEPTH_TEST);
    glDisable(GL_SCISSOR_TEST);
    glDisable(GL_BLEND);
    glBindVertexArray(0);
    glUseProgram(0);
}

}  // namespace rotlab::render
