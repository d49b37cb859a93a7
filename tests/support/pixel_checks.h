// Helpers for the tests that look at pictures (render, capture, the window): which cube face
// a pixel shows, pixel counts by colour, the difference of two images, and a PNG file read
// back. Header-only: a test using it links rotlab_render.
#pragma once

#include "math/quat.h"
#include "render/geometry.h"
#include "render/image.h"
#include "render/png.h"
#include "support/temp_folder.h"

#include <glm/ext/matrix_clip_space.hpp>
#include <optional>
#include <string>

namespace rotlab::render::testing {

// The face whose albedo has the direction closest to the pixel's colour, if that direction is
// within `minCosine` of it: lighting only scales the albedo (ambient + diffuse, no specular),
// so the direction of (r, g, b) names the face. Grey background, grid and edges match none.
inline std::optional<CubeFace> faceShownBy(Rgba pixel, double minCosine = 0.985) {
    const glm::dvec3 c(pixel.r, pixel.g, pixel.b);
    const double length = glm::length(c);
    if (length < 20.0) return std::nullopt;  // too dark to tell
    std::optional<CubeFace> best;
    double bestCosine = minCosine;
    for (CubeFace face : kCubeFaces) {
        const glm::dvec3 albedo(faceColor(face));
        const double cosine = glm::dot(c, albedo) / (length * glm::length(albedo));
        if (cosine > bestCosine) {
            bestCosine = cosine;
            best = face;
        }
    }
    return best;
}

inline const char* faceName(std::optional<CubeFace> face) {
    if (!face) return "none";
    switch (*face) {
        case CubeFace::PlusX: return "+X red";
        case CubeFace::MinusX: return "-X cyan";
        case CubeFace::PlusY: return "+Y green";
        case CubeFace::MinusY: return "-Y magenta";
        case CubeFace::PlusZ: return "+Z blue";
        case CubeFace::MinusZ: return "-Z yellow";
    }
    return "?";
}

// Pixels of `rect` showing any cube face.
inline int countFacePixels(const RgbaImage& image, const ImageRect& rect) {
    int count = 0;
    for (int y = rect.y; y < rect.y + rect.height; ++y) {
        for (int x = rect.x; x < rect.x + rect.width; ++x) {
            if (faceShownBy(image.pixel(x, y))) ++count;
        }
    }
    return count;
}

// The largest per-channel difference between two images of the same size.
inline int maxChannelDifference(const RgbaImage& a, const RgbaImage& b) {
    int worst = 0;
    for (std::size_t i = 0; i < a.rgba.size(); ++i) {
        const int d = std::abs(int(a.rgba[i]) - int(b.rgba[i]));
        if (d > worst) worst = d;
    }
    return worst;
}

}  // namespace rotlab::render::testing

namespace rotlab::testing {

// The PNG file at `path`, decoded (render::decodePng's errors when it is not one).
inline render::RgbaImage readPng(const std::string& path) {
    return render::decodePng(readFile(path));
}

}  // namespace rotlab::testing
