// Inside app/capture/animation: what the format writers share, and each one's factory, which
// makeAnimationWriter (animation_writer.cpp) chooses from. Capture includes animation_writer.h
// only.
//   webp_writer.cpp   lossless, what WebPAnimEncoder writes, each changed rectangle encoded once
//   gif_writer.cpp    one palette for all frames (libimagequant, no dithering), giflib + gif_lzw
//   mp4_writer.cpp    raw RGBA piped to `ffmpeg -c:v libx264`, into a file without a name
//   animation_pipeline.cpp   the writer on a thread beside the rendering; the times it prints
#pragma once

#include "app/capture/animation/animation_writer.h"
#include "app/files/output_format.h"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstring>
#include <memory>
#include <stdexcept>
#include <string>

namespace rotlab::app {

// The longest a WebP frame may last: its duration has 24 bits (ms). Equal pictures in a row
// are merged into one frame up to this, then continue as a frame that changes nothing.
inline constexpr int kMaxWebPDurationMs = (1 << 24) - 1;
// A GIF frame's delay has 16 bits (1/100 s); GIF frames are never merged, so round(100 / fps)
// at the slowest --fps is the longest delay written.
static_assert(100.0 / kMinFps <= 65535.0, "a GIF frame's delay fits its 16 bits");
static_assert(1000.0 / kMinFps <= kMaxWebPDurationMs, "one WebP frame fits its 24 bits");

// A WebP frame's duration: max(1, round(1000 / fps)) ms.
inline int webpDurationMs(double fps) {
    return std::max(1, static_cast<int>(std::lround(1000.0 / fps)));
}
// A GIF frame's delay: max(1, round(100 / fps)) hundredths of a second.
inline int gifDelayCentiseconds(double fps) {
    return std::max(1, static_cast<int>(std::lround(100.0 / fps)));
}

// std::logic_error unless `frame` has the animation's size.
inline void checkFrameSize(const render::RgbaView& frame, const AnimationSettings& settings) {
    if (frame.width != settings.width || frame.height != settings.height) {
        throw std::logic_error("AnimationWriter: frame size differs from the animation's");
    }
}

// The smallest box (x, y, width, height) holding every element of a width × height grid at
// which two images differ; width 0 when they do not. rowA(y), rowB(y): row y of each, of
// `elementBytes`-byte elements; same(ra, rb, x): whether element x of those rows counts as
// equal. A row whose bytes are equal is skipped unread (so `same` must hold for equal bytes).
template <typename RowA, typename RowB, typename Same>
render::ImageRect differingBox(int width, int height, std::size_t elementBytes, RowA rowA,
                               RowB rowB, Same same) {
    int x0 = width, y0 = height, x1 = -1, y1 = -1;
    for (int y = 0; y < height; ++y) {
        const auto* ra = rowA(y);
        const auto* rb = rowB(y);
        if (std::memcmp(ra, rb, elementBytes * static_cast<std::size_t>(width)) == 0) continue;
        int first = 0, last = width - 1;
        while (first < width && same(ra, rb, first)) ++first;
        if (first == width) continue;  // the bytes differ, the elements count as equal
        while (same(ra, rb, last)) --last;
        x0 = std::min(x0, first);
        x1 = std::max(x1, last);
        y0 = std::min(y0, y);
        y1 = y;
    }
    if (x1 < 0) return {0, 0, 0, 0};
    return {x0, y0, x1 - x0 + 1, y1 - y0 + 1};
}

// differingBox of the width × height elements of `a` (row stride `width`) against those of
// `b` (row stride bStride), compared with ==: the WebP writer's ARGB words, the GIF writer's
// palette indices.
template <typename T>
render::ImageRect differingBox(const T* a, int width, int height, const T* b, int bStride) {
    return differingBox(
        width, height, sizeof(T), [&](int y) { return a + static_cast<std::size_t>(y) * width; },
        [&](int y) { return b + static_cast<std::size_t>(y) * bStride; },
        [](const T* ra, const T* rb, int x) { return ra[x] == rb[x]; });
}

// Throws UsageError "capture: cannot encode 'PATH' as FORMAT: WHY" (WHY null: "unknown error").
[[noreturn]] void failToEncode(const std::string& path, const char* format, const char* why);

// "capture: a GIF keeps every frame until its palette is made; N frames of WxH exceed 2 GiB"
// (kMaxGifFrameBytes), the start of both messages for a GIF too large.
std::string gifTooLargeMessage(long long frames, const AnimationSettings& settings);

// Each format's writer of `path` (see makeAnimationWriter).
std::unique_ptr<AnimationWriter> makeWebPWriter(const std::string& path, const AnimationSettings& settings,
                                                OutputTransaction& outputs);
std::unique_ptr<AnimationWriter> makeGifWriter(const std::string& path, const AnimationSettings& settings,
                                               OutputTransaction& outputs);
std::unique_ptr<AnimationWriter> makeMp4Writer(const std::string& path, const AnimationSettings& settings,
                                               OutputTransaction& outputs);

}  // namespace rotlab::app
