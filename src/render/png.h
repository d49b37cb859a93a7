// PNG encoding to a byte buffer and decoding from one (libpng). Writing the bytes to disk is
// the app layer's job (app::writeFileAtomically: temporary file + rename).
#pragma once

#include "render/image.h"

#include <string>

namespace rotlab::render {

// How hard zlib works. Fast: zlib level 1, no filter (for rotlab's flat-coloured frames the
// smallest and quickest of levels 1–3 × filters none/sub/up: a 1600x900 frame in ~13 ms,
// ~190 kB; what capture writes). Small: level 9, adaptive filters (~15x slower, ~same size).
enum class PngCompression { Fast, Small };

// The PNG file bytes of `image` as 8-bit RGB: rotlab's frames are opaque, so alpha is
// dropped (libpng strips it while writing: no RGB copy is made). Rows are read through the
// view, so a bottom-up buffer or a crop is encoded in place. Deterministic: no timestamps or
// text chunks. Throws std::runtime_error on failure.
std::string encodePngRgb(const RgbaView& pixels, PngCompression compression);
inline std::string encodePngRgb(const RgbaImage& image, PngCompression compression) {
    return encodePngRgb(view(image), compression);
}

// Decodes any PNG to 8-bit RGBA (alpha 255 where the file has none). Throws
// std::runtime_error naming libpng's reason for malformed bytes.
RgbaImage decodePng(const std::string& bytes);

}  // namespace rotlab::render
