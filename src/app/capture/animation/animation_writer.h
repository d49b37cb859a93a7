// Animated outputs of `rotlab capture`: one small interface, one class per format (lossless
// WebP through libwebp's WebPAnimEncoder, GIF through giflib with one libimagequant palette,
// H.264 MP4 through a piped ffmpeg). Every file is written whole or not at all: staged in the
// run's OutputTransaction (app/files/output_files.h), renamed when it commits.
#pragma once

#include "app/files/output_files.h"
#include "app/files/output_format.h"
#include "render/image.h"

#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace rotlab::app {

struct AnimationSettings {
    int width = 0, height = 0;  // every frame's size, pixels
    double fps = 30.0;          // frames per second, (0, kMaxFps]
    int loop = 0;               // times played, 0 = forever (WebP, GIF; MP4 plays once)
};

// A GIF's one palette is computed from all frames, so they are kept until the end (as runs
// of what changed: at most 4 bytes a pixel, a few hundred KB a frame for the UI): at most
// this many bytes counted as 4 a pixel (2 GiB: 60 frames of 1600x900 count 0.35 GiB).
constexpr long long kMaxGifFrameBytes = 2LL << 30;

// A frame's duration as the format stores it, in milliseconds: round(1000 / fps) for WebP
// (whole ms), 10·round(100 / fps) for GIF (whole 1/100 s), 1000 / fps for MP4 (a rate).
double storedFrameMilliseconds(OutputFormat format, double fps);

// UsageError when `frames` frames of `settings` cannot be written as `format` (a GIF over
// kMaxGifFrameBytes); checked before rendering.
void checkAnimationFits(OutputFormat format, const AnimationSettings& settings, long long frames);

// Frames in, one file out. addFrame takes a copy (its alpha is ignored: frames are opaque);
// finish() stages the file in its OutputTransaction; a writer destroyed before finish()
// leaves no file behind.
class AnimationWriter {
public:
    virtual ~AnimationWriter() = default;
    virtual void addFrame(const render::RgbaView& frame) = 0;
    virtual void finish() = 0;
};

// The writer for `format` (not Png) writing `path`, staged in `outputs` by finish() (it must
// outlive the writer). For Mp4 it starts ffmpeg at once: UsageError when ffmpeg is not on
// PATH. Errors while encoding or writing: UsageError naming the path.
std::unique_ptr<AnimationWriter> makeAnimationWriter(OutputFormat format, const std::string& path,
                                                     const AnimationSettings& settings,
                                                     OutputTransaction& outputs);

// Feeds `writer` the picture `render(α)` for each α in order, then finishes it. The writer's
// addFrame runs on a thread beside the rendering (each frame copied, handed over in order:
// the same bytes as called in turn). With ROTLAB_CAPTURE_TIMES set, prints one stderr line:
// rendering (its wall time; CPU of the whole process but the encoding's) vs encoding (the
// wall time it adds after the rendering; CPU on every thread it ran on), which
// scripts/bench-animation.sh reads. ROTLAB_CAPTURE_TIMES=render-only renders and times the
// frames without encoding them (the benchmark's baseline): the writer gets nothing and
// writes no file.
void writeAnimation(AnimationWriter& writer, const std::vector<double>& alphas,
                    const std::function<render::RgbaView(double alpha)>& render);

// True when an executable `ffmpeg` is on PATH (MP4 needs it; checked before rendering).
bool ffmpegOnPath();

}  // namespace rotlab::app
