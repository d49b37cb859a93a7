// The WebP writer (animation_formats.h): lossless VP8L frames muxed by libwebpmux, byte for
// byte what libwebp's WebPAnimEncoder writes for these opaque frames.
#include "app/capture/animation/animation_formats.h"

#include <webp/encode.h>
#include <webp/mux.h>

#include <cstdint>
#include <string>
#include <vector>

namespace rotlab::app {
namespace {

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

    [[noreturn]] void fail(const char* why) const { failToEncode(path_, "WebP", why); }

    std::string path_;
    AnimationSettings settings_;
    OutputTransaction& outputs_;  // where finish() stages the file
    int durationMs_;
    WebPConfig config_{};
    std::vector<std::uint32_t> current_, previous_, sub_;  // ARGB words
    std::vector<Frame> frames_;
};

}  // namespace

std::unique_ptr<AnimationWriter> makeWebPWriter(const std::string& path, const AnimationSettings& settings,
                                                OutputTransaction& outputs) {
    return std::make_unique<WebPWriter>(path, settings, outputs);
}

}  // namespace rotlab::app
