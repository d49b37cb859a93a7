// The formats `rotlab capture` writes, chosen by the output's extension, and the limits the
// animated ones share (app/capture/animation/animation_writer.h writes them).
#pragma once

#include <string>

namespace rotlab::app {

enum class OutputFormat { Png, WebP, Gif, Mp4 };

// The format the extension of `path` names (.png .webp .gif .mp4, any case); "-" and an
// existing device or FIFO without an extension take one PNG. UsageError naming the
// extension otherwise.
OutputFormat outputFormatOf(const std::string& path);
// ".webp" etc., for messages.
const char* extensionOf(OutputFormat format);
// An existing path that is neither a regular file nor a folder (after symlinks): a device
// (/dev/null, /dev/full) or a FIFO. Written in place; it cannot hold numbered files.
bool isDeviceOrFifo(const std::string& path);

constexpr double kMinFps = 0.01;   // a frame lasts at most 100 s
constexpr double kMaxFps = 100.0;  // GIF's delay unit is 1/100 s
constexpr int kMaxLoop = 65535;    // both formats store the loop count in 16 bits

}  // namespace rotlab::app
