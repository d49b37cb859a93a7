#include "app/files/output_format.h"

#include "app/cli/cli_args.h"

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <system_error>

namespace rotlab::app {

bool isDeviceOrFifo(const std::string& path) {
    std::error_code error;
    const std::filesystem::file_status status = std::filesystem::status(path, error);
    return std::filesystem::exists(status) && !std::filesystem::is_regular_file(status) &&
           !std::filesystem::is_directory(status);
}

OutputFormat outputFormatOf(const std::string& path) {
    if (path == "-") return OutputFormat::Png;  // standard output: one PNG
    std::string extension = std::filesystem::path(path).extension().string();
    // A device or FIFO (/dev/null, a pipe) has no extension to go by: it takes one PNG.
    if (extension.empty() && isDeviceOrFifo(path)) return OutputFormat::Png;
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

}  // namespace rotlab::app
