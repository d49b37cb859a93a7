// The GIF writer (animation_formats.h): one palette for every frame (libimagequant from
// the colours of all of them, no dithering), each frame the rectangle where it changed with
// unchanged pixels transparent, compressed by gif_lzw.h and framed by giflib.
#include "app/capture/animation/animation_formats.h"

#include "app/capture/animation/gif_lzw.h"
#include "app/cli/cli_args.h"

#include <gif_lib.h>
#include <libimagequant.h>

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <string>
#include <vector>

namespace rotlab::app {
namespace {

// libimagequant's objects, destroyed in reverse.
struct LiqAttr {
    liq_attr* p = liq_attr_create();
    ~LiqAttr() { if (p) liq_attr_destroy(p); }
};
struct LiqHistogram {
    liq_histogram* p;
    explicit LiqHistogram(const liq_attr* attr) : p(liq_histogram_create(attr)) {}
    ~LiqHistogram() { if (p) liq_histogram_destroy(p); }
};
struct LiqResult {
    liq_result* p = nullptr;
    ~LiqResult() { if (p) liq_result_destroy(p); }
};

// An RGBA pixel's colour as a 24-bit key: R | G << 8 | B << 16 (alpha ignored).
std::uint32_t rgbKey(const std::uint8_t* p) {
    return std::uint32_t{p[0]} | (std::uint32_t{p[1]} << 8) | (std::uint32_t{p[2]} << 16);
}

// The colours seen so far, each numbered in the order first seen (an open-addressing hash
// from the 24-bit key to the number), with its pixel count: the palette's histogram.
class ColourTable {
public:
    ColourTable() : slots_(kInitialSlots, kEmpty) {}

    // The number of `key`'s colour, adding `pixels` to its count.
    std::uint32_t count(std::uint32_t key, std::uint32_t pixels) {
        std::size_t mask = slots_.size() - 1;
        std::size_t at = hash(key) & mask;
        while (true) {
            const std::uint64_t slot = slots_[at];
            if (slot == kEmpty) break;
            if (static_cast<std::uint32_t>(slot) == key) {
                const auto id = static_cast<std::uint32_t>(slot >> 32);
                counts_[id] += pixels;
                return id;
            }
            at = (at + 1) & mask;
        }
        const auto id = static_cast<std::uint32_t>(keys_.size());
        keys_.push_back(key);
        counts_.push_back(pixels);
        slots_[at] = (std::uint64_t{id} << 32) | key;
        if (2 * keys_.size() > slots_.size()) grow();
        return id;
    }

    std::size_t size() const { return keys_.size(); }
    std::uint32_t key(std::uint32_t id) const { return keys_[id]; }
    std::uint64_t pixels(std::uint32_t id) const { return counts_[id]; }

private:
    static constexpr std::size_t kInitialSlots = 4096;  // a power of two
    static constexpr std::uint64_t kEmpty = ~std::uint64_t{0};

    static std::size_t hash(std::uint32_t key) { return (key * 0x9e3779b1u) >> 8; }
    void grow() {
        std::vector<std::uint64_t> old(slots_.size() * 2, kEmpty);
        old.swap(slots_);
        const std::size_t mask = slots_.size() - 1;
        for (const std::uint64_t slot : old) {
            if (slot == kEmpty) continue;
            std::size_t at = hash(static_cast<std::uint32_t>(slot)) & mask;
            while (slots_[at] != kEmpty) at = (at + 1) & mask;
            slots_[at] = slot;
        }
    }

    std::vector<std::uint64_t> slots_;  // id << 32 | key, or kEmpty
    std::vector<std::uint32_t> keys_;   // by id
    std::vector<std::uint64_t> counts_; // by id
};

int appendToString(GifFileType* gif, const GifByteType* bytes, int length) {
    static_cast<std::string*>(gif->UserData)->append(reinterpret_cast<const char*>(bytes),
                                                     static_cast<std::size_t>(length));
    return length;
}

// Frames are kept until the end (the one palette needs them all), but only where each
// differs from the one before, as runs: a word (run − 1) << 24 | colour number per run of
// at most 256 pixels of one colour, in raster order of the changed rectangle. So the flat
// UI keeps a few hundred kilobytes a frame, and never more than 4 bytes a pixel.
class GifWriter final : public AnimationWriter {
public:
    GifWriter(std::string path, const AnimationSettings& settings, OutputTransaction& outputs)
        : path_(std::move(path)), settings_(settings), outputs_(outputs),
          previous_(4 * static_cast<std::size_t>(settings.width) * settings.height) {}

    void addFrame(const render::RgbaView& frame) override {
        checkFrameSize(frame, settings_);
        const long long bytes = 4LL * settings_.width * settings_.height *
                                static_cast<long long>(frames_.size() + 1);
        if (bytes > kMaxGifFrameBytes) {
            throw UsageError(gifTooLargeMessage(static_cast<long long>(frames_.size() + 1), settings_));
        }
        Frame& kept = frames_.emplace_back();
        kept.rect = frames_.size() == 1 ? render::ImageRect{0, 0, frame.width, frame.height}
                                        : changedRect(frame);
        const render::ImageRect& r = kept.rect;
        const std::size_t rowBytes = 4 * static_cast<std::size_t>(settings_.width);
        std::uint32_t runKey = 0, run = 0;
        for (int y = r.y; y < r.y + r.height; ++y) {
            const std::uint8_t* row = frame.row(y) + 4 * r.x;
            std::memcpy(previous_.data() + y * rowBytes + 4 * r.x, row, 4 * std::size_t(r.width));
            for (int x = 0; x < r.width; ++x) {
                const std::uint32_t key = rgbKey(row + 4 * x);
                if (run != 0 && (key != runKey || run == kMaxRun)) {
                    kept.runs.push_back(((run - 1) << 24) | colours_.count(runKey, run));
                    run = 0;
                }
                runKey = key;
                ++run;
            }
        }
        if (run != 0) kept.runs.push_back(((run - 1) << 24) | colours_.count(runKey, run));
        kept.runs.shrink_to_fit();
    }

    void finish() override {
        // One palette from every frame's colours (each counted where it changed): colours
        // never flicker between frames. 255 colours: index 255 stays free for transparency.
        LiqAttr attr;
        if (attr.p == nullptr) fail("out of memory");
        liq_set_max_colors(attr.p, kPaletteColours);
        liq_set_speed(attr.p, kQuantizeSpeed);
        std::vector<liq_histogram_entry> entries(colours_.size());
        for (std::uint32_t id = 0; id < colours_.size(); ++id) {
            const std::uint32_t key = colours_.key(id);
            entries[id] = {{static_cast<unsigned char>(key & 0xff),
                            static_cast<unsigned char>((key >> 8) & 0xff),
                            static_cast<unsigned char>(key >> 16), 255},
                           static_cast<unsigned>(std::min<std::uint64_t>(colours_.pixels(id), UINT32_MAX))};
        }
        LiqHistogram histogram(attr.p);
        if (histogram.p == nullptr ||
            liq_histogram_add_colors(histogram.p, attr.p, entries.data(),
                                     static_cast<int>(entries.size()), 0.0) != LIQ_OK) {
            fail("cannot build the palette's histogram");
        }
        LiqResult result;
        if (liq_histogram_quantize(histogram.p, attr.p, &result.p) != LIQ_OK) {
            fail("cannot quantize the palette");
        }
        const liq_palette* palette = liq_get_palette(result.p);

        std::string bytes;
        int error = 0;
        GifFileType* gif = EGifOpen(&bytes, appendToString, &error);
        if (gif == nullptr) fail(GifErrorString(error));
        try {
            writeGif(gif, *palette);
        } catch (...) {
            EGifCloseFile(gif, &error);
            throw;
        }
        if (EGifCloseFile(gif, &error) != GIF_OK) fail(GifErrorString(error));
        outputs_.write(path_, bytes);
    }

private:
    static constexpr int kQuantizeSpeed = 6;  // libimagequant 1 (best) .. 10 (fastest)
    static constexpr int kPaletteColours = 255;
    static constexpr std::uint32_t kMaxRun = 256;

    struct Frame {
        render::ImageRect rect;           // where it differs from the frame before
        std::vector<std::uint32_t> runs;  // its pixels there: (run − 1) << 24 | colour number
    };

    // The smallest rectangle holding every pixel whose colour differs from previous_'s
    // (one pixel when none does).
    render::ImageRect changedRect(const render::RgbaView& frame) const {
        const std::size_t rowBytes = 4 * static_cast<std::size_t>(settings_.width);
        const render::ImageRect box = differingBox(
            settings_.width, settings_.height, 4, [&](int y) { return previous_.data() + y * rowBytes; },
            [&](int y) { return frame.row(y); },
            [](const std::uint8_t* a, const std::uint8_t* b, int x) {  // alpha ignored
                return rgbKey(a + 4 * x) == rgbKey(b + 4 * x);
            });
        if (box.width == 0) return {0, 0, 1, 1};
        return box;
    }

    void writeGif(GifFileType* gif, const liq_palette& palette) {
        // Global colour table: a power of two ≥ 2 entries holding the palette and the
        // transparent index after it, unused ones black.
        const int transparent = static_cast<int>(palette.count);
        int tableSize = 2, tableBits = 1;
        while (tableSize < transparent + 1) {
            tableSize *= 2;
            ++tableBits;
        }
        std::vector<GifColorType> colors(static_cast<std::size_t>(tableSize), GifColorType{0, 0, 0});
        for (unsigned i = 0; i < palette.count; ++i) {
            colors[i] = {palette.entries[i].r, palette.entries[i].g, palette.entries[i].b};
        }
        ColorMapObject* map = GifMakeMapObject(tableSize, colors.data());
        if (map == nullptr) fail("out of memory");
        EGifSetGifVersion(gif, true);
        const int screen = EGifPutScreenDesc(gif, settings_.width, settings_.height, 8, 0, map);
        GifFreeMapObject(map);
        if (screen != GIF_OK) fail(GifErrorString(gif->Error));
        putLoopExtension(gif);

        // Each colour's nearest palette entry, min over i of |c − pᵢ|² (ties: the lowest i):
        // no dithering (flat UI colours, no noise).
        std::vector<GifByteType> nearest(colours_.size());
        for (std::uint32_t id = 0; id < colours_.size(); ++id) {
            const std::uint32_t key = colours_.key(id);
            const long r = key & 0xff, g = (key >> 8) & 0xff, b = key >> 16;
            long bestDistance = -1;
            for (unsigned i = 0; i < palette.count; ++i) {
                const liq_color& p = palette.entries[i];
                const long dr = r - p.r, dg = g - p.g, db = b - p.b;
                const long distance = dr * dr + dg * dg + db * db;
                if (bestDistance < 0 || distance < bestDistance) {
                    nearest[id] = static_cast<GifByteType>(i);
                    bestDistance = distance;
                }
            }
        }

        // canvas: what a player shows after each frame. A frame repaints its rectangle,
        // shrunk to where the indices differ; pixels there that keep their index are
        // transparent (the canvas shows through), which compresses to almost nothing.
        const int w = settings_.width;
        std::vector<GifByteType> canvas(static_cast<std::size_t>(w) * settings_.height);
        std::vector<GifByteType> indices, line(static_cast<std::size_t>(w));
        GifLzwEncoder lzw(std::max(2, tableBits));
        std::string blocks;
        for (std::size_t f = 0; f < frames_.size(); ++f) {
            Frame& frame = frames_[f];
            const render::ImageRect& r = frame.rect;
            indices.resize(static_cast<std::size_t>(r.width) * r.height);
            GifByteType* out = indices.data();
            for (const std::uint32_t word : frame.runs) {
                const std::size_t run = (word >> 24) + 1;
                std::memset(out, nearest[word & 0xffffff], run);
                out += run;
            }
            frame.runs = {};  // no longer needed
            const bool first = f == 0;
            const render::ImageRect s = first ? r : changedIndices(indices, r, canvas);

            GraphicsControlBlock control{};
            control.DisposalMode = DISPOSE_DO_NOT;  // each frame paints over the one before
            control.UserInputFlag = false;
            control.DelayTime = gifDelayCentiseconds(settings_.fps);
            control.TransparentColor = first ? NO_TRANSPARENT_COLOR : transparent;
            GifByteType extension[4];
            const int extensionSize = static_cast<int>(EGifGCBToExtension(&control, extension));
            if (EGifPutExtension(gif, GRAPHICS_EXT_FUNC_CODE, extensionSize, extension) != GIF_OK ||
                EGifPutImageDesc(gif, s.x, s.y, s.width, s.height, false, nullptr) != GIF_OK) {
                fail(GifErrorString(gif->Error));
            }
            blocks.clear();
            lzw.begin(blocks);
            for (int y = s.y; y < s.y + s.height; ++y) {
                const GifByteType* from = indices.data() + std::size_t(y - r.y) * r.width + (s.x - r.x);
                GifByteType* shown = canvas.data() + std::size_t(y) * w + s.x;
                for (int x = 0; x < s.width; ++x) {
                    line[x] = !first && from[x] == shown[x] ? static_cast<GifByteType>(transparent)
                                                            : from[x];
                    shown[x] = from[x];
                }
                lzw.add(line.data(), static_cast<std::size_t>(s.width));
            }
            lzw.end();
            putBlocks(gif, lzw.minCodeSize(), blocks);
        }
    }

    // The part of `r` where `indices` (r's pixels) differ from the canvas; one pixel when
    // nowhere.
    static render::ImageRect changedIndices(const std::vector<GifByteType>& indices,
                                            const render::ImageRect& r,
                                            const std::vector<GifByteType>& canvas, int w) {
        const render::ImageRect box = differingBox(
            indices.data(), r.width, r.height, canvas.data() + std::size_t(r.y) * w + r.x, w);
        if (box.width == 0) return {r.x, r.y, 1, 1};
        return {r.x + box.x, r.y + box.y, box.width, box.height};
    }
    render::ImageRect changedIndices(const std::vector<GifByteType>& indices,
                                     const render::ImageRect& r,
                                     const std::vector<GifByteType>& canvas) const {
        return changedIndices(indices, r, canvas, settings_.width);
    }

    // The LZW sub-blocks of one image, then the empty block that ends them.
    void putBlocks(GifFileType* gif, int codeSize, const std::string& blocks) {
        const auto* block = reinterpret_cast<const GifByteType*>(blocks.data());
        if (EGifPutCode(gif, codeSize, block) != GIF_OK) fail(GifErrorString(gif->Error));
        for (std::size_t at = std::size_t{block[0]} + 1; at < blocks.size(); at += block[at] + 1u) {
            if (EGifPutCodeNext(gif, block + at) != GIF_OK) fail(GifErrorString(gif->Error));
        }
        if (EGifPutCodeNext(gif, nullptr) != GIF_OK) fail(GifErrorString(gif->Error));
    }

    void putLoopExtension(GifFileType* gif) {
        if (settings_.loop == 1) return;  // played once: no NETSCAPE2.0 block at all
        // NETSCAPE2.0: sub-block 1, then the number of repeats (0 = forever), little endian.
        const int repeats = settings_.loop == 0 ? 0 : settings_.loop - 1;
        const GifByteType application[] = {'N', 'E', 'T', 'S', 'C', 'A', 'P', 'E', '2', '.', '0'};
        const GifByteType loop[] = {1, static_cast<GifByteType>(repeats & 0xff),
                                    static_cast<GifByteType>((repeats >> 8) & 0xff)};
        if (EGifPutExtensionLeader(gif, APPLICATION_EXT_FUNC_CODE) != GIF_OK ||
            EGifPutExtensionBlock(gif, sizeof application, application) != GIF_OK ||
            EGifPutExtensionBlock(gif, sizeof loop, loop) != GIF_OK ||
            EGifPutExtensionTrailer(gif) != GIF_OK) {
            fail(GifErrorString(gif->Error));
        }
    }

    [[noreturn]] void fail(const char* why) const { failToEncode(path_, "GIF", why); }

    std::string path_;
    AnimationSettings settings_;
    OutputTransaction& outputs_;  // where finish() stages the file
    std::vector<std::uint8_t> previous_;  // the last frame's RGBA, top-down
    std::vector<Frame> frames_;
    ColourTable colours_;
};

}  // namespace

std::string gifTooLargeMessage(long long frames, const AnimationSettings& settings) {
    return "capture: a GIF keeps every frame until its palette is made; " + std::to_string(frames) +
           " frames of " + std::to_string(settings.width) + "x" + std::to_string(settings.height) +
           " exceed 2 GiB";
}

std::unique_ptr<AnimationWriter> makeGifWriter(const std::string& path, const AnimationSettings& settings,
                                               OutputTransaction& outputs) {
    return std::make_unique<GifWriter>(path, settings, outputs);
}

}  // namespace rotlab::app
