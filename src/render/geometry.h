// The scene's meshes as plain vertex lists (no GL, so tests can check them): the cube with
// six coloured faces, its edges, the axis triad, the ground grid.
//
// Colour scheme (tests rely on it): a face's colour names its outward normal in object
// coordinates — +X red, −X cyan, +Y green, −Y magenta, +Z blue, −Z yellow (each axis's
// negative face is the complement of its positive one). The triad's arms are x red, y green,
// z blue, lighter than the faces so an arm reads against the face it leaves.
#pragma once

#include <array>
#include <cstdint>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>
#include <vector>

namespace rotlab::render {

// Object-space sizes shared with ui/ (the trail follows the tip of a triad arm).
inline constexpr float kCubeHalfExtent = 0.5f;  // the cube is [−½, ½]³
inline constexpr float kTriadLength = 1.0f;     // each arm runs from the origin to 1 along its axis
inline constexpr float kTriadHalfThickness = 0.03f;
inline constexpr float kGroundHeight = -1.25f;  // the grid's plane y = kGroundHeight (world)

enum class CubeFace { PlusX, MinusX, PlusY, MinusY, PlusZ, MinusZ };
inline constexpr std::array<CubeFace, 6> kCubeFaces = {CubeFace::PlusX,  CubeFace::MinusX,
                                                       CubeFace::PlusY,  CubeFace::MinusY,
                                                       CubeFace::PlusZ,  CubeFace::MinusZ};

// The face's albedo (linear RGB in [0, 1]) in the scheme above.
glm::vec3 faceColor(CubeFace face);
// The face's outward unit normal in object coordinates, e.g. PlusX → (1, 0, 0).
glm::vec3 faceNormal(CubeFace face);
// The triad arm's albedo: axis 0 x red, 1 y green, 2 z blue.
glm::vec3 triadColor(int axis);

struct LitVertex {
    glm::vec3 position;
    glm::vec3 normal;
    glm::vec3 color;
};

struct LineVertex {
    glm::vec3 position;
    glm::vec4 color;
};

// One corner of a wide line's quad. The vertex shader (line.vert) projects both ends and
// pushes the corner half a width across the segment and half a width past its own end, in
// pixels: corner = p + (w/2)(along · d + across · d⊥), d the unit screen direction p0 → p1.
struct WideLineVertex {
    glm::vec3 position;    // this end of the segment
    glm::vec3 otherEnd;    // the segment's other end
    glm::vec4 color;       // this end's colour
    glm::vec4 otherColor;  // the other end's (the colour where the near plane cuts the segment)
    glm::vec2 corner;      // (along, across): along −1 at p0, +1 at p1; across ±1
};

// 36 vertices (2 triangles per face, counter-clockwise seen from outside) of the cube
// [−h, h]³, each face flat with faceNormal and faceColor.
std::vector<LitVertex> cubeTriangles(float halfExtent);
// 24 vertices, the cube's 12 edges as GL_LINES pairs, all in `color`.
std::vector<LineVertex> cubeEdges(float halfExtent, const glm::vec4& color);
// The triad: three square-section arms (boxes) from the origin along +x, +y, +z, `length`
// long and 2·halfThickness thick, in triadColor; GL_TRIANGLES.
std::vector<LitVertex> triadTriangles(float length, float halfThickness);
// The triad as three GL_LINES segments from the origin, `length` long, in triadColor with
// alpha `opacity` (the ghosts' triads).
std::vector<LineVertex> triadLines(float length, float opacity);
// The ground grid: in the plane y = height, the lines x = k·step and z = k·step across the
// disc r = √(x² + z²) < radius, each one chord of it in `color`; GL_LINES. The line program
// fades it to the rim per fragment, alpha · (1 − r/radius)² (uFadeRadius).
std::vector<LineVertex> groundGrid(float radius, float step, float height,
                                   const glm::vec4& color);

// A gimbal ring: the unit circle in the plane z = 0 (about the z axis), `segments` chords
// in `color`; GL_LINES. The scene turns it onto each ring's axis and scales it.
std::vector<LineVertex> ringCircle(int segments, const glm::vec4& color);

// Each GL_LINES pair (p0, p1) of `segments` as the 4 corners of its quad, in the order
// p0 (−1, +1), p0 (−1, −1), p1 (+1, +1), p1 (+1, −1). Throws std::invalid_argument for an
// odd count.
std::vector<WideLineVertex> wideLineQuads(const std::vector<LineVertex>& segments);
// The polyline p0 p1 … p(n−1) in one colour as GL_LINES pairs (p0 p1, p1 p2, …): n − 1
// segments, none for n < 2.
std::vector<LineVertex> polylineSegments(const std::vector<glm::vec3>& points,
                                         const glm::vec4& color);
// The GL_TRIANGLES indices of `quads` wide-line quads: (4k, 4k+1, 4k+2), (4k+2, 4k+1, 4k+3)
// for quad k, the two triangles a strip of its 4 corners makes.
std::vector<std::uint32_t> wideLineIndices(std::size_t quads);

}  // namespace rotlab::render
