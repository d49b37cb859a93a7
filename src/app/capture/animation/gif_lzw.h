// GIF's LZW compression (GIF89a, appendix F), for the GIF writer (app/capture/animation/gif_writer.cpp):
// the very bytes giflib's EGifPutLine writes, from a dense code table instead of giflib's
// hash (4x faster: the 60 frames of scripts/bench-animation.sh took giflib 0.25 s).
// The writer hands the sub-blocks to giflib (EGifPutCode), which writes the rest of the file.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace rotlab::app {

// One image's LZW data at a time. Codes of (m + 1)..12 bits for m-bit indices, packed least
// significant bit first: Clear (2^m) first, a code per longest known string, a Clear
// whenever the next code would be 4095 (the table is reset), End (2^m + 1) last. The code
// width grows by a bit after a code is written while the next free code ≥ 2^width (giflib's
// rule, which every decoder follows). Output: GIF sub-blocks (a length byte, then at most
// 255 bytes), without the empty block that ends them.
class GifLzwEncoder {
public:
    // minCodeSize m: the colour table's bits, 2..8 (giflib's BitsPerPixel, at least 2).
    // std::invalid_argument outside.
    explicit GifLzwEncoder(int minCodeSize);

    // Starts an image whose sub-blocks are appended to `out` (kept until end()).
    void begin(std::string& out);
    // Appends `count` indices, each < 2^m, in raster order.
    void add(const std::uint8_t* indices, std::size_t count);
    // Writes the pending code, End and the last partial byte and block.
    void end();

    int minCodeSize() const { return minCodeSize_; }

private:
    void emit(std::uint32_t code);
    void putByte(std::uint8_t byte);
    void resetTable();

    static constexpr std::uint32_t kTableLimit = 4095;  // giflib's LZ_MAX_CODE
    static constexpr std::uint32_t kNoPrefix = 0xffffffffu;

    int minCodeSize_;
    std::uint32_t clearCode_, endCode_;
    std::vector<std::uint16_t> table_;  // code of (prefix, index) at prefix·2^m + index; 0: none
    std::vector<std::uint32_t> used_;   // the slots of table_ filled since the last reset
    std::uint32_t nextCode_ = 0;
    int codeSize_ = 0;
    std::uint32_t prefix_ = kNoPrefix;
    std::uint64_t bits_ = 0;  // pending bits, least significant first
    int bitCount_ = 0;
    std::string* out_ = nullptr;
    std::size_t blockStart_ = 0;  // offset of the current sub-block's length byte
    int blockFill_ = 0;
};

}  // namespace rotlab::app
