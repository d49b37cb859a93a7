// RgbaImage: 8-bit RGBA pixels in memory, rows top-down (the PNG order), and the few CPU
// operations capture needs on them (crop, paste, fill). No GL.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

namespace rotlab::render {

struct Rgba {
    std::uint8_t r = 0, g = 0, b = 0, a = 255;
    friend constexpr bool operator==(const Rgba&, const Rgba&) = default;
};

// A rectangle in image pixels: top-left corner (x, y), y down.
struct ImageRect {
    int x = 0, y = 0, width = 0, height = 0;
};

struct RgbaImage {
    int width = 0;
    int height = 0;
    std::vector<std::uint8_t> rgba;  // 4·width·height bytes; pixel (x, y) at 4(y·width + x)

    RgbaImage() = default;
    // width × height pixels of `fill`. Throws std::invalid_argument for a negative size.
    RgbaImage(int width, int height, Rgba fill = {});

    // The pixel at column x, row y (row 0 on top). Precondition: inside the image.
    Rgba pixel(int x, int y) const;
    void setPixel(int x, int y, Rgba color);

    friend bool operator==(const RgbaImage&, const RgbaImage&) = default;
};

// A read-only window onto RGBA8 pixels owned elsewhere (an RgbaImage, an OSMesa buffer):
// row r (top-down) starts at data + r·rowStride bytes; a negative stride walks a bottom-up
// buffer top-down. Valid while the owner's pixels are.
struct RgbaView {
    const std::uint8_t* data = nullptr;
    int width = 0;
    int height = 0;
    std::ptrdiff_t rowStride = 0;

    const std::uint8_t* row(int y) const { return data + y * rowStride; }
    Rgba pixel(int x, int y) const;
};

// The whole image as a view.
RgbaView view(const RgbaImage& image);
// The pixels of `rect` (which must lie inside; std::out_of_range otherwise), no copy.
RgbaView crop(const RgbaView& pixels, const ImageRect& rect);
// A copy of the viewed pixels.
RgbaImage toImage(const RgbaView& pixels);
// The pixels of `rect` (which must lie inside `image`; std::out_of_range otherwise).
RgbaImage crop(const RgbaImage& image, const ImageRect& rect);
// Copies `source` into `target` with its top-left corner at (x, y), clipped to `target`.
void paste(RgbaImage& target, const RgbaView& source, int x, int y);
inline void paste(RgbaImage& target, const RgbaImage& source, int x, int y) {
    paste(target, view(source), x, y);
}
// Sets every pixel of `rect` (clipped to `image`) to `color`.
void fillRect(RgbaImage& image, const ImageRect& rect, Rgba color);

}  // namespace rotlab::render
