// RgbaImage and its CPU operations.
#include "render/image.h"

#include <algorithm>
#include <cstring>
#include <stdexcept>
#include <string>

namespace rotlab::render {
namespace {

std::size_t offsetOf(int width, int x, int y) {
    return 4 * (static_cast<std::size_t>(y) * static_cast<std::size_t>(width) +
                static_cast<std::size_t>(x));
}

}  // namespace

RgbaImage::RgbaImage(int width_, int height_, Rgba fill) : width(width_), height(height_) {
    if (width_ < 0 || height_ < 0) throw std::invalid_argument("RgbaImage: negative size");
    rgba.resize(offsetOf(width_, 0, height_));
    if (fill == Rgba{0, 0, 0, 0}) return;  // resize zero-filled already
    for (std::size_t i = 0; i < rgba.size(); i += 4) {
        rgba[i] = fill.r;
        rgba[i + 1] = fill.g;
        rgba[i + 2] = fill.b;
        rgba[i + 3] = fill.a;
    }
}

Rgba RgbaImage::pixel(int x, int y) const {
    const std::size_t i = offsetOf(width, x, y);
    return {rgba[i], rgba[i + 1], rgba[i + 2], rgba[i + 3]};
}

void RgbaImage::setPixel(int x, int y, Rgba color) {
    const std::size_t i = offsetOf(width, x, y);
    rgba[i] = color.r;
    rgba[i + 1] = color.g;
    rgba[i + 2] = color.b;
    rgba[i + 3] = color.a;
}

Rgba RgbaView::pixel(int x, int y) const {
    const std::uint8_t* p = row(y) + 4 * static_cast<std::ptrdiff_t>(x);
    return {p[0], p[1], p[2], p[3]};
}

RgbaView view(const RgbaImage& image) {
    return {image.rgba.data(), image.width, image.height,
            4 * static_cast<std::ptrdiff_t>(image.width)};
}

RgbaView crop(const RgbaView& pixels, const ImageRect& rect) {
    if (rect.x < 0 || rect.y < 0 || rect.width < 0 || rect.height < 0 ||
        rect.x + rect.width > pixels.width || rect.y + rect.height > pixels.height) {
        throw std::out_of_range("crop: rectangle outside the " + std::to_string(pixels.width) +
                                "x" + std::to_string(pixels.height) + " image");
    }
    return {pixels.row(rect.y) + 4 * static_cast<std::ptrdiff_t>(rect.x), rect.width, rect.height,
            pixels.rowStride};
}

RgbaImage toImage(const RgbaView& pixels) {
    RgbaImage image(pixels.width, pixels.height);
    const std::size_t rowBytes = 4 * static_cast<std::size_t>(pixels.width);
    for (int y = 0; y < pixels.height; ++y) {
        std::memcpy(image.rgba.data() + offsetOf(pixels.width, 0, y), pixels.row(y), rowBytes);
    }
    return image;
}

RgbaImage crop(const RgbaImage& image, const ImageRect& rect) {
    return toImage(crop(view(image), rect));
}

void paste(RgbaImage& target, const RgbaView& source, int x, int y) {
    const int x0 = std::max(x, 0), x1 = std::min(x + source.width, target.width);
    const int y0 = std::max(y, 0), y1 = std::min(y + source.height, target.height);
    if (x0 >= x1) return;
    const std::size_t rowBytes = 4 * static_cast<std::size_t>(x1 - x0);
    for (int row = y0; row < y1; ++row) {
        std::memcpy(target.rgba.data() + offsetOf(target.width, x0, row),
                    source.row(row - y) + 4 * static_cast<std::ptrdiff_t>(x0 - x), rowBytes);
    }
}

void fillRect(RgbaImage& image, const ImageRect& rect, Rgba color) {
    const int x0 = std::max(rect.x, 0), x1 = std::min(rect.x + rect.width, image.width);
    const int y0 = std::max(rect.y, 0), y1 = std::min(rect.y + rect.height, image.height);
    for (int row = y0; row < y1; ++row) {
        for (int column = x0; column < x1; ++column) image.setPixel(column, row, color);
    }
}

}  // namespace rotlab::render
