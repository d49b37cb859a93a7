// app/capture/animation/gif_lzw.h: the LZW data is byte for byte what giflib's own encoder (EGifPutLine)
// writes, over streams that exercise every code width, table resets and block boundaries;
// and giflib's decoder reads it back.
#include "app/capture/animation/gif_lzw.h"

#include <gif_lib.h>
#include <gtest/gtest.h>

#include <cstdint>
#include <random>
#include <string>
#include <vector>

namespace rotlab::app {
namespace {

int appendToString(GifFileType* gif, const GifByteType* bytes, int length) {
    static_cast<std::string*>(gif->UserData)->append(reinterpret_cast<const char*>(bytes),
                                                     static_cast<std::size_t>(length));
    return length;
}

struct Shape {
    int width, height;
};

// A GIF of one width × height image of `indices` with a 2^colourBits-entry table; its image
// data by giflib's EGifPutLine, or by GifLzwEncoder through EGifPutCode.
std::string encode(const std::vector<std::uint8_t>& indices, Shape shape, int colourBits,
                   bool ours) {
    std::string bytes;
    int error = 0;
    GifFileType* gif = EGifOpen(&bytes, appendToString, &error);
    EXPECT_NE(gif, nullptr);
    std::vector<GifColorType> colours(std::size_t{1} << colourBits);
    for (std::size_t i = 0; i < colours.size(); ++i) {
        colours[i] = {static_cast<GifByteType>(i), static_cast<GifByteType>(3 * i),
                      static_cast<GifByteType>(7 * i)};
    }
    ColorMapObject* map = GifMakeMapObject(static_cast<int>(colours.size()), colours.data());
    EXPECT_EQ(EGifPutScreenDesc(gif, shape.width, shape.height, colourBits, 0, map), GIF_OK);
    GifFreeMapObject(map);
    EXPECT_EQ(EGifPutImageDesc(gif, 0, 0, shape.width, shape.height, false, nullptr), GIF_OK);
    if (ours) {
        GifLzwEncoder lzw(std::max(2, colourBits));
        std::string blocks;
        lzw.begin(blocks);
        // In uneven pieces, as rows of a changed rectangle would come.
        std::size_t done = 0;
        for (std::size_t piece = 1; done < indices.size(); piece = piece * 3 + 1) {
            const std::size_t n = std::min(piece, indices.size() - done);
            lzw.add(indices.data() + done, n);
            done += n;
        }
        lzw.end();
        const auto* block = reinterpret_cast<const GifByteType*>(blocks.data());
        EXPECT_EQ(EGifPutCode(gif, lzw.minCodeSize(), block), GIF_OK);
        for (std::size_t at = std::size_t{block[0]} + 1; at < blocks.size(); at += block[at] + 1u) {
            EXPECT_EQ(EGifPutCodeNext(gif, block + at), GIF_OK);
        }
        EXPECT_EQ(EGifPutCodeNext(gif, nullptr), GIF_OK);
    } else {
        for (int y = 0; y < shape.height; ++y) {
            auto* row = const_cast<GifByteType*>(indices.data() + std::size_t(y) * shape.width);
            EXPECT_EQ(EGifPutLine(gif, row, shape.width), GIF_OK);
        }
    }
    EXPECT_EQ(EGifCloseFile(gif, &error), GIF_OK);
    return bytes;
}

struct Reader {
    const std::string* bytes;
    std::size_t at = 0;
};
int readFromString(GifFileType* gif, GifByteType* into, int length) {
    auto* reader = static_cast<Reader*>(gif->UserData);
    const std::size_t n = std::min<std::size_t>(static_cast<std::size_t>(length),
                                                reader->bytes->size() - reader->at);
    std::copy_n(reader->bytes->data() + reader->at, n, into);
    reader->at += n;
    return static_cast<int>(n);
}

// The indices giflib's decoder reads from the GIF's one image.
std::vector<std::uint8_t> decode(const std::string& bytes) {
    Reader reader{&bytes};
    int error = 0;
    GifFileType* gif = DGifOpen(&reader, readFromString, &error);
    EXPECT_NE(gif, nullptr);
    EXPECT_EQ(DGifSlurp(gif), GIF_OK);
    const SavedImage& image = gif->SavedImages[0];
    std::vector<std::uint8_t> indices(image.RasterBits,
                                      image.RasterBits + image.ImageDesc.Width * image.ImageDesc.Height);
    DGifCloseFile(gif, &error);
    return indices;
}

// Pixels of kind: uniform noise (the table fills and resets), runs of one colour (long
// strings, few codes) or a few colours in a repeating pattern.
std::vector<std::uint8_t> stream(std::size_t count, int colourBits, int kind, unsigned seed) {
    std::mt19937 random(seed);
    const unsigned colours = 1u << colourBits;
    std::vector<std::uint8_t> indices(count);
    std::uint8_t run = 0;
    for (std::size_t i = 0; i < count; ++i) {
        if (kind == 0) indices[i] = static_cast<std::uint8_t>(random() % colours);
        if (kind == 1) {
            if (random() % 40 == 0) run = static_cast<std::uint8_t>(random() % colours);
            indices[i] = run;
        }
        if (kind == 2) indices[i] = static_cast<std::uint8_t>((i / 3 + i % 7) % std::min(colours, 5u));
    }
    return indices;
}

TEST(GifLzw, WritesTheBytesGiflibsOwnEncoderWritesAndGiflibReadsThemBack) {
    const Shape shapes[] = {{1, 1}, {2, 1}, {17, 3}, {255, 1}, {300, 7}, {533, 120}, {1000, 300}};
    unsigned seed = 1;
    for (const int colourBits : {1, 2, 3, 5, 8}) {
        for (const Shape shape : shapes) {
            for (int kind = 0; kind < 3; ++kind) {
                const std::vector<std::uint8_t> indices =
                    stream(std::size_t(shape.width) * shape.height, colourBits, kind, seed++);
                const std::string theirs = encode(indices, shape, colourBits, false);
                const std::string ours = encode(indices, shape, colourBits, true);
                SCOPED_TRACE("colour bits " + std::to_string(colourBits) + ", " +
                             std::to_string(shape.width) + "x" + std::to_string(shape.height) +
                             ", kind " + std::to_string(kind));
                EXPECT_EQ(ours.size(), theirs.size());
                EXPECT_TRUE(ours == theirs);
                EXPECT_TRUE(decode(ours) == indices);
            }
        }
    }
}

TEST(GifLzw, RefusesAMinimumCodeSizeOutside2To8) {
    EXPECT_THROW(GifLzwEncoder(1), std::invalid_argument);
    EXPECT_THROW(GifLzwEncoder(9), std::invalid_argument);
    EXPECT_NO_THROW(GifLzwEncoder(2));
    EXPECT_NO_THROW(GifLzwEncoder(8));
}

}  // namespace
}  // namespace rotlab::app
