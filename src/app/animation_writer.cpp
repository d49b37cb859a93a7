// The three animation writers behind app::AnimationWriter (see animation_writer.h).
//
// [SECTION] Formats  — extension → format, stored frame durations
// [SECTION] WebP     — lossless, WebPAnimEncoder (it stores only what changed per frame)
// [SECTION] GIF      — one palette for all frames (libimagequant, no dithering), giflib
// [SECTION] MP4      — raw RGBA piped to `ffmpeg -c:v libx264`, into a temporary file
#include "app/animation_writer.h"

#include "app/cli_args.h"
#include "app/state_file.h"

#include <gif_lib.h>
#include <libimagequant.h>
#include <webp/encode.h>
#include <webp/mux.h>

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <vector>

extern char** environ;

namespace rotlab::app {

// [SECTION] Formats ---------------------------------------------------------------------

OutputFormat outputFormatOf(const std::string& path) {
    std::string extension = std::filesystem::path(path).extension().string();
    std::transform(extension.begin(), extension.end(), extension.begin(),
                   [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    if (extension == ".png") return OutputFormat::Png;
    if (extension == ".webp") return OutputFormat::WebP;
    if (extension == ".gif") return OutputFormat::Gif;
    if (extension == ".mp4") return OutputFormat::Mp4;
    throw UsageError("capture -o: unknown extension " +
                     quotedForMessage(extension.empty() ? path : extension) +
                     " (expected .png, .webp, .gif or .mp4)");
}

const char* extensionOf(OutputFormat format) {
    switch (format) {
        case OutputFormat::Png: return ".png";
        case OutputFormat::WebP: return ".webp";
        case OutputFormat::Gif: return ".gif";
        case OutputFormat::Mp4: return ".mp4";
    }
    return "";
}

namespace {

int webpDurationMs(double fps) { return std::max(1, static_cast<int>(std::lround(1000.0 / fps))); }
int gifDelayCentiseconds(double fps) {
    return std::max(1, static_cast<int>(std::lround(100.0 / fps)));
}

// A copy of `frame` with every pixel opaque (the PNGs drop alpha; so do the animations).
render::RgbaImage opaqueCopy(const render::RgbaView& frame) {
    render::RgbaImage image = render::toImage(frame);
    for (std::size_t i = 3; i < image.rgba.size(); i += 4) image.rgba[i] = 255;
    return image;
}

void checkFrameSize(const render::RgbaView& frame, const AnimationSettings& settings) {
    if (frame.width != settings.width || frame.height != settings.height) {
        throw std::logic_error("AnimationWriter: frame size differs from the animation's");
    }
}

}  // namespace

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

// [SECTION] WebP ------------------------------------------------------------------------

class WebPWriter final : public AnimationWriter {
public:
    WebPWriter(std::string path, const AnimationSettings& settings)
        : path_(std::move(path)), settings_(settings),
          durationMs_(webpDurationMs(settings.fps)) {
        WebPAnimEncoderOptions options;
        if (!WebPAnimEncoderOptionsInit(&options)) fail("libwebp version mismatch");
        options.anim_params.loop_count = settings.loop;
        options.anim_params.bgcolor = 0xff000000;
        options.allow_mixed = 0;     // lossless only
        options.minimize_size = 0;   // (slow; the default key-frame spacing is close enough)
        encoder_ = WebPAnimEncoderNew(settings.width, settings.height, &options);
        if (encoder_ == nullptr) fail("out of memory");
        if (!WebPConfigInit(&config_) || !WebPConfigLosslessPreset(&config_, kLosslessLevel)) {
            fail("libwebp version mismatch");
        }
        config_.exact = 1;
    }
    ~WebPWriter() override {
        if (encoder_ != nullptr) WebPAnimEncoderDelete(encoder_);
    }

    void addFrame(const render::RgbaView& frame) override {
        checkFrameSize(frame, settings_);
        const render::RgbaImage image = opaqueCopy(frame);
        WebPPicture picture;
        if (!WebPPictureInit(&picture)) fail("libwebp version mismatch");
        picture.use_argb = 1;
        picture.width = image.width;
        picture.height = image.height;
        if (!WebPPictureImportRGBA(&picture, image.rgba.data(), 4 * image.width)) {
            WebPPictureFree(&picture);
            fail("out of memory");
        }
        const int ok = WebPAnimEncoderAdd(encoder_, &picture, timestampMs(frames_), &config_);
        WebPPictureFree(&picture);
        if (!ok) fail(WebPAnimEncoderGetError(encoder_));
        ++frames_;
    }

    void finish() override {
        if (!WebPAnimEncoderAdd(encoder_, nullptr, timestampMs(frames_), nullptr)) {
            fail(WebPAnimEncoderGetError(encoder_));
        }
        WebPData data;
        WebPDataInit(&data);
        if (!WebPAnimEncoderAssemble(encoder_, &data)) fail(WebPAnimEncoderGetError(encoder_));
        const std::string bytes(reinterpret_cast<const char*>(data.bytes), data.size);
        WebPDataClear(&data);
        writeFileAtomically(path_, bytes);
    }

private:
    // libwebp's lossless effort 0..9: 1 keeps encoding well under half the render time and
    // the benchmark's 60 frames of one pane under 2 MB (scripts/bench-animation.sh).
    static constexpr int kLosslessLevel = 1;

    int timestampMs(int frame) const { return frame * durationMs_; }
    [[noreturn]] void fail(const char* why) const {
        throw UsageError("capture: cannot encode " + quotedForMessage(path_) + " as WebP: " +
                         (why != nullptr ? why : "unknown error"));
    }

    std::string path_;
    AnimationSettings settings_;
    int durationMs_;
    WebPAnimEncoder* encoder_ = nullptr;
    WebPConfig config_{};
    int frames_ = 0;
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
struct LiqImage {
    liq_image* p;
    LiqImage(const liq_attr* attr, const render::RgbaImage& image)
        : p(liq_image_create_rgba(attr, image.rgba.data(), image.width, image.height, 0.0)) {}
    ~LiqImage() { if (p) liq_image_destroy(p); }
};
struct LiqResult {
    liq_result* p = nullptr;
    ~LiqResult() { if (p) liq_result_destroy(p); }
};

int appendToString(GifFileType* gif, const GifByteType* bytes, int length) {
    static_cast<std::string*>(gif->UserData)->append(reinterpret_cast<const char*>(bytes),
                                                     static_cast<std::size_t>(length));
    return length;
}

class GifWriter final : public AnimationWriter {
public:
    GifWriter(std::string path, const AnimationSettings& settings)
        : path_(std::move(path)), settings_(settings) {}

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
        frames_.push_back(opaqueCopy(frame));
    }

    void finish() override {
        // One palette from the histogram of every frame: colours never flicker between frames.
        LiqAttr attr;
        if (attr.p == nullptr) fail("out of memory");
        liq_set_max_colors(attr.p, 256);
        liq_set_speed(attr.p, kQuantizeSpeed);
        LiqHistogram histogram(attr.p);
        for (const render::RgbaImage& frame : frames_) {
            LiqImage image(attr.p, frame);
            if (image.p == nullptr || liq_histogram_add_image(histogram.p, attr.p, image.p) != LIQ_OK) {
                fail("cannot build the palette's histogram");
            }
        }
        LiqResult result;
        if (liq_histogram_quantize(histogram.p, attr.p, &result.p) != LIQ_OK) {
            fail("cannot quantize the palette");
        }
        liq_set_dithering_level(result.p, 0.0f);  // flat UI colours: no dither noise
        const liq_palette* palette = liq_get_palette(result.p);

        std::string bytes;
        int error = 0;
        GifFileType* gif = EGifOpen(&bytes, appendToString, &error);
        if (gif == nullptr) fail(GifErrorString(error));
        try {
            writeGif(gif, attr.p, result.p, *palette);
        } catch (...) {
            EGifCloseFile(gif, &error);
            throw;
        }
        if (EGifCloseFile(gif, &error) != GIF_OK) fail(GifErrorString(error));
        writeFileAtomically(path_, bytes);
    }

private:
    static constexpr int kQuantizeSpeed = 6;  // libimagequant 1 (best) .. 10 (fastest)

    void writeGif(GifFileType* gif, const liq_attr* attr, liq_result* result,
                  const liq_palette& palette) {
        // Global colour table: a power of two ≥ 2 entries, unused ones black.
        int tableSize = 2;
        while (tableSize < static_cast<int>(palette.count)) tableSize *= 2;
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

        const std::size_t pixels = static_cast<std::size_t>(settings_.width) * settings_.height;
        std::vector<GifByteType> previous, indices(pixels);
        GraphicsControlBlock control{};
        control.DisposalMode = DISPOSE_DO_NOT;  // each frame paints over the one before
        control.UserInputFlag = false;
        control.DelayTime = gifDelayCentiseconds(settings_.fps);
        control.TransparentColor = NO_TRANSPARENT_COLOR;
        GifByteType extension[4];
        const int extensionSize = static_cast<int>(EGifGCBToExtension(&control, extension));
        for (render::RgbaImage& frame : frames_) {
            {
                LiqImage image(attr, frame);
                if (image.p == nullptr ||
                    liq_write_remapped_image(result, image.p, indices.data(), indices.size()) != LIQ_OK) {
                    fail("cannot map a frame to the palette");
                }
            }
            frame = {};  // its pixels are no longer needed
            const render::ImageRect rect = changedRect(previous, indices);
            if (EGifPutExtension(gif, GRAPHICS_EXT_FUNC_CODE, extensionSize, extension) != GIF_OK ||
                EGifPutImageDesc(gif, rect.x, rect.y, rect.width, rect.height, false, nullptr) != GIF_OK) {
                fail(GifErrorString(gif->Error));
            }
            for (int y = rect.y; y < rect.y + rect.height; ++y) {
                GifByteType* row = indices.data() + static_cast<std::size_t>(y) * settings_.width + rect.x;
                if (EGifPutLine(gif, row, rect.width) != GIF_OK) fail(GifErrorString(gif->Error));
            }
            std::swap(previous, indices);
            indices.resize(pixels);
        }
    }

    // The smallest rectangle holding every index that differs from `previous` (the whole
    // frame when there is no previous; one pixel when nothing changed).
    render::ImageRect changedRect(const std::vector<GifByteType>& previous,
                                  const std::vector<GifByteType>& indices) const {
        const int w = settings_.width, h = settings_.height;
        if (previous.empty()) return {0, 0, w, h};
        int x0 = w, y0 = h, x1 = -1, y1 = -1;
        for (int y = 0; y < h; ++y) {
            const GifByteType* a = previous.data() + static_cast<std::size_t>(y) * w;
            const GifByteType* b = indices.data() + static_cast<std::size_t>(y) * w;
            if (std::memcmp(a, b, static_cast<std::size_t>(w)) == 0) continue;
            int first = 0, last = w - 1;
            while (a[first] == b[first]) ++first;
            while (a[last] == b[last]) --last;
            x0 = std::min(x0, first);
            x1 = std::max(x1, last);
            y0 = std::min(y0, y);
            y1 = y;
        }
        if (x1 < 0) return {0, 0, 1, 1};
        return {x0, y0, x1 - x0 + 1, y1 - y0 + 1};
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
    std::vector<render::RgbaImage> frames_;
};

// [SECTION] MP4 -------------------------------------------------------------------------

std::string temporaryBeside(const std::string& path) {
    const std::filesystem::path target(path);
    const std::filesystem::path folder = target.has_parent_path() ? target.parent_path() : ".";
    return (folder / ("." + target.filename().string() + ".tmp-" + std::to_string(::getpid()) +
                      "-ffmpeg"))
        .string();
}

class Mp4Writer final : public AnimationWriter {
public:
    Mp4Writer(std::string path, const AnimationSettings& settings)
        : path_(std::move(path)), temporary_(temporaryBeside(path_)), settings_(settings) {
        if (!ffmpegOnPath()) {
            throw UsageError("capture -o " + quotedForMessage(path_) +
                             ": MP4 needs ffmpeg, which is not on PATH (Debian: apt install ffmpeg)");
        }
        int pipeFds[2];
        if (::pipe2(pipeFds, O_CLOEXEC) != 0) fail(std::strerror(errno));
        char rate[32], size[32];
        std::snprintf(rate, sizeof rate, "%.6g", settings.fps);
        std::snprintf(size, sizeof size, "%dx%d", settings.width, settings.height);
        // yuv420p (what players expect) needs even sides: pad by a pixel when odd.
        std::vector<std::string> args = {
            "ffmpeg", "-nostdin", "-hide_banner", "-loglevel", "error", "-y",
            "-f", "rawvideo", "-pix_fmt", "rgba", "-s", size, "-r", rate, "-i", "pipe:0",
            "-vf", "pad=ceil(iw/2)*2:ceil(ih/2)*2", "-c:v", "libx264", "-preset", "medium",
            "-crf", "18", "-pix_fmt", "yuv420p", "-movflags", "+faststart",
            "-fflags", "+bitexact", "-flags:v", "+bitexact", "-f", "mp4", temporary_};
        std::vector<char*> argv;
        for (std::string& a : args) argv.push_back(a.data());
        argv.push_back(nullptr);
        posix_spawn_file_actions_t actions;
        posix_spawn_file_actions_init(&actions);
        posix_spawn_file_actions_adddup2(&actions, pipeFds[0], 0);
        posix_spawn_file_actions_addopen(&actions, 1, "/dev/null", O_WRONLY, 0);
        const int spawned = posix_spawnp(&pid_, "ffmpeg", &actions, nullptr, argv.data(), environ);
        posix_spawn_file_actions_destroy(&actions);
        ::close(pipeFds[0]);
        if (spawned != 0) {
            ::close(pipeFds[1]);
            pid_ = -1;
            fail(std::strerror(spawned));
        }
        pipe_ = pipeFds[1];
        // A dead ffmpeg shows as EPIPE from write(), not as a signal that kills capture
        // before it can clean up.
        ::signal(SIGPIPE, SIG_IGN);
    }

    ~Mp4Writer() override {
        if (pid_ > 0) {  // not finished: stop ffmpeg, drop what it wrote
            closePipe();
            ::kill(pid_, SIGTERM);
            int status = 0;
            ::waitpid(pid_, &status, 0);
        }
        if (!finished_) ::unlink(temporary_.c_str());
    }

    void addFrame(const render::RgbaView& frame) override {
        checkFrameSize(frame, settings_);
        const render::RgbaImage image = opaqueCopy(frame);
        const char* bytes = reinterpret_cast<const char*>(image.rgba.data());
        for (std::size_t written = 0; written < image.rgba.size();) {
            const ssize_t n = ::write(pipe_, bytes + written, image.rgba.size() - written);
            if (n < 0 && errno == EINTR) continue;
            if (n < 0) {
                waitForFfmpeg();
                fail("ffmpeg stopped early");
            }
            written += static_cast<std::size_t>(n);
        }
    }

    void finish() override {
        closePipe();
        const int status = waitForFfmpeg();
        if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) fail("ffmpeg failed");
        if (std::rename(temporary_.c_str(), path_.c_str()) != 0) fail(std::strerror(errno));
        finished_ = true;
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
    [[noreturn]] void fail(const char* why) const {
        throw UsageError("capture: cannot write " + quotedForMessage(path_) + " as MP4: " + why);
    }

    std::string path_;
    std::string temporary_;
    AnimationSettings settings_;
    pid_t pid_ = -1;
    int pipe_ = -1;
    bool finished_ = false;
};

}  // namespace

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
                                                     const AnimationSettings& settings) {
    switch (format) {
        case OutputFormat::WebP: return std::make_unique<WebPWriter>(path, settings);
        case OutputFormat::Gif: return std::make_unique<GifWriter>(path, settings);
        case OutputFormat::Mp4: return std::make_unique<Mp4Writer>(path, settings);
        case OutputFormat::Png: break;
    }
    throw std::logic_error("makeAnimationWriter: PNG sequences are not animations");
}

}  // namespace rotlab::app
