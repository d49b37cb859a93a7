// RgbaImage operations and PNG encode/decode.
#include "render/image.h"
#include "render/png.h"

#include <gtest/gtest.h>

#include <algorithm>

namespace rotlab::render {
namespace {

RgbaImage gradient(int width, int height) {
    RgbaImage image(width, height);
    for (int y = 0; y < height; ++y) {
        for (int x = 0; x < width; ++x) {
            image.setPixel(x, y, {static_cast<std::uint8_t>(x * 7), static_cast<std::uint8_t>(y * 5),
                                  static_cast<std::uint8_t>((x ^ y) & 0xff), 255});
        }
    }
    return image;
}

TEST(Crop, KeepsThePixelsOfTheRectangle) {
    const RgbaImage image = gradient(20, 10);
    const RgbaImage part = crop(image, {3, 2, 5, 4});
    ASSERT_EQ(part.width, 5);
    ASSERT_EQ(part.height, 4);
    for (int y = 0; y < 4; ++y) {
        for (int x = 0; x < 5; ++x) EXPECT_EQ(part.pixel(x, y), image.pixel(x + 3, y + 2));
    }
}

TEST(Crop, RejectsARectangleOutsideTheImage) {
    const RgbaImage image = gradient(20, 10);
    EXPECT_THROW(crop(image, {16, 0, 5, 4}), std::out_of_range);
    EXPECT_THROW(crop(image, {-1, 0, 5, 4}), std::out_of_range);
}

TEST(Paste, ClipsToTheTarget) {
    RgbaImage target(6, 6, {0, 0, 0, 255});
    paste(target, RgbaImage(4, 4, {9, 9, 9, 255}), 4, -2);
    EXPECT_EQ(target.pixel(4, 0), (Rgba{9, 9, 9, 255}));
    EXPECT_EQ(target.pixel(5, 1), (Rgba{9, 9, 9, 255}));
    EXPECT_EQ(target.pixel(5, 2), (Rgba{0, 0, 0, 255}));
    EXPECT_EQ(target.pixel(3, 0), (Rgba{0, 0, 0, 255}));
}

TEST(Png, RoundTripsEveryPixelAtBothCompressions) {
    const RgbaImage image = gradient(37, 23);
    for (PngCompression compression : {PngCompression::Fast, PngCompression::Small}) {
        EXPECT_EQ(decodePng(encodePngRgb(image, compression)), image);
    }
}

TEST(Png, EncodesABottomUpViewTopDown) {
    const RgbaImage image = gradient(16, 9);
    // The same pixels stored bottom-up, as OSMesa stores its buffer.
    std::vector<std::uint8_t> bottomUp(image.rgba.size());
    const std::size_t rowBytes = 4 * 16;
    for (std::size_t row = 0; row < 9; ++row) {
        std::copy_n(image.rgba.begin() + static_cast<std::ptrdiff_t>(rowBytes * row), rowBytes,
                    bottomUp.begin() + static_cast<std::ptrdiff_t>(rowBytes * (8 - row)));
    }
    const RgbaView flipped{bottomUp.data() + rowBytes * 8, 16, 9, -static_cast<std::ptrdiff_t>(rowBytes)};
    EXPECT_EQ(decodePng(encodePngRgb(flipped, PngCompression::Fast)), image);
    EXPECT_EQ(decodePng(encodePngRgb(crop(flipped, {2, 3, 5, 4}), PngCompression::Fast)),
              crop(image, {2, 3, 5, 4}));
}

TEST(Png, EncodingIsByteIdenticalAcrossRuns) {
    const RgbaImage image = gradient(64, 48);
    EXPECT_EQ(encodePngRgb(image, PngCompression::Fast), encodePngRgb(image, PngCompression::Fast));
}

TEST(Png, SmallCompressionIsNoLargerThanFast) {
    const RgbaImage image = gradient(64, 48);
    EXPECT_LE(encodePngRgb(image, PngCompression::Small).size(),
              encodePngRgb(image, PngCompression::Fast).size());
}

TEST(Png, DecodeNamesTheProblemForMalformedBytes) {
    EXPECT_THROW(decodePng("not a png"), std::runtime_error);
}

}  // namespace
}  // namespace rotlab::render
