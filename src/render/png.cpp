// PNG encode/decode with libpng.
#include "render/png.h"

#include <png.h>

#include <csetjmp>
#include <new>
#include <stdexcept>
#include <vector>

namespace rotlab::render {
namespace {

struct ByteSink {
    std::string bytes;
    bool outOfMemory = false;
};

// libpng's write callback. It must not throw through libpng's C frames, so a failed append
// is recorded and reported after png_write_end.
void appendToSink(png_structp png, png_bytep data, png_size_t length) {
    auto* sink = static_cast<ByteSink*>(png_get_io_ptr(png));
    if (sink->outOfMemory) return;
    try {
        sink->bytes.append(reinterpret_cast<const char*>(data), length);
    } catch (const std::bad_alloc&) {
        sink->outOfMemory = true;
    }
}

void flushNothing(png_structp) {}

// Runs libpng's write calls under its setjmp error handler. Only trivially destructible
// locals live in this frame, so a longjmp out of libpng skips no destructor.
bool writePng(ByteSink& sink, png_bytepp rows, int width, int height,
              PngCompression compression) {
    png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
    if (png == nullptr) return false;
    png_infop info = png_create_info_struct(png);
    if (info == nullptr) {
        png_destroy_write_struct(&png, nullptr);
        return false;
    }
    if (setjmp(png_jmpbuf(png))) {
        png_destroy_write_struct(&png, &info);
        return false;
    }
    png_set_write_fn(png, &sink, appendToSink, flushNothing);
    png_set_IHDR(png, info, static_cast<png_uint_32>(width), static_cast<png_uint_32>(height), 8,
                 PNG_COLOR_TYPE_RGB, PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT,
                 PNG_FILTER_TYPE_DEFAULT);
    if (compression == PngCompression::Fast) {
        png_set_compression_level(png, 1);
        png_set_filter(png, PNG_FILTER_TYPE_BASE, PNG_FILTER_NONE);
    } else {
        png_set_compression_level(png, 9);
        png_set_filter(png, PNG_FILTER_TYPE_BASE, PNG_ALL_FILTERS);
    }
    png_write_info(png, info);
    png_set_filler(png, 0, PNG_FILLER_AFTER);  // the rows are RGBA: drop each 4th byte
    png_write_image(png, rows);
    png_write_end(png, nullptr);
    png_destroy_write_struct(&png, &info);
    return true;
}

}  // namespace

std::string encodePngRgb(const RgbaView& pixels, PngCompression compression) {
    if (pixels.width <= 0 || pixels.height <= 0) {
        throw std::runtime_error("PNG: cannot encode an empty image");
    }
    // libpng's row pointers are non-const but it only reads them when writing.
    std::vector<png_bytep> rows(static_cast<std::size_t>(pixels.height));
    for (int y = 0; y < pixels.height; ++y) {
        rows[static_cast<std::size_t>(y)] = const_cast<png_bytep>(pixels.row(y));
    }
    ByteSink sink;
    sink.bytes.reserve(static_cast<std::size_t>(pixels.width) *
                       static_cast<std::size_t>(pixels.height) / 4);
    if (!writePng(sink, rows.data(), pixels.width, pixels.height, compression) ||
        sink.outOfMemory) {
        throw std::runtime_error("PNG: encoding failed");
    }
    return std::move(sink.bytes);
}

RgbaImage decodePng(const std::string& bytes) {
    png_image header{};
    header.version = PNG_IMAGE_VERSION;
    if (!png_image_begin_read_from_memory(&header, bytes.data(), bytes.size())) {
        throw std::runtime_error(std::string("PNG: ") + header.message);
    }
    header.format = PNG_FORMAT_RGBA;
    RgbaImage image(static_cast<int>(header.width), static_cast<int>(header.height));
    if (!png_image_finish_read(&header, nullptr, image.rgba.data(), 0, nullptr)) {
        std::string reason = header.message;
        png_image_free(&header);
        throw std::runtime_error("PNG: " + reason);
    }
    return image;
}

}  // namespace rotlab::render
