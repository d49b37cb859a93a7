// The three animation writers behind app::AnimationWriter (see animation_writer.h).
//
// [SECTION] Formats  — stored frame durations
// [SECTION] WebP     — lossless, what WebPAnimEncoder writes, each changed rectangle encoded once
// [SECTION] GIF      — one palette for all frames (libimagequant, no dithering), giflib
// [SECTION] MP4      — raw RGBA piped to `ffmpeg -c:v libx264`, into a temporary file
// [SECTION] Pipeline — the writer on a thread beside the rendering; the times it prints
#include "app/capture/animation/animation_writer.h"

#include "app/cli/cli_args.h"
#include "app/capture/animation/gif_lzw.h"
#include "app/files/output_files.h"
#include "app/files/temporary_files.h"

#include <gif_lib.h>
#include <libimagequant.h>
#include <webp/encode.h>
#include <webp/mux.h>

#include <fcntl.h>
#include <sys/mman.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <cstdint>
#include <cstdio>
#include <condition_variable>
#include <cstring>
#include <deque>
#include <exception>
#include <filesystem>
#include <mutex>
#include <optional>
#include <thread>
#include <vector>

extern char** environ;

namespace rotlab::app {

// [SECTION] Formats ---------------------------------------------------------------------

namespace {

// The longest a WebP frame may last: its duration has 24 bits (ms). Equal pictures in a row
// are merged into one frame up to this, then continue as a frame that changes nothing.
constexpr int kMaxWebPDurationMs = (1 << 24) - 1;
// A GIF frame's delay has 16 bits (1/100 s); GIF frames are never merged, so round(100 / fps)
// at the slowest --fps is the longest delay written.
static_assert(100.0 / kMinFps <= 65535.0, "a GIF frame's delay fits its 16 bits");
static_assert(1000.0 / kMinFps <= kMaxWebPDurationMs, "one WebP frame fits its 24 bits");

int webpDurationMs(double fps) { return std::max(1, static_cast<int>(std::lround(1000.0 / fps))); }
int gifDelayCentiseconds(double fps) {
    return std::max(1, static_cast<int>(std::lround(100.0 / fps)));
}

void checkFrameSize(const render::RgbaView& frame, const AnimationSettings& settings) {
    if (frame.width != settings.width || frame.height != settings.height) {
        throw std::logic_error("AnimationWriter: frame size differs from the animation's");
    }
}

}  // namespace

void checkAnimationFits(OutputFormat format, const AnimationSettings& settings, long long frames) {
    if (format == OutputFormat::Gif &&
        4LL * settings.width * settings.height * frames > kMaxGifFrameBytes) {
        throw UsageError("capture: a GIF keeps every frame until its palette is made; " +
                         std::to_string(frames) + " frames of " + std::to_string(settings.width) +
                         "x" + std::to_string(settings.height) +
                         " exceed 2 GiB (use fewer frames, --pane or a smaller --size)");
    }
}

double storedFrameMilliseconds(OutputFormat format, double fps) {
    switch (format) {
        case OutputFormat::WebP: return webpDurationMs(fps);
        case OutputFormat::Gif: return 10.0 * gifDelayCentiseconds(fps);
        case OutputFormat::Png:
        case OutputFormat::Mp4: return 1000.0 / fps;
    }
    return 1000.0 / fps;
}

namespace {

// The smallest box (x, y, width, height in a's own coordinates) holding every element where
// the width × height rows of `a` (row stride `width`) differ from those of `b` (row stride
// bStride); width 0 when none does. The WebP writer compares RGBA pixels, the GIF writer
// palette indices.
template <typename T>
render::ImageRect differingBox(const T* a, int width, int height, const T* b, int bStride) {
    int x0 = width, y0 = height, x1 = -1, y1 = -1;
    for (int y = 0; y < height; ++y) {
        const T* ra = a + static_cast<std::size_t>(y) * width;
        const T* rb = b + static_cast<std::size_t>(y) * bStride;
        if (std::memcmp(ra, rb, sizeof(T) * static_cast<std::size_t>(width)) == 0) continue;
        int first = 0, last = width - 1;
        while (ra[first] == rb[first]) ++first;
        while (ra[last] == rb[last]) --last;
        x0 = std::min(x0, first);
        x1 = std::max(x1, last);
        y0 = std::min(y0, y);
        y1 = y;
    }
    if (x1 < 0) return {0, 0, 0, 0};
    return {x0, y0, x1 - x0 + 1, y1 - y0 + 1};
}

// [SECTION] WebP ------------------------------------------------------------------------

int appendToWebPString(const std::uint8_t* bytes, std::size_t size, const WebPPicture* picture) {
    static_cast<std::string*>(picture->custom_ptr)->append(reinterpret_cast<const char*>(bytes), size);
    return 1;
}

// What libwebp's WebPAnimEncoder writes for these opaque frames, with one lossless encode a
// frame instead of its two: it encodes each frame's changed rectangle once to be blended over
// the frame before (unchanged pixels transparent) and once over a canvas disposed to the
// background, and keeps the smaller, which for the UI is the first: on the benchmark's 60
// frames the file was byte for byte WebPAnimEncoder's, at 35 % less CPU. The first frame is
// whole; a frame equal to the one before adds its duration to it (a single frame left is
// written as a still image), as WebPAnimEncoder does, up to WebP's longest frame duration.
class WebPWriter final : public AnimationWriter {
public:
    WebPWriter(std::string path, const AnimationSettings& settings, OutputTransaction& outputs)
        : path_(std::move(path)), settings_(settings), outputs_(outputs),
          durationMs_(webpDurationMs(settings.fps)),
          current_(static_cast<std::size_t>(settings.width) * settings.height),
          previous_(current_.size()) {
        if (!WebPConfigInit(&config_) || !WebPConfigLosslessPreset(&config_, kLosslessLevel)) {
            fail("libwebp version mismatch");
        }
        config_.exact = 1;
    }

    void addFrame(const render::RgbaView& frame) override {
        checkFrameSize(frame, settings_);
        const int w = settings_.width, h = settings_.height;
        // As WebP's ARGB words, 0xAARRGGBB, every pixel opaque (the PNGs drop alpha too).
        for (int y = 0; y < h; ++y) {
            const std::uint8_t* p = frame.row(y);
            std::uint32_t* out = current_.data() + static_cast<std::size_t>(y) * w;
            for (int x = 0; x < w; ++x, p += 4) {
                out[x] = 0xff000000u | (std::uint32_t{p[0]} << 16) | (std::uint32_t{p[1]} << 8) | p[2];
            }
        }
        const bool first = frames_.empty();
        render::ImageRect r{0, 0, w, h};
        if (!first) {
            r = changedRect();
            if (r.width == 0 && frames_.back().durationMs <= kMaxWebPDurationMs - durationMs_) {
                frames_.back().durationMs += durationMs_;  // the same picture: it lasts longer
                return;
            }
            // The same picture past WebP's longest frame: one transparent pixel blended over
            // it holds it for this frame's time.
            if (r.width == 0) r = {0, 0, 1, 1};
        }
        // The rectangle, unchanged pixels transparent (0x00000000) over the frame before.
        sub_.resize(static_cast<std::size_t>(r.width) * r.height);
        for (int y = 0; y < r.height; ++y) {
            const std::size_t at = static_cast<std::size_t>(r.y + y) * w + r.x;
            const std::uint32_t* now = current_.data() + at;
            const std::uint32_t* before = previous_.data() + at;
            std::uint32_t* out = sub_.data() + static_cast<std::size_t>(y) * r.width;
            for (int x = 0; x < r.width; ++x) out[x] = !first && now[x] == before[x] ? 0u : now[x];
        }
        Frame& kept = frames_.emplace_back();
        kept.rect = r;
        kept.durationMs = durationMs_;
        kept.blend = !first;
        WebPPicture picture;
        if (!WebPPictureInit(&picture)) fail("libwebp version mismatch");
        picture.use_argb = 1;
        picture.width = r.width;
        picture.height = r.height;
        picture.argb = sub_.data();  // (ours: WebPPictureFree leaves it)
        picture.argb_stride = r.width;
        picture.writer = appendToWebPString;
        picture.custom_ptr = &kept.bitstream;
        const int ok = WebPEncode(&config_, &picture);
        const WebPEncodingError error = picture.error_code;
        WebPPictureFree(&picture);
        if (!ok) fail(("libwebp error " + std::to_string(static_cast<int>(error))).c_str());
        std::swap(current_, previous_);
    }

    void finish() override {
        WebPMux* mux = WebPMuxNew();
        if (mux == nullptr) fail("out of memory");
        WebPData data;
        WebPDataInit(&data);
        const bool still = frames_.size() == 1;
        bool ok = true;
        if (still) {
            const WebPData image{reinterpret_cast<const std::uint8_t*>(frames_[0].bitstream.data()),
                                 frames_[0].bitstream.size()};
            ok = WebPMuxSetImage(mux, &image, 0) == WEBP_MUX_OK;
        } else {
            const WebPMuxAnimParams params{0xff000000u, settings_.loop};  // opaque black
            ok = WebPMuxSetCanvasSize(mux, settings_.width, settings_.height) == WEBP_MUX_OK &&
                 WebPMuxSetAnimationParams(mux, &params) == WEBP_MUX_OK;
            for (const Frame& frame : frames_) {
                if (!ok) break;
                WebPMuxFrameInfo info{};
                info.bitstream = {reinterpret_cast<const std::uint8_t*>(frame.bitstream.data()),
                                  frame.bitstream.size()};
                info.x_offset = frame.rect.x;
                info.y_offset = frame.rect.y;
                info.duration = frame.durationMs;
                info.id = WEBP_CHUNK_ANMF;
                info.dispose_method = WEBP_MUX_DISPOSE_NONE;
                info.blend_method = frame.blend ? WEBP_MUX_BLEND : WEBP_MUX_NO_BLEND;
                ok = WebPMuxPushFrame(mux, &info, 0) == WEBP_MUX_OK;
            }
        }
        ok = ok && WebPMuxAssemble(mux, &data) == WEBP_MUX_OK;
        WebPMuxDelete(mux);
        if (!ok) {
            WebPDataClear(&data);
            fail("cannot assemble the animation");
        }
        const std::string bytes(reinterpret_cast<const char*>(data.bytes), data.size);
        WebPDataClear(&data);
        outputs_.write(path_, bytes);
    }

private:
    // libwebp's lossless effort 0..9: 1 keeps encoding well under half the render time and
    // the benchmark's 60 frames of one pane under 2 MB (scripts/bench-animation.sh).
    static constexpr int kLosslessLevel = 1;

    struct Frame {
        render::ImageRect rect;  // on the canvas; x and y even (WebP stores them halved)
        int durationMs = 0;
        bool blend = false;      // over the frame before (its transparent pixels keep it)
        std::string bitstream;   // lossless VP8L
    };

    // The smallest rectangle holding every pixel of current_ that differs from previous_,
    // grown to even x and y; empty (width 0) when none does.
    render::ImageRect changedRect() const {
        const int w = settings_.width, h = settings_.height;
        const render::ImageRect box = differingBox(current_.data(), w, h, previous_.data(), w);
        if (box.width == 0) return box;
        const int x0 = box.x & ~1, y0 = box.y & ~1;
        return {x0, y0, box.x + box.width - x0, box.y + box.height - y0};
    }

    [[noreturn]] void fail(const char* why) const {
        throw UsageError("capture: cannot encode " + quotedForMessage(path_) + " as WebP: " +
                         (why != nullptr ? why : "unknown error"));
    }

    std::string path_;
    AnimationSettings settings_;
    OutputTransaction& outputs_;  // where finish() stages the file
    int durationMs_;
    WebPConfig config_{};
    std::vector<std::uint32_t> current_, previous_, sub_;  // ARGB words
    std::vector<Frame> frames_;
};

// [SECTION] GIF -------------------------------------------------------------------------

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
            throw UsageError("capture: a GIF keeps every frame until its palette is made; " +
                             std::to_string(frames_.size() + 1) + " frames of " +
                             std::to_string(settings_.width) + "x" +
                             std::to_string(settings_.height) + " exceed 2 GiB");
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
        const int w = settings_.width, h = settings_.height;
        const std::size_t rowBytes = 4 * static_cast<std::size_t>(w);
        int x0 = w, y0 = h, x1 = -1, y1 = -1;
        for (int y = 0; y < h; ++y) {
            const std::uint8_t* a = previous_.data() + y * rowBytes;
            const std::uint8_t* b = frame.row(y);
            if (std::memcmp(a, b, rowBytes) == 0) continue;
            int first = 0, last = w - 1;
            while (first < w && rgbKey(a + 4 * first) == rgbKey(b + 4 * first)) ++first;
            if (first == w) continue;  // only alpha differs
            while (rgbKey(a + 4 * last) == rgbKey(b + 4 * last)) --last;
            x0 = std::min(x0, first);
            x1 = std::max(x1, last);
            y0 = std::min(y0, y);
            y1 = y;
        }
        if (x1 < 0) return {0, 0, 1, 1};
        return {x0, y0, x1 - x0 + 1, y1 - y0 + 1};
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

    [[noreturn]] void fail(const char* why) const {
        throw UsageError("capture: cannot encode " + quotedForMessage(path_) + " as GIF: " +
                         (why != nullptr ? why : "unknown error"));
    }

    std::string path_;
    AnimationSettings settings_;
    OutputTransaction& outputs_;  // where finish() stages the file
    std::vector<std::uint8_t> previous_;  // the last frame's RGBA, top-down
    std::vector<Frame> frames_;
    ColourTable colours_;
};

// [SECTION] MP4 -------------------------------------------------------------------------

// ffmpeg's output: a file without a name in the target's folder (O_TMPFILE; where the file
// system has none, a name unlinked at once), which ffmpeg writes as /dev/fd/3 (it reopens
// that path to move the index to the front) and capture reads back. So whenever the run ends,
// even killed, nothing of it is left in the folder, and ffmpeg cannot create a file there.
class UnnamedFile {
public:
    explicit UnnamedFile(const std::string& beside) {
        const std::filesystem::path target(beside);
        const std::string folder = target.has_parent_path() ? target.parent_path().string() : ".";
        fd_ = ::open(folder.c_str(), O_TMPFILE | O_RDWR | O_CLOEXEC, 0600);
        if (fd_ < 0 && (errno == EOPNOTSUPP || errno == EISDIR || errno == EINVAL)) {
            const std::string name =
                (std::filesystem::path(folder) /
                 ("." + target.filename().string() + ".tmp-" + std::to_string(::getpid()) + "-ffmpeg"))
                    .string();
            const int slot = registerTemporaryFile(name);  // for the moment it has a name
            fd_ = ::open(name.c_str(), O_RDWR | O_CREAT | O_EXCL | O_CLOEXEC, 0600);
            if (fd_ >= 0) ::unlink(name.c_str());
            unregisterTemporaryFile(slot);
        }
        if (fd_ < 0) {
            throw UsageError("capture: cannot write " + quotedForMessage(beside) + ": " +
                             std::strerror(errno));
        }
    }
    ~UnnamedFile() { ::close(fd_); }
    UnnamedFile(const UnnamedFile&) = delete;
    UnnamedFile& operator=(const UnnamedFile&) = delete;

    int fd() const { return fd_; }
    // Its bytes; false with errno set when they cannot be read.
    bool read(std::string& bytes) const {
        bytes.clear();
        char buffer[1 << 16];
        for (off_t at = 0;;) {
            const ssize_t n = ::pread(fd_, buffer, sizeof buffer, at);
            if (n < 0 && errno == EINTR) continue;
            if (n < 0) return false;
            if (n == 0) return true;
            bytes.append(buffer, static_cast<std::size_t>(n));
            at += n;
        }
    }

private:
    int fd_ = -1;
};

class Mp4Writer final : public AnimationWriter {
public:
    Mp4Writer(std::string path, const AnimationSettings& settings, OutputTransaction& outputs)
        : path_(std::move(path)), settings_(settings), outputs_(outputs),
          scratch_(checkedFfmpeg(path_)) {
        int pipeFds[2];
        if (::pipe2(pipeFds, O_CLOEXEC) != 0) fail(std::strerror(errno));
        char rate[32], size[32];
        std::snprintf(rate, sizeof rate, "%.6g", settings.fps);
        std::snprintf(size, sizeof size, "%dx%d", settings.width, settings.height);
        // rgb0: the fourth byte is ignored (frames are opaque). yuv420p (what players expect)
        // needs even sides: pad by a pixel when odd.
        std::vector<std::string> args = {
            "ffmpeg", "-nostdin", "-hide_banner", "-loglevel", "error", "-y",
            "-f", "rawvideo", "-pix_fmt", "rgb0", "-s", size, "-r", rate, "-i", "pipe:0",
            "-vf", "pad=ceil(iw/2)*2:ceil(ih/2)*2", "-c:v", "libx264", "-preset", "medium",
            "-crf", "18", "-pix_fmt", "yuv420p", "-movflags", "+faststart",
            "-fflags", "+bitexact", "-flags:v", "+bitexact", "-f", "mp4", "/dev/fd/3"};
        std::vector<char*> argv;
        for (std::string& a : args) argv.push_back(a.data());
        argv.push_back(nullptr);
        posix_spawn_file_actions_t actions;
        posix_spawn_file_actions_init(&actions);
        posix_spawn_file_actions_adddup2(&actions, pipeFds[0], 0);
        posix_spawn_file_actions_addopen(&actions, 1, "/dev/null", O_WRONLY, 0);
        posix_spawn_file_actions_adddup2(&actions, scratch_.fd(), 3);
        // ffmpeg's own messages go to memory: rotlab prints one line naming the user's path
        // (ffmpeg's name /dev/fd/3 means nothing to them). Without memfd they pass through.
        errors_ = ::memfd_create("rotlab-ffmpeg-stderr", MFD_CLOEXEC);
        if (errors_ >= 0) posix_spawn_file_actions_adddup2(&actions, errors_, 2);
        const int spawned = posix_spawnp(&pid_, "ffmpeg", &actions, nullptr, argv.data(), environ);
        posix_spawn_file_actions_destroy(&actions);
        ::close(pipeFds[0]);
        if (spawned != 0) {
            ::close(pipeFds[1]);
            if (errors_ >= 0) ::close(errors_);  // (no destructor after a throwing constructor)
            pid_ = -1;
            fail(std::strerror(spawned));
        }
        pipe_ = pipeFds[1];
        // A dead ffmpeg shows as EPIPE from write(), not as a signal that kills capture
        // before it can clean up.
        ::signal(SIGPIPE, SIG_IGN);
    }

    ~Mp4Writer() override {
        if (pid_ > 0) {  // not finished: stop ffmpeg
            closePipe();
            ::kill(pid_, SIGTERM);
            waitForFfmpeg();
        }
        if (errors_ >= 0) ::close(errors_);
    }

    void addFrame(const render::RgbaView& frame) override {
        checkFrameSize(frame, settings_);
        const std::size_t rowBytes = 4 * static_cast<std::size_t>(frame.width);
        for (int y = 0; y < frame.height; ++y) {
            const char* bytes = reinterpret_cast<const char*>(frame.row(y));
            for (std::size_t written = 0; written < rowBytes;) {
                const ssize_t n = ::write(pipe_, bytes + written, rowBytes - written);
                if (n < 0 && errno == EINTR) continue;
                if (n < 0) {
                    waitForFfmpeg();
                    fail("ffmpeg stopped early" + ffmpegSays());
                }
                written += static_cast<std::size_t>(n);
            }
        }
    }

    void finish() override {
        closePipe();
        const int status = waitForFfmpeg();
        // At -loglevel error anything ffmpeg prints is an error, even when it exits 0 (it
        // does when the trailer cannot be written: a full disk, a file-size limit).
        const std::string says = ffmpegSays();
        if (!WIFEXITED(status) || WEXITSTATUS(status) != 0 || !says.empty()) fail("ffmpeg failed" + says);
        std::string bytes;
        if (!scratch_.read(bytes)) fail(std::strerror(errno));
        if (bytes.empty()) fail("ffmpeg wrote nothing");
        outputs_.write(path_, bytes);
    }

private:
    void closePipe() {
        if (pipe_ >= 0) ::close(pipe_);
        pipe_ = -1;
    }
    int waitForFfmpeg() {
        int status = 0;
        if (pid_ > 0) {
            while (::waitpid(pid_, &status, 0) < 0 && errno == EINTR) {
            }
        }
        pid_ = -1;
        return status;
    }
    // `path`, once ffmpeg is known to be there.
    static const std::string& checkedFfmpeg(const std::string& path) {
        if (!ffmpegOnPath()) {
            throw UsageError("capture -o " + quotedForMessage(path) +
                             ": MP4 needs ffmpeg, which is not on PATH (Debian: apt install ffmpeg)");
        }
        return path;
    }
    // ": <ffmpeg's first line>" with its name for the output (/dev/fd/3) replaced by the
    // user's path, at most kMaxSaid bytes; "" when ffmpeg printed nothing.
    std::string ffmpegSays() const {
        constexpr std::size_t kMaxSaid = 300;
        if (errors_ < 0) return "";
        char buffer[4096];
        const ssize_t n = ::pread(errors_, buffer, sizeof buffer, 0);
        if (n <= 0) return "";
        std::string_view text(buffer, static_cast<std::size_t>(n));
        while (!text.empty() && (text.front() == '\n' || text.front() == '\r')) text.remove_prefix(1);
        std::string line(text.substr(0, text.find_first_of("\r\n")));
        if (line.empty()) return "";
        for (std::size_t at; (at = line.find("/dev/fd/3")) != std::string::npos;) {
            line.replace(at, 9, quotedForMessage(path_));
        }
        if (line.size() > kMaxSaid) line = line.substr(0, kMaxSaid) + "...";
        return ": " + line;
    }
    [[noreturn]] void fail(const std::string& why) const {
        throw UsageError("capture: cannot write " + quotedForMessage(path_) + " as MP4: " + why);
    }

    std::string path_;
    AnimationSettings settings_;
    OutputTransaction& outputs_;  // where finish() stages the file
    UnnamedFile scratch_;  // ffmpeg's output
    pid_t pid_ = -1;
    int pipe_ = -1;
    int errors_ = -1;  // ffmpeg's stderr (a memfd), or -1
};

}  // namespace

// [SECTION] Pipeline --------------------------------------------------------------------

namespace {

struct Times {
    double wall = 0.0, cpu = 0.0;
};
double seconds(clockid_t clock) {
    timespec t{};
    ::clock_gettime(clock, &t);
    return double(t.tv_sec) + 1e-9 * double(t.tv_nsec);
}

// The writer's addFrame on a thread of its own, beside the rendering (which waits for
// llvmpipe most of a frame): each frame is copied into one of kBuffers buffers and handed
// over in order, so the writer sees exactly the frames, in the order, it would see called
// directly, and its output is the same bytes. A writer error is rethrown by the next push()
// or drain(); after one, the frames still queued are dropped.
class FramePipeline {
public:
    explicit FramePipeline(AnimationWriter& writer) : writer_(writer) {
        for (int i = 0; i < kBuffers; ++i) free_.push_back(i);
        thread_ = std::thread([this] { run(); });
    }
    ~FramePipeline() {  // not drained (an error on the way out): stop at once
        {
            const std::lock_guard lock(mutex_);
            closing_ = true;
            abandoned_ = true;
        }
        changed_.notify_all();
        if (thread_.joinable()) thread_.join();
    }
    FramePipeline(const FramePipeline&) = delete;
    FramePipeline& operator=(const FramePipeline&) = delete;

    void push(const render::RgbaView& frame) {
        std::unique_lock lock(mutex_);
        changed_.wait(lock, [&] { return !free_.empty() || error_; });
        if (error_) std::rethrow_exception(error_);
        const int slot = free_.front();
        free_.pop_front();
        lock.unlock();
        render::RgbaImage& copy = buffers_[static_cast<std::size_t>(slot)];
        if (copy.width != frame.width || copy.height != frame.height) {
            copy = render::RgbaImage(frame.width, frame.height);
        }
        const std::size_t rowBytes = 4 * static_cast<std::size_t>(frame.width);
        for (int y = 0; y < frame.height; ++y) {
            std::memcpy(copy.rgba.data() + y * rowBytes, frame.row(y), rowBytes);
        }
        lock.lock();
        full_.push_back(slot);
        lock.unlock();
        changed_.notify_all();
    }

    // Waits until the writer has every frame pushed; the writer's error, if any, is thrown.
    void drain() {
        {
            const std::lock_guard lock(mutex_);
            closing_ = true;
        }
        changed_.notify_all();
        thread_.join();
        if (error_) std::rethrow_exception(error_);
    }

    // The writer thread's CPU time (after drain()).
    double cpuSeconds() const { return cpuSeconds_; }

private:
    static constexpr int kBuffers = 3;

    void run() {
        while (true) {
            std::unique_lock lock(mutex_);
            changed_.wait(lock, [&] { return !full_.empty() || closing_; });
            if (abandoned_ || (full_.empty() && closing_)) break;
            const int slot = full_.front();
            full_.pop_front();
            const bool failed = error_ != nullptr;
            lock.unlock();
            if (!failed) {
                try {
                    writer_.addFrame(render::view(buffers_[static_cast<std::size_t>(slot)]));
                } catch (...) {
                    lock.lock();
                    error_ = std::current_exception();
                    lock.unlock();
                }
            }
            lock.lock();
            free_.push_back(slot);
            lock.unlock();
            changed_.notify_all();
        }
        cpuSeconds_ = seconds(CLOCK_THREAD_CPUTIME_ID);
    }

    AnimationWriter& writer_;
    std::array<render::RgbaImage, kBuffers> buffers_;
    std::mutex mutex_;
    std::condition_variable changed_;
    std::deque<int> free_, full_;  // buffer numbers: free, and waiting for the writer in order
    bool closing_ = false, abandoned_ = false;
    std::exception_ptr error_;
    double cpuSeconds_ = 0.0;
    std::thread thread_;
};

}  // namespace

void writeAnimation(AnimationWriter& writer, const std::vector<double>& alphas,
                    const std::function<render::RgbaView(double alpha)>& render) {
    const char* timesWanted = std::getenv("ROTLAB_CAPTURE_TIMES");
    const bool renderOnly = timesWanted != nullptr && std::strcmp(timesWanted, "render-only") == 0;
    const Times start{seconds(CLOCK_MONOTONIC), seconds(CLOCK_PROCESS_CPUTIME_ID)};
    double renderWall = 0.0, mainEncodingCpu = 0.0;
    int width = 0, height = 0;
    double workerCpu = 0.0;
    {
        std::optional<FramePipeline> pipeline;
        if (!renderOnly) pipeline.emplace(writer);
        for (const double alpha : alphas) {
            const double before = seconds(CLOCK_MONOTONIC);
            const render::RgbaView picture = render(alpha);
            renderWall += seconds(CLOCK_MONOTONIC) - before;
            const double handing = seconds(CLOCK_THREAD_CPUTIME_ID);
            if (pipeline) pipeline->push(picture);
            mainEncodingCpu += seconds(CLOCK_THREAD_CPUTIME_ID) - handing;
            width = picture.width;
            height = picture.height;
        }
        const double finishing = seconds(CLOCK_THREAD_CPUTIME_ID);
        if (pipeline) {
            pipeline->drain();
            workerCpu = pipeline->cpuSeconds();
            writer.finish();
        }
        mainEncodingCpu += seconds(CLOCK_THREAD_CPUTIME_ID) - finishing;
    }
    if (timesWanted != nullptr) {
        const double wall = seconds(CLOCK_MONOTONIC) - start.wall;
        const double cpu = seconds(CLOCK_PROCESS_CPUTIME_ID) - start.cpu;
        const double encodingCpu = mainEncodingCpu + workerCpu;
        std::fprintf(stderr,
                     "capture: %zu frames %dx%d: render %.3f s (cpu %.3f s), encode %.3f s "
                     "(cpu %.3f s)%s\n",
                     alphas.size(), width, height, renderWall, cpu - encodingCpu,
                     wall - renderWall, encodingCpu,
                     renderOnly ? "; render only: nothing encoded, no file written" : "");
    }
}

bool ffmpegOnPath() {
    const char* path = std::getenv("PATH");
    if (path == nullptr) return false;
    std::string_view rest(path);
    while (true) {
        const std::size_t colon = rest.find(':');
        const std::string_view folder = rest.substr(0, colon);
        const std::string candidate = (folder.empty() ? std::string(".") : std::string(folder)) + "/ffmpeg";
        if (::access(candidate.c_str(), X_OK) == 0 && !std::filesystem::is_directory(candidate)) {
            return true;
        }
        if (colon == std::string_view::npos) return false;
        rest.remove_prefix(colon + 1);
    }
}

std::unique_ptr<AnimationWriter> makeAnimationWriter(OutputFormat format, const std::string& path,
                                                     const AnimationSettings& settings,
                                                     OutputTransaction& outputs) {
    switch (format) {
        case OutputFormat::WebP: return std::make_unique<WebPWriter>(path, settings, outputs);
        case OutputFormat::Gif: return std::make_unique<GifWriter>(path, settings, outputs);
        case OutputFormat::Mp4: return std::make_unique<Mp4Writer>(path, settings, outputs);
        case OutputFormat::Png: break;
    }
    throw std::logic_error("makeAnimationWriter: PNG sequences are not animations");
}

}  // namespace rotlab::app
