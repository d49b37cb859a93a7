// The full frame (`rotlab capture`, i.e. ui::Frame under OSMesa): pixels the math predicts.
#include "app/files/state_file.h"
#include "math/arcball.h"
#include "support/pixel_checks.h"
#include "support/run_process.h"
#include "support/temp_folder.h"
#include "sandbox/app_state.h"
#include "sandbox/layout.h"
#include "sandbox/pane_view.h"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <glm/gtc/constants.hpp>
#include <glm/trigonometric.hpp>

namespace rotlab::testing {
namespace {

using render::testing::countFacePixels;
using render::testing::faceShownBy;

constexpr int kWidth = 960;
constexpr int kHeight = 540;
constexpr float kFontSize = 10.0f;

const sandbox::Layout& layout() {
    static const sandbox::Layout l = sandbox::computeLayout({kWidth, kHeight}, kFontSize);
    return l;
}

// Captures `state` (through a state file, so the test and the capture agree on every field).
render::RgbaImage capture(const TempFolder& folder, const sandbox::AppState& state,
                          std::vector<std::string> extra = {}) {
    app::saveStateFile(folder / "state.json", state);
    std::vector<std::string> args = {"capture", "-o", folder / "frame.png", "--size", "960x540",
                                     "--font-size", "10", "--state", folder / "state.json"};
    args.insert(args.end(), extra.begin(), extra.end());
    const ProcessResult run = runRotlab(args);
    EXPECT_EQ(run.exitCode, 0) << run.err;
    return readPng(folder / "frame.png");
}

render::ImageRect paneRect(int pane) {
    const Viewport& v = layout().panes[static_cast<std::size_t>(pane)];
    return {static_cast<int>(v.x), static_cast<int>(v.y), static_cast<int>(v.width),
            static_cast<int>(v.height)};
}

// The trail's pixels in pane `pane`: its polyline projected through the pane's camera.
std::vector<Vec2> trailPixels(const sandbox::AppState& state, int pane) {
    const Viewport& v = layout().panes[static_cast<std::size_t>(pane)];
    const sandbox::PaneCamera camera = sandbox::paneCamera(state.eye, v);
    std::vector<Vec2> pixels;
    for (const Vec3& p : sandbox::paneTrail(state, sandbox::kAllPanes[static_cast<std::size_t>(pane)])) {
        const glm::dvec4 clip = camera.projection * camera.view * glm::dvec4(p, 1.0);
        pixels.push_back({v.x + (clip.x / clip.w + 1.0) / 2.0 * v.width,
                          v.y + (1.0 - clip.y / clip.w) / 2.0 * v.height});
    }
    return pixels;
}

// The distance from p to the polyline.
double distanceToPolyline(const Vec2& p, const std::vector<Vec2>& line) {
    double best = 1e300;
    for (std::size_t i = 0; i + 1 < line.size(); ++i) {
        const Vec2 d = line[i + 1] - line[i];
        const double t = std::clamp(glm::dot(p - line[i], d) / std::max(glm::dot(d, d), 1e-12), 0.0, 1.0);
        best = std::min(best, glm::length(p - (line[i] + t * d)));
    }
    return best;
}

// True when the 3x3 pixels around (x, y) all show `face`: away from face boundaries and
// lines, whose pixels move with the sub-pixel offset between the panes' centres.
bool sameFaceAround(const render::RgbaImage& image, int x, int y, render::CubeFace face) {
    for (int oy = -1; oy <= 1; ++oy) {
        for (int ox = -1; ox <= 1; ++ox) {
            if (faceShownBy(image.pixel(x + ox, y + oy)) != face) return false;
        }
    }
    return true;
}

class EveryPaneShowsTheKey : public ::testing::TestWithParam<double> {};

// At α = 0 matrix lerp, Euler lerp and slerp all give R_A (at α = 1, R_B): the same face at
// the same pixel relative to each pane's centre (the panes share the eye). Compared: pixels
// inside a face of pane 0 (not on a boundary or line: pane widths differ by up to a pixel,
// so those shift by half a pixel) and not within 4 px of any pane's trail, which differ by
// design.
TEST_P(EveryPaneShowsTheKey, SameFaceAtTheSamePixelInEachPane) {
    TempFolder folder;
    sandbox::AppState state;
    state.keys[0].r = fromAxisAngle(glm::normalize(Vec3(1.0, 1.0, 0.0)), glm::radians(40.0));
    state.keys[1].r = fromAxisAngle(glm::normalize(Vec3(0.0, 1.0, 1.0)), glm::radians(160.0));
    state.time = GetParam();
    // The Euler pane's gimbal rings (CaptureCli.GimbalRings...) would cover face pixels there
    // that the other panes show: this compares the objects alone.
    const render::RgbaImage image = capture(folder, state, {"--no-rings"});
    std::array<std::vector<Vec2>, sandbox::kPaneCount> trails;
    for (int pane = 0; pane < sandbox::kPaneCount; ++pane) trails[std::size_t(pane)] = trailPixels(state, pane);
    const render::ImageRect first = paneRect(0);
    int compared = 0, agreeing = 0;
    for (int dy = -first.height / 3; dy <= first.height / 3; dy += 2) {
        for (int dx = -first.width / 3; dx <= first.width / 3; dx += 2) {
            bool nearTrail = false;
            for (int pane = 0; pane < sandbox::kPaneCount; ++pane) {
                const render::ImageRect r = paneRect(pane);
                const Vec2 p(r.x + r.width / 2 + dx, r.y + r.height / 2 + dy);
                nearTrail = nearTrail || distanceToPolyline(p, trails[std::size_t(pane)]) < 4.0;
            }
            if (nearTrail) continue;
            const int x0 = first.x + first.width / 2 + dx, y0 = first.y + first.height / 2 + dy;
            const auto reference = faceShownBy(image.pixel(x0, y0));
            if (!reference || !sameFaceAround(image, x0, y0, *reference)) continue;
            for (int pane = 1; pane < sandbox::kPaneCount; ++pane) {
                const render::ImageRect r = paneRect(pane);
                ++compared;
                agreeing += faceShownBy(image.pixel(r.x + r.width / 2 + dx,
                                                    r.y + r.height / 2 + dy)) == reference;
            }
        }
    }
    EXPECT_GT(compared, 400);
    EXPECT_EQ(agreeing, compared) << agreeing << " of " << compared;
}

INSTANTIATE_TEST_SUITE_P(AtAlphaZeroAndOne, EveryPaneShowsTheKey, ::testing::Values(0.0, 1.0));

// A ≈ 180° pair: M(½) = (R_A + R_B)/2 is nearly singular (the cube a sliver) while slerp(½)
// is a rotation (a whole cube).
TEST(FramePixels, HalfwayMatrixLerpOfNearHalfTurnCoversFewerPixelsThanQuaternion) {
    TempFolder folder;
    sandbox::AppState state;
    state.keys[0].r = Quat::identity();
    state.keys[1].r = fromAxisAngle({0.0, 1.0, 0.0}, glm::radians(170.0));
    state.time = 0.5;
    const render::RgbaImage image = capture(folder, state);
    const int matrixPixels = countFacePixels(image, paneRect(0));
    const int quatPixels = countFacePixels(image, paneRect(2));
    EXPECT_GT(quatPixels, 1000);
    EXPECT_LT(matrixPixels, quatPixels / 2) << matrixPixels << " vs " << quatPixels;
}

// How many of 72 directions show the circle (c, r) as a ring brighter than 6 px inside and
// outside it.
int ringDirections(const render::RgbaImage& image, const Vec2& center, double radius) {
    auto brightness = [&](const Vec2& p, int spread) {
        int best = 0;
        for (int oy = -spread; oy <= spread; ++oy) {
            for (int ox = -spread; ox <= spread; ++ox) {
                const render::Rgba c = image.pixel(static_cast<int>(std::lround(p.x)) + ox,
                                                   static_cast<int>(std::lround(p.y)) + oy);
                best = std::max(best, c.r + c.g + c.b);
            }
        }
        return best;
    };
    int ring = 0;
    for (int i = 0; i < 72; ++i) {
        const double angle = i * 5.0 * 3.14159265358979 / 180.0;
        const Vec2 direction(std::cos(angle), std::sin(angle));
        const int on = brightness(center + radius * direction, 1);
        const int inside = brightness(center + (radius - 6.0) * direction, 0);
        const int outside = brightness(center + (radius + 6.0) * direction, 0);
        ring += on > inside + 30 && on > outside + 30;
    }
    return ring;
}

// The overlay's circle is math's screenCircle of the arcball sphere (key B's origin, the
// object sphere radius) through each pane's eye camera and viewport. A circle 15 % larger
// is not there (the check can fail).
TEST(FramePixels, ArcballCircleIsWhereScreenCirclePutsItInEachPane) {
    TempFolder folder;
    const sandbox::AppState state;
    // The Euler pane's gimbal rings are circles too (of radius 1.06–1.36): off, so only the
    // overlay's circle is looked for.
    const render::RgbaImage image = capture(folder, state, {"--no-rings"});
    const sandbox::ArcballSetup sphere = sandbox::arcballSetup(state);
    for (int pane = 0; pane < sandbox::kPaneCount; ++pane) {
        const Viewport& viewport = layout().panes[static_cast<std::size_t>(pane)];
        const sandbox::PaneCamera camera = sandbox::paneCamera(state.eye, viewport);
        const std::optional<ScreenCircle> circle = screenCircle(
            sphere.centerWorld, sphere.radius, camera.view, camera.projection, viewport);
        ASSERT_TRUE(circle.has_value());
        EXPECT_GE(ringDirections(image, circle->center, circle->radius), 58) << "pane " << pane;
        EXPECT_LE(ringDirections(image, circle->center, 1.15 * circle->radius), 20)
            << "pane " << pane;
    }
}

}  // namespace
}  // namespace rotlab::testing
