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
#include <time.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <cstdint>
#include <cstdio>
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
struct LiqResult {
    liq_result* p = nullptr;
    ~LiqResult() { if (p) liq_result_destroy(p); }
};

// 0xRRGGBB of the RGBA pixel at `p`.
std::uint32_t rgbKey(const std::uint8_t* p) {
    return (std::uint32_t{p[0]} << 16) | (std::uint32_t{p[1]} << 8) | p[2];
}

// The palette index nearest to an RGB colour, min over i of |c − pᵢ|² (ties: the lowest i),
// memoized per colour: a frame has few distinct colours, so each is searched once.
class NearestColor {
public:
    explicit NearestColor(const liq_palette& palette)
        : palette_(palette), index_(std::size_t{1} << 24), known_((std::size_t{1} << 24) / 64) {}

    GifByteType operator()(std::uint32_t key) {  // 0xRRGGBB
        const long r = key >> 16, g = (key >> 8) & 0xff, b = key & 0xff;
        std::uint64_t& word = known_[key / 64];
        const std::uint64_t bit = std::uint64_t{1} << (key % 64);
        if ((word & bit) == 0) {
            int best = 0;
            long bestDistance = -1;
            for (unsigned i = 0; i < palette_.count; ++i) {
                const liq_color& p = palette_.entries[i];
                const long dr = r - p.r, dg = g - p.g, db = b - p.b;
                const long distance = dr * dr + dg * dg + db * db;
                if (bestDistance < 0 || distance < bestDistance) {
                    best = static_cast<int>(i);
                    bestDistance = distance;
                }
            }
            index_[key] = static_cast<GifByteType>(best);
            word |= bit;
        }
        return index_[key];
    }

private:
    const liq_palette& palette_;
    std::vector<GifByteType> index_;    // by 0xRRGGBB
    std::vector<std::uint64_t> known_;  // one bit per colour: index_ is filled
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
        // Each pixel kept as 0xRRGGBB and counted for the histogram in the same pass, runs of
        // one colour (the flat UI is mostly runs) at once.
        std::vector<std::uint32_t>& keys = frames_.emplace_back(
            static_cast<std::size_t>(frame.width) * static_cast<std::size_t>(frame.height));
        if (counts_.empty()) counts_.resize(std::size_t{1} << 24);
        std::uint32_t* out = keys.data();
        std::uint32_t runKey = rgbKey(frame.row(0)), run = 0;
        for (int y = 0; y < frame.height; ++y) {
            const std::uint8_t* row = frame.row(y);
            for (int x = 0; x < frame.width; ++x) {
                const std::uint32_t key = rgbKey(row + 4 * x);
                *out++ = key;
                if (key != runKey) {
                    addRun(runKey, run);
                    runKey = key;
                    run = 0;
                }
                ++run;
            }
        }
        addRun(runKey, run);
    }

    void finish() override {
        // One palette from the histogram of every frame: colours never flicker between frames.
        // The histogram is the one addFrame counted: libimagequant's own
        // (liq_histogram_add_image per frame) cost as much CPU as the rendering, its OpenMP
        // threads competing with llvmpipe's.
        LiqAttr attr;
        if (attr.p == nullptr) fail("out of memory");
        liq_set_max_colors(attr.p, 256);
        liq_set_speed(attr.p, kQuantizeSpeed);
        std::vector<liq_histogram_entry> entries;
        for (std::uint32_t key = 0; key < counts_.size(); ++key) {
            if (counts_[key] == 0) continue;
            entries.push_back({{static_cast<unsigned char>(key >> 16),
                                static_cast<unsigned char>((key >> 8) & 0xff),
                                static_cast<unsigned char>(key & 0xff), 255},
                               counts_[key]});
        }
        counts_ = {};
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
        // No dithering (flat UI colours, no noise): writeGif maps each pixel to its nearest
        // palette colour itself (NearestColor), without libimagequant's OpenMP remapping.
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
        writeFileAtomically(path_, bytes);
    }

private:
    static constexpr int kQuantizeSpeed = 6;  // libimagequant 1 (best) .. 10 (fastest)

    void writeGif(GifFileType* gif, const liq_palette& palette) {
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
        NearestColor nearest(palette);
        for (std::vector<std::uint32_t>& frame : frames_) {
            std::uint32_t lastKey = UINT32_MAX;  // no colour: the first pixel looks up
            GifByteType lastIndex = 0;
            for (std::size_t i = 0; i < pixels; ++i) {
                if (frame[i] != lastKey) {
                    lastKey = frame[i];
                    lastIndex = nearest(lastKey);
                }
                indices[i] = lastIndex;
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
    void addRun(std::uint32_t key, std::uint32_t run) {
        std::uint32_t& count = counts_[key];
        count = run > UINT32_MAX - count ? UINT32_MAX : count + run;
    }

    std::vector<std::vector<std::uint32_t>> frames_;  // every frame's pixels, 0xRRGGBB
    std::vector<std::uint32_t> counts_;               // the histogram, by 0xRRGGBB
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

void writeAnimation(AnimationWriter& writer, const std::vector<double>& alphas,
                    const std::function<render::RgbaView(double alpha)>& render) {
    struct Times {
        double wall = 0.0, cpu = 0.0;
    };
    const auto now = [] {
        timespec wall{}, cpu{};
        ::clock_gettime(CLOCK_MONOTONIC, &wall);
        ::clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &cpu);
        return Times{double(wall.tv_sec) + 1e-9 * double(wall.tv_nsec),
                     double(cpu.tv_sec) + 1e-9 * double(cpu.tv_nsec)};
    };
    const auto add = [](Times& sum, const Times& from, const Times& to) {
        sum.wall += to.wall - from.wall;
        sum.cpu += to.cpu - from.cpu;
    };
    Times rendering, encoding;
    int width = 0, height = 0;
    for (const double alpha : alphas) {
        const Times start = now();
        const render::RgbaView picture = render(alpha);
        const Times rendered = now();
        writer.addFrame(picture);
        add(rendering, start, rendered);
        add(encoding, rendered, now());
        width = picture.width;
        height = picture.height;
    }
    const Times finishing = now();
    writer.finish();
    add(encoding, finishing, now());
    if (std::getenv("ROTLAB_CAPTURE_TIMES") != nullptr) {
        std::fprintf(stderr,
                     "capture: %zu frames %dx%d: render %.3f s (cpu %.3f s), encode %.3f s "
                     "(cpu %.3f s)\n",
                     alphas.size(), width, height, rendering.wall, rendering.cpu, encoding.wall,
                     encoding.cpu);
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
