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

TEST(GroundGrid, LiesInItsPlaneAndFadesToZeroAtTheRim) {
    const auto vertices = groundGrid(3.0f, 0.5f, -1.25f, {1, 1, 1, 0.5f});
    ASSERT_FALSE(vertices.empty());
    float centreAlpha = 0.0f;
    for (const LineVertex& v : vertices) {
        EXPECT_FLOAT_EQ(v.position.y, -1.25f);
        EXPECT_LE(std::abs(v.position.x), 3.0f);
        EXPECT_LE(std::abs(v.position.z), 3.0f);
        if (v.position.x == 0.0f && v.position.z == 0.0f) centreAlpha = v.color.a;
        if (std::abs(v.position.x) == 3.0f && std::abs(v.position.z) == 3.0f) {
            EXPECT_FLOAT_EQ(v.color.a, 0.0f);
        }
    }
    EXPECT_FLOAT_EQ(centreAlpha, 0.5f);
    EXPECT_THROW(groundGrid(3.0f, 0.0f, 0.0f, {}), std::invalid_argument);
}

}  // namespace
}  // namespace rotlab::render
