// PNG encoding to a byte buffer and decoding from one (libpng). Writing the bytes to disk is
// the app layer's job (app::writeFileAtomically: temporary file + rename).
#pragma once

#include "render/image.h"

#include <string>

namespace rotlab::render {

// How hard zlib works. Fast: level 1 with the Up filter (a 1600x900 frame in tens of ms; what
// capture writes). Small: level 9, adaptive filters (for files kept in git: goldens).
enum class PngCompression { Fast, Small };

// The PNG file bytes of `image` as 8-bit RGB: rotlab's frames are opaque, so alpha is
// dropped. Deterministic: no timestamps or text chunks. Throws std::runtime_error on failure.
std::string encodePngRgb(const RgbaImage& image, PngCompression compression);

// Decodes any PNG to 8-bit RGBA (alpha 255 where the file has none). Throws
// std::runtime_error naming libpng's reason for malformed bytes.
RgbaImage decodePng(const std::string& bytes);

}  // namespace rotlab::render
