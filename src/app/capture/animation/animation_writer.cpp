// The animated formats behind app::AnimationWriter (see animation_writer.h): the stored frame
// durations, the size check made before rendering, the encoders' one failure message, and the
// one place a format's writer is chosen (each format in its own file, animation_formats.h).
#include "app/capture/animation/animation_writer.h"

#include "app/capture/animation/animation_formats.h"
#include "app/cli/cli_args.h"

#include <stdexcept>

namespace rotlab::app {

void checkAnimationFits(OutputFormat format, const AnimationSettings& settings, long long frames) {
    if (format == OutputFormat::Gif &&
        4LL * settings.width * settings.height * frames > kMaxGifFrameBytes) {
        throw UsageError(gifTooLargeMessage(frames, settings) +
                         " (use fewer frames, --pane or a smaller --size)");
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

void failToEncode(const std::string& path, const char* format, const char* why) {
    throw UsageError("capture: cannot encode " + quotedForMessage(path) + " as " + format + ": " +
                     (why != nullptr ? why : "unknown error"));
}

std::unique_ptr<AnimationWriter> makeAnimationWriter(OutputFormat format, const std::string& path,
                                                     const AnimationSettings& settings,
                                                     OutputTransaction& outputs) {
    switch (format) {
        case OutputFormat::WebP: return makeWebPWriter(path, settings, outputs);
        case OutputFormat::Gif: return makeGifWriter(path, settings, outputs);
        case OutputFormat::Mp4: return makeMp4Writer(path, settings, outputs);
        case OutputFormat::Png: break;
    }
    throw std::logic_error("makeAnimationWriter: PNG sequences are not animations");
}

}  // namespace rotlab::app
