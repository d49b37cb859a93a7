// The scene's meshes: orientation, the colour scheme, sizes.
#include "render/geometry.h"

#include <gtest/gtest.h>

#include <glm/geometric.hpp>

namespace rotlab::render {
namespace {

TEST(CubeTriangles, EveryTriangleTurnsCounterClockwiseSeenFromOutside) {
    const auto vertices = cubeTriangles(0.5f);
    ASSERT_EQ(vertices.size(), 36u);
    for (std::size_t i = 0; i < vertices.size(); i += 3) {
        const glm::vec3 n = glm::cross(vertices[i + 1].position - vertices[i].position,
                                       vertices[i + 2].position - vertices[i].position);
        EXPECT_GT(glm::dot(n, vertices[i].normal), 0.0f) << "triangle " << i / 3;
        // and the face lies on its plane: p·n = h
        EXPECT_FLOAT_EQ(glm::dot(vertices[i].position, vertices[i].normal), 0.5f);
    }
}

TEST(CubeTriangles, EachFaceHasItsSchemeColourAndNormal) {
    const auto vertices = cubeTriangles(0.5f);
    for (std::size_t f = 0; f < 6; ++f) {
        const CubeFace face = kCubeFaces[f];
        for (std::size_t i = 6 * f; i < 6 * f + 6; ++i) {
            EXPECT_EQ(vertices[i].normal, faceNormal(face));
            EXPECT_EQ(vertices[i].color, faceColor(face));
        }
    }
}

TEST(FaceColor, SixFacesHaveSixClearlyDifferentHues) {
    for (CubeFace a : kCubeFaces) {
        for (CubeFace b : kCubeFaces) {
            if (a == b) continue;
            const glm::vec3 ca = glm::normalize(faceColor(a)), cb = glm::normalize(faceColor(b));
            EXPECT_LT(glm::dot(ca, cb), 0.9f);  // pixel classification needs > 0.985 to match
        }
    }
}

TEST(FaceColor, PositiveFacesAreRedGreenBlue) {
    const glm::vec3 x = faceColor(CubeFace::PlusX), y = faceColor(CubeFace::PlusY),
                    z = faceColor(CubeFace::PlusZ);
    EXPECT_GT(x.r, 2.0f * std::max(x.g, x.b));
    EXPECT_GT(y.g, 2.0f * std::max(y.r, y.b));
    EXPECT_GT(z.b, 2.0f * std::max(z.r, z.g));
}

TEST(TriadTriangles, ArmsReachTheirLengthAlongTheirOwnAxisOnly) {
    const auto vertices = triadTriangles(1.0f, 0.03f);
    ASSERT_EQ(vertices.size(), 3u * 36u);
    for (int axis = 0; axis < 3; ++axis) {
        float reach = 0.0f;
        for (std::size_t i = 36u * std::size_t(axis); i < 36u * std::size_t(axis) + 36u; ++i) {
            const glm::vec3& p = vertices[i].position;
            reach = std::max(reach, p[axis]);
            EXPECT_GE(p[axis], 0.0f);
            EXPECT_LE(std::abs(p[(axis + 1) % 3]), 0.03f);
            EXPECT_LE(std::abs(p[(axis + 2) % 3]), 0.03f);
            EXPECT_EQ(vertices[i].color, triadColor(axis));
        }
        EXPECT_FLOAT_EQ(reach, 1.0f);
    }
}

TEST(CubeEdges, TwelveEdgesOfLengthTwoHalfExtents) {
    const auto vertices = cubeEdges(0.5f, {1, 1, 1, 1});
    ASSERT_EQ(vertices.size(), 24u);
    for (std::size_t i = 0; i < 24; i += 2) {
        EXPECT_FLOAT_EQ(glm::length(vertices[i + 1].position - vertices[i].position), 1.0f);
    }
}

TEST(TriadLines, RunFromTheOriginAlongEachAxisInItsColour) {
    const auto vertices = triadLines(1.0f, 0.5f);
    ASSERT_EQ(vertices.size(), 6u);
    for (int axis = 0; axis < 3; ++axis) {
        glm::vec3 tip(0.0f);
        tip[axis] = 1.0f;
        EXPECT_EQ(vertices[2 * std::size_t(axis)].position, glm::vec3(0.0f));
        EXPECT_EQ(vertices[2 * std::size_t(axis) + 1].position, tip);
        EXPECT_EQ(vertices[2 * std::size_t(axis) + 1].color, glm::vec4(triadColor(axis), 0.5f));
    }
}

TEST(GroundGrid, IsOneChordOfTheDiscPerGridLineInItsPlane) {
    const float radius = 3.0f, step = 0.5f;
    const auto vertices = groundGrid(radius, step, -1.25f, {1, 1, 1, 0.5f});
    // x = k·step and z = k·step for |k| < 6: 11 lines each way, the tangents at |k| = 6 dropped.
    ASSERT_EQ(vertices.size(), 2u * 2u * 11u);
    for (std::size_t i = 0; i < vertices.size(); i += 2) {
        const glm::vec3 a = vertices[i].position, b = vertices[i + 1].position;
        EXPECT_FLOAT_EQ(a.y, -1.25f);
        EXPECT_FLOAT_EQ(b.y, -1.25f);
        // Both ends on the rim, the chord along one axis at a multiple of the step.
        EXPECT_NEAR(glm::length(glm::vec2(a.x, a.z)), radius, 1e-5f) << i;
        EXPECT_NEAR(glm::length(glm::vec2(b.x, b.z)), radius, 1e-5f) << i;
        const bool alongZ = a.x == b.x;
        const float fixed = alongZ ? a.x : a.z;
        EXPECT_TRUE(alongZ || a.z == b.z) << i;
        EXPECT_FLOAT_EQ(std::remainder(fixed, step), 0.0f) << i;
        EXPECT_EQ(vertices[i].color, glm::vec4(1, 1, 1, 0.5f));
    }
    EXPECT_THROW(groundGrid(3.0f, 0.0f, 0.0f, {}), std::invalid_argument);
    EXPECT_THROW(groundGrid(0.0f, 0.5f, 0.0f, {}), std::invalid_argument);
}

TEST(WideLineQuads, EachSegmentBecomesFourCornersThatKnowBothEnds) {
    const std::vector<LineVertex> segments = {{{0, 0, 0}, {1, 0, 0, 1}}, {{1, 2, 3}, {0, 1, 0, 0.5f}}};
    const auto corners = wideLineQuads(segments);
    ASSERT_EQ(corners.size(), 4u);
    const glm::vec2 expectedCorner[4] = {{-1, 1}, {-1, -1}, {1, 1}, {1, -1}};
    for (std::size_t i = 0; i < 4; ++i) {
        const LineVertex& self = segments[i / 2];
        const LineVertex& other = segments[1 - i / 2];
        EXPECT_EQ(corners[i].position, self.position) << i;
        EXPECT_EQ(corners[i].otherEnd, other.position) << i;
        EXPECT_EQ(corners[i].color, self.color) << i;
        EXPECT_EQ(corners[i].otherColor, other.color) << i;
        EXPECT_EQ(corners[i].corner, expectedCorner[i]) << i;
    }
    EXPECT_THROW(wideLineQuads({segments[0]}), std::invalid_argument);
}

TEST(PolylineSegments, JoinConsecutivePointsAndNeedTwoPoints) {
    const auto segments = polylineSegments({{0, 0, 0}, {1, 0, 0}, {1, 1, 0}}, {1, 1, 0, 1});
    ASSERT_EQ(segments.size(), 4u);
    EXPECT_EQ(segments[1].position, segments[2].position);  // the shared joint
    EXPECT_EQ(segments[3].position, glm::vec3(1, 1, 0));
    EXPECT_TRUE(polylineSegments({{0, 0, 0}}, {1, 1, 1, 1}).empty());
}

TEST(WideLineIndices, TwoTrianglesPerQuadCoverItsFourCornersOnce) {
    const auto indices = wideLineIndices(2);
    ASSERT_EQ(indices.size(), 12u);
    const std::vector<std::uint32_t> second(indices.begin() + 6, indices.end());
    EXPECT_EQ(second, (std::vector<std::uint32_t>{4, 5, 6, 6, 5, 7}));
    // The two triangles share the diagonal (corner 1, corner 2) and no other edge.
    EXPECT_EQ(indices[1], indices[4]);
    EXPECT_EQ(indices[2], indices[3]);
}

}  // namespace
}  // namespace rotlab::render
