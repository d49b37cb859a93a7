#include "app/window/window_options.h"

#include "app/cli/cli_args.h"
#include "app/cli/limits.h"
#include "app/cli/options.h"
#include "app/files/output_format.h"

#include <cmath>

namespace rotlab::app {

WindowOptions parseWindowOptions(const std::vector<std::string>& args) {
    WindowOptions o;
    using V = const std::string&;
    OptionTable table;
    table.unknownOption = [](const std::string& flag) {
        return "unknown option " + flag + " (see rotlab --help)";
    };
    table.rows = runOptionRows(table.command, o);
    table.rows.insert(table.rows.end(), {
        {"--screenshot", {}, true, [&o](V, V text) {
             // The format follows the extension, as capture's -o; the window has PNG only.
             bool png = false;
             try {
                 png = outputFormatOf(text) == OutputFormat::Png;
             } catch (const UsageError&) {
             }
             if (!png) {
                 throw UsageError("--screenshot: " + quotedForMessage(text) +
                                  " is not a .png; the window writes PNG only (rotlab capture " +
                                  "writes .webp, .gif and .mp4)");
             }
             o.screenshotPath = text;
         }},
        {"--frames", {}, true, [&o](V, V text) {
             const double n = parseNumber("--frames", text);
             if (!(n >= 1.0) || n != std::floor(n) || n > kMaxFrames) {
                 throw UsageError("--frames: expected a whole number in 1.." + std::to_string(kMaxFrames) +
                                  ", got " + quotedForMessage(text));
             }
             o.frames = static_cast<int>(n);
         }},
    });
    table.conflicts = runOptionConflicts(table.command);
    const GivenOptions given = parseOptions(table, args);
    checkRunOptions(table.command, given, o);
    return o;
}

}  // namespace rotlab::app
