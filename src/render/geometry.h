// The scene's meshes as plain vertex lists (no GL, so tests can check them): the cube with
// six coloured faces, its edges, the axis triad, the ground grid.
//
// Colour scheme (tests rely on it): a face's colour names its outward normal in object
// coordinates — +X red, −X cyan, +Y green, −Y magenta, +Z blue, −Z yellow (each axis's
// negative face is the complement of its positive one). The triad's arms are x red, y green,
// z blue, lighter than the faces so an arm reads against the face it leaves.
#pragma once

#include <array>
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
// A square grid of lines in the plane y = height, from −halfExtent to halfExtent every
// `step`, split into step-long segments whose alpha fades with distance from the centre;
// GL_LINES.
std::vector<LineVertex> groundGrid(float halfExtent, float step, float height,
                                   const glm::vec4& color);

}  // namespace rotlab::render
