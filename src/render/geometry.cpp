// The scene's meshes as vertex lists.
#include "render/geometry.h"

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>
#include <glm/vec2.hpp>
#include <stdexcept>

namespace rotlab::render {
namespace {

// Appends one face of the box centre ± half as two triangles, counter-clockwise from outside:
// with u ⟂ n and v = n × u, (u, v, n) is right-handed, so corners (−u−v, u−v, u+v, −u+v) turn
// counter-clockwise seen from +n.
void appendFace(std::vector<LitVertex>& out, const glm::vec3& center, const glm::vec3& half,
                CubeFace face, const glm::vec3& color) {
    const glm::vec3 n = faceNormal(face);
    const glm::vec3 reference = std::abs(n.x) > 0.5f ? glm::vec3(0, 1, 0) : glm::vec3(1, 0, 0);
    const glm::vec3 u = glm::cross(reference, n);
    const glm::vec3 v = glm::cross(n, u);
    auto corner = [&](float su, float sv) { return center + half * (n + su * u + sv * v); };
    const glm::vec3 a = corner(-1, -1), b = corner(1, -1), c = corner(1, 1), d = corner(-1, 1);
    for (const glm::vec3& p : {a, b, c, a, c, d}) out.push_back({p, n, color});
}

// Appends the box [lo, hi] as 12 outward-facing triangles in one colour.
void appendBox(std::vector<LitVertex>& out, const glm::vec3& lo, const glm::vec3& hi,
               const glm::vec3& color) {
    for (CubeFace face : kCubeFaces) appendFace(out, 0.5f * (lo + hi), 0.5f * (hi - lo), face, color);
}

}  // namespace

glm::vec3 faceColor(CubeFace face) {
    switch (face) {
        case CubeFace::PlusX: return {0.88f, 0.16f, 0.14f};   // red
        case CubeFace::MinusX: return {0.10f, 0.85f, 0.80f};  // cyan
        case CubeFace::PlusY: return {0.20f, 0.78f, 0.22f};   // green
        case CubeFace::MinusY: return {0.84f, 0.20f, 0.84f};  // magenta
        case CubeFace::PlusZ: return {0.15f, 0.25f, 0.98f};   // blue
        case CubeFace::MinusZ: return {0.95f, 0.86f, 0.16f};  // yellow
    }
    throw std::invalid_argument("faceColor: not a face");
}

glm::vec3 faceNormal(CubeFace face) {
    switch (face) {
        case CubeFace::PlusX: return {1, 0, 0};
        case CubeFace::MinusX: return {-1, 0, 0};
        case CubeFace::PlusY: return {0, 1, 0};
        case CubeFace::MinusY: return {0, -1, 0};
        case CubeFace::PlusZ: return {0, 0, 1};
        case CubeFace::MinusZ: return {0, 0, -1};
    }
    throw std::invalid_argument("faceNormal: not a face");
}

glm::vec3 triadColor(int axis) {
    switch (axis) {
        case 0: return {1.00f, 0.45f, 0.40f};
        case 1: return {0.50f, 1.00f, 0.45f};
        case 2: return {0.45f, 0.62f, 1.00f};
        default: throw std::invalid_argument("triadColor: axis must be 0, 1 or 2");
    }
}

std::vector<LitVertex> cubeTriangles(float halfExtent) {
    std::vector<LitVertex> vertices;
    vertices.reserve(36);
    for (CubeFace face : kCubeFaces) {
        appendFace(vertices, glm::vec3(0.0f), glm::vec3(halfExtent), face, faceColor(face));
    }
    return vertices;
}

std::vector<LineVertex> cubeEdges(float halfExtent, const glm::vec4& color) {
    std::vector<LineVertex> vertices;
    vertices.reserve(24);
    const float h = halfExtent;
    for (int axis = 0; axis < 3; ++axis) {
        for (float s : {-h, h}) {
            for (float t : {-h, h}) {
                glm::vec3 from(0.0f), to(0.0f);
                from[axis] = -h;
                to[axis] = h;
                from[(axis + 1) % 3] = to[(axis + 1) % 3] = s;
                from[(axis + 2) % 3] = to[(axis + 2) % 3] = t;
                vertices.push_back({from, color});
                vertices.push_back({to, color});
            }
        }
    }
    return vertices;
}

std::vector<LitVertex> triadTriangles(float length, float halfThickness) {
    std::vector<LitVertex> vertices;
    vertices.reserve(3 * 36);
    for (int axis = 0; axis < 3; ++axis) {
        glm::vec3 lo(-halfThickness), hi(halfThickness);
        lo[axis] = 0.0f;
        hi[axis] = length;
        appendBox(vertices, lo, hi, triadColor(axis));
    }
    return vertices;
}

std::vector<LineVertex> triadLines(float length, float opacity) {
    std::vector<LineVertex> vertices;
    for (int axis = 0; axis < 3; ++axis) {
        glm::vec3 tip(0.0f);
        tip[axis] = length;
        const glm::vec4 color(triadColor(axis), opacity);
        vertices.push_back({glm::vec3(0.0f), color});
        vertices.push_back({tip, color});
    }
    return vertices;
}

std::vector<LineVertex> groundGrid(float radius, float step, float height,
                                   const glm::vec4& color) {
    if (!(step > 0.0f) || !(radius > 0.0f)) {
        throw std::invalid_argument("groundGrid: radius and step must be positive");
    }
    std::vector<LineVertex> vertices;
    const int cells = static_cast<int>(std::lround(radius / step));
    for (int line = -cells; line <= cells; ++line) {
        const float c = static_cast<float>(line) * step;
        // The chord of the disc at distance |c| from its centre: ±√(R² − c²).
        const float half = std::sqrt(std::max(radius * radius - c * c, 0.0f));
        if (!(half > 0.0f)) continue;  // |c| ≥ R: the rim's tangents are empty
        vertices.push_back({{c, height, -half}, color});
        vertices.push_back({{c, height, half}, color});
        vertices.push_back({{-half, height, c}, color});
        vertices.push_back({{half, height, c}, color});
    }
    return vertices;
}

std::vector<WideLineVertex> wideLineQuads(const std::vector<LineVertex>& segments) {
    if (segments.size() % 2 != 0) {
        throw std::invalid_argument("wideLineQuads: segments must come in pairs (GL_LINES)");
    }
    std::vector<WideLineVertex> corners;
    corners.reserve(2 * segments.size());
    for (std::size_t i = 0; i < segments.size(); i += 2) {
        const LineVertex& a = segments[i];
        const LineVertex& b = segments[i + 1];
        for (float across : {1.0f, -1.0f}) {
            corners.push_back({a.position, b.position, a.color, b.color, {-1.0f, across}});
        }
        for (float across : {1.0f, -1.0f}) {
            corners.push_back({b.position, a.position, b.color, a.color, {1.0f, across}});
        }
    }
    return corners;
}

std::vector<LineVertex> ringCircle(int segments, const glm::vec4& color) {
    std::vector<LineVertex> out;
    out.reserve(static_cast<std::size_t>(2 * segments));
    const double step = 2.0 * 3.14159265358979323846 / segments;
    for (int i = 0; i < segments; ++i) {
        const double t0 = i * step, t1 = (i + 1) * step;
        out.push_back({glm::vec3(std::cos(t0), std::sin(t0), 0.0), color});
        out.push_back({glm::vec3(std::cos(t1), std::sin(t1), 0.0), color});
    }
    return out;
}

std::vector<LineVertex> polylineSegments(const std::vector<glm::vec3>& points,
                                         const glm::vec4& color) {
    std::vector<LineVertex> segments;
    if (points.size() < 2) return segments;
    segments.reserve(2 * (points.size() - 1));
    for (std::size_t i = 0; i + 1 < points.size(); ++i) {
        segments.push_back({points[i], color});
        segments.push_back({points[i + 1], color});
    }
    return segments;
}

std::vector<std::uint32_t> wideLineIndices(std::size_t quads) {
    std::vector<std::uint32_t> indices;
    indices.reserve(6 * quads);
    for (std::size_t k = 0; k < quads; ++k) {
        const auto first = static_cast<std::uint32_t>(4 * k);
        for (std::uint32_t corner : {0u, 1u, 2u, 2u, 1u, 3u}) indices.push_back(first + corner);
    }
    return indices;
}

}  // namespace rotlab::render
