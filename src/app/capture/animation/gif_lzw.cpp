#include "app/capture/animation/gif_lzw.h"

#include <stdexcept>

namespace rotlab::app {

GifLzwEncoder::GifLzwEncoder(int minCodeSize) : minCodeSize_(minCodeSize) {
    if (minCodeSize < 2 || minCodeSize > 8) {
        throw std::invalid_argument("GifLzwEncoder: minimum code size must be 2..8");
    }
    clearCode_ = 1u << minCodeSize;
    endCode_ = clearCode_ + 1;
    table_.assign(std::size_t{kTableLimit + 1} << minCodeSize, 0);
}

void GifLzwEncoder::resetTable() {
    for (const std::uint32_t slot : used_) table_[slot] = 0;
    used_.clear();
    nextCode_ = endCode_ + 1;
    codeSize_ = minCodeSize_ + 1;
}

void GifLzwEncoder::begin(std::string& out) {
    out_ = &out;
    blockStart_ = out.size();
    out.push_back('\0');  // the first sub-block's length, set when it is complete
    blockFill_ = 0;
    bits_ = 0;
    bitCount_ = 0;
    prefix_ = kNoPrefix;
    resetTable();
    emit(clearCode_);
}

void GifLzwEncoder::putByte(std::uint8_t byte) {
    if (blockFill_ == 255) {  // full: its length stands, a new block begins
        (*out_)[blockStart_] = static_cast<char>(255);
        blockStart_ = out_->size();
        out_->push_back('\0');
        blockFill_ = 0;
    }
    out_->push_back(static_cast<char>(byte));
    ++blockFill_;
}

void GifLzwEncoder::emit(std::uint32_t code) {
    bits_ |= std::uint64_t{code} << bitCount_;
    bitCount_ += codeSize_;
    while (bitCount_ >= 8) {
        putByte(static_cast<std::uint8_t>(bits_ & 0xff));
        bits_ >>= 8;
        bitCount_ -= 8;
    }
    // The next code may not fit: widen (never past 12 bits, as nextCode_ stays ≤ 4095).
    if (nextCode_ >= (1u << codeSize_)) ++codeSize_;
}

void GifLzwEncoder::add(const std::uint8_t* indices, std::size_t count) {
    std::size_t i = 0;
    if (prefix_ == kNoPrefix) {
        if (count == 0) return;
        prefix_ = indices[i++];
    }
    std::uint32_t prefix = prefix_;
    const int shift = minCodeSize_;
    for (; i < count; ++i) {
        const std::uint32_t index = indices[i];
        const std::uint32_t slot = (prefix << shift) | index;
        const std::uint16_t known = table_[slot];
        if (known != 0) {  // the string prefix·index has a code: extend it
            prefix = known;
            continue;
        }
        emit(prefix);
        if (nextCode_ >= kTableLimit) {  // full: Clear, and start over
            emit(clearCode_);
            resetTable();
        } else {
            table_[slot] = static_cast<std::uint16_t>(nextCode_++);
            used_.push_back(slot);
        }
        prefix = index;
    }
    prefix_ = prefix;
}

void GifLzwEncoder::end() {
    if (prefix_ != kNoPrefix) emit(prefix_);
    emit(endCode_);
    while (bitCount_ > 0) {  // the last bits, zero-padded to a byte
        putByte(static_cast<std::uint8_t>(bits_ & 0xff));
        bits_ >>= 8;
        bitCount_ -= 8;
    }
    bitCount_ = 0;
    bits_ = 0;
    if (blockFill_ == 0) {
        out_->pop_back();  // no byte in the last block: no block
    } else {
        (*out_)[blockStart_] = static_cast<char>(blockFill_);
    }
    out_ = nullptr;
    prefix_ = kNoPrefix;
}

}  // namespace rotlab::app
