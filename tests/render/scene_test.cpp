// SceneRenderer under OSMesa: what the math predicts shows at the predicted pixels.
#include "app/hosts/host_osmesa.h"
#include "math/interpolation.h"
#include "math/power.h"
#include "math/quat.h"
#include "math/rbt.h"
#include "support/pixel_checks.h"
#include "render/gl.h"
#include "render/png.h"
#include "render/readback.h"
#include "render/geometry.h"
#include "render/scene.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <glm/ext/matrix_clip_space.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <memory>
#include <numbers>

namespace rotlab::render {
namespace {

using testing::countFacePixels;
using testing::faceName;
using testing::faceShownBy;

constexpr int kWidth = 240;
constexpr int kHeight = 180;

// One OSMesa context and one SceneRenderer for the whole suite (context creation dominates).
class Scene : public ::testing::Test {
protected:
    static void SetUpTestSuite() {
        host_ = std::make_unique<app::OsMesaHost>(kWidth, kHeight);
        renderer_ = std::make_unique<SceneRenderer>();
    }
    static void TearDownTestSuite() {
        renderer_.reset();
        host_.reset();
    }

    // A pane over the whole buffer, the eye on +z looking at the origin (the sandbox's default
    // eye without its lift), 40° vertical field of view.
    static PaneScene paneAt(const PixelRect& viewport, const Mat4& object) {
        PaneScene pane;
        pane.viewport = viewport;
        pane.view = inverse(Rbt{{0.0, 0.0, 4.0}, Quat::identity()}).matrix();
        pane.projection = glm::perspective(glm::radians(40.0),
                                           double(viewport.width) / double(viewport.height),
                                           0.1, 100.0);
        pane.object = object;
        pane.ghostA = pane.ghostB = object;
        pane.drawGhosts = false;
        return pane;
    }

    static RgbaImage draw(const PaneScene& pane) {
        renderer_->drawPane(pane);
        RgbaImage image = readFramebuffer(kWidth, kHeight);
        dump(image);
        return image;
    }

    // ROTLAB_TEST_DUMP_DIR=dir keeps each test's image as dir/<test>.png, to look at.
    static void dump(const RgbaImage& image) {
        const char* dir = std::getenv("ROTLAB_TEST_DUMP_DIR");
        if (dir == nullptr) return;
        const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
        std::ofstream(std::string(dir) + "/" + info->name() + ".png", std::ios::binary)
            << encodePngRgb(image, PngCompression::Fast);
    }

    static inline std::unique_ptr<app::OsMesaHost> host_;
    static inline std::unique_ptr<SceneRenderer> renderer_;
};

const PixelRect kWhole{0, 0, kWidth, kHeight};

TEST_F(Scene, IdentityObjectShowsBlueFaceToTheEye) {
    const RgbaImage image = draw(paneAt(kWhole, Mat4(1.0)));
    // The +Z face's centre projects to the viewport's centre; the triad's z arm covers the
    // exact centre, so look just beside it.
    EXPECT_EQ(faceShownBy(image.pixel(kWidth / 2 - 12, kHeight / 2 + 12)), CubeFace::PlusZ);
}

TEST_F(Scene, EachFaceTurnedToTheEyeShowsItsColour) {
    for (CubeFace face : kCubeFaces) {
        // R n = +z: the face's outward normal points at the eye.
        const Quat turn = fromTwoVectors(Vec3(faceNormal(face)), Vec3(0.0, 0.0, 1.0));
        const RgbaImage image = draw(paneAt(kWhole, toMat4(turn)));
        const auto shown = faceShownBy(image.pixel(kWidth / 2 - 12, kHeight / 2 - 12));
        EXPECT_EQ(shown, face) << "expected " << faceName(face) << ", got " << faceName(shown);
    }
}

TEST_F(Scene, DrawsOnlyInsideItsViewport) {
    glDisable(GL_SCISSOR_TEST);
    glClearColor(1.0f, 1.0f, 1.0f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    const PixelRect left{0, 0, kWidth / 3, kHeight};
    const RgbaImage image = draw(paneAt(left, Mat4(1.0)));
    // y is top-down in the image, bottom-up in GL; the pane spans the full height either way.
    for (int y = 0; y < kHeight; y += 7) {
        for (int x = kWidth / 3; x < kWidth; x += 7) {
            ASSERT_EQ(image.pixel(x, y), (Rgba{255, 255, 255, 255})) << x << "," << y;
        }
    }
    EXPECT_NE(image.pixel(kWidth / 6, kHeight / 2), (Rgba{255, 255, 255, 255}));
}

TEST_F(Scene, HostBufferReadInPlaceEqualsGlReadPixels) {
    const RgbaImage image = draw(paneAt(kWhole, toMat4(fromAxisAngle({1.0, 2.0, 0.5}, 0.7))));
    EXPECT_EQ(toImage(host_->finishedPixels()), image);
    // and a crop of the view is the crop of the image
    const ImageRect rect{30, 20, 100, 50};
    EXPECT_EQ(toImage(crop(host_->finishedPixels(), rect)), crop(image, rect));
}

TEST_F(Scene, LeavesStateAsImGuiExpects) {
    draw(paneAt(kWhole, Mat4(1.0)));
    EXPECT_FALSE(glIsEnabled(GL_DEPTH_TEST));
    EXPECT_FALSE(glIsEnabled(GL_SCISSOR_TEST));
    EXPECT_FALSE(glIsEnabled(GL_CULL_FACE));
    GLint program = -1, vertexArray = -1;
    glGetIntegerv(GL_CURRENT_PROGRAM, &program);
    glGetIntegerv(GL_VERTEX_ARRAY_BINDING, &vertexArray);
    EXPECT_EQ(program, 0);
    EXPECT_EQ(vertexArray, 0);
    EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
}

TEST_F(Scene, HalfwayMatrixLerpOfHalfTurnCoversFewerPixelsThanSlerp) {
    // A = I, B = 180° about y: M(½) = diag(0, 1, 0), a cube squashed to a sliver; slerp(½)
    // is a 90° turn, a whole cube. The sliver still draws (cofactor normals, no NaN).
    const Quat a = Quat::identity();
    const Quat b = fromAxisAngle({0.0, 1.0, 0.0}, 3.0);  // ~172°: a well-defined short way
    const MatrixLerp lerped = lerpMatrix(a, b, 0.5);
    const RgbaImage matrixImage = draw(paneAt(kWhole, Mat4(lerped.m)));
    const RgbaImage slerpImage = draw(paneAt(kWhole, toMat4(slerp(a, b, 0.5))));
    const int matrixPixels = countFacePixels(matrixImage, {0, 0, kWidth, kHeight});
    const int slerpPixels = countFacePixels(slerpImage, {0, 0, kWidth, kHeight});
    EXPECT_GT(matrixPixels, 0);
    EXPECT_LT(matrixPixels, slerpPixels / 2);
}

TEST_F(Scene, SingularObjectMatrixDrawsWithoutGlErrors) {
    Mat4 flat(1.0);
    flat[2][2] = 0.0;  // z collapsed to a square facing the eye: det = 0, M⁻ᵀ undefined,
                       // cof(M) = diag(0, 0, 1) still finite
    const RgbaImage image = draw(paneAt(kWhole, flat));
    EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
    EXPECT_GT(countFacePixels(image, {0, 0, kWidth, kHeight}), 0);
}

TEST_F(Scene, TrailMarkerDrawsInTrailColourAtItsPoint) {
    PaneScene pane = paneAt(kWhole, Mat4(1.0));
    pane.object = glm::translate(Mat4(1.0), Vec3(0.0, 0.0, -20.0));  // out of the way, behind
    pane.trail = {{-1.0, 0.0, 0.0}, {0.0, 0.0, 0.0}, {1.0, 0.0, 0.0}};
    pane.trailCurrent = {0.0, 0.0, 0.0};
    pane.trailColor = {1.0f, 0.0f, 1.0f, 1.0f};
    pane.drawGrid = false;
    const RgbaImage image = draw(pane);
    const Rgba centre = image.pixel(kWidth / 2, kHeight / 2);
    EXPECT_GT(centre.r, 60);
    EXPECT_GT(centre.b, 60);
    EXPECT_LT(centre.g, 20);
    // The trail passes through the centre row at a quarter of the width as well.
    const Rgba onTrail = image.pixel(kWidth / 2 - 40, kHeight / 2);
    EXPECT_EQ(onTrail, (Rgba{255, 0, 255, 255}));
}

TEST_F(Scene, GroundGridFadesFromItsCentreToItsRim) {
    // The eye straight above the grid's centre, looking down (−y), screen up = −z.
    PaneScene pane = paneAt(kWhole, glm::translate(Mat4(1.0), Vec3(0.0, 50.0, 0.0)));  // object behind the eye
    pane.view = inverse(Rbt{{0.0, 5.0, 0.0}, fromAxisAngle({1.0, 0.0, 0.0}, -std::numbers::pi / 2.0)}).matrix();
    const RgbaImage image = draw(pane);
    // The brightest green above the background within 2 px of where a point of the grid line
    // x = 0.5 projects: its contrast, which the fade (1 − r/3)² scales.
    auto contrastAt = [&](double z) {
        const glm::dvec4 clip = pane.projection * pane.view * glm::dvec4(0.5, kGroundHeight, z, 1.0);
        const int px = static_cast<int>(std::lround((clip.x / clip.w + 1.0) * 0.5 * kWidth - 0.5));
        const int py = static_cast<int>(std::lround((clip.y / clip.w + 1.0) * 0.5 * kHeight - 0.5));
        int best = 0;
        for (int y = py - 2; y <= py + 2; ++y) {
            for (int x = px - 2; x <= px + 2; ++x) {
                best = std::max(best, int(image.pixel(x, y).g) - int(std::lround(pane.clearColor.g * 255.0f)));
            }
        }
        return best;
    };
    const int nearCentre = contrastAt(0.25);  // r ≈ 0.56: (1 − r/3)² ≈ 0.66
    const int nearRim = contrastAt(-2.0);     // r ≈ 2.06: (1 − r/3)² ≈ 0.10
    EXPECT_GT(nearCentre, 30);
    EXPECT_GT(nearRim, 0);  // still drawn, faintly
    EXPECT_GT(nearCentre, 3 * nearRim);
}

}  // namespace
}  // namespace rotlab::render
