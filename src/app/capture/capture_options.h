// The command line of `rotlab capture`: its --help text and its options, parsed and checked
// against one table (app/cli/options.h) before any file is read or any context made.
#pragma once

#include "app/files/output_format.h"
#include "app/files/run_options.h"
#include "math/euler.h"
#include "math/quat.h"
#include "math/spline.h"

#include <optional>
#include <string>
#include <vector>

namespace rotlab::app {

// `rotlab capture --help`.
extern const char* const kCaptureUsage;

enum class PaneCrop { All, Matrix, Euler, Quat, S3 };  // S3: the quaternion pane showing S³

struct Size {
    int width = 0;
    int height = 0;
};

inline constexpr int kCaptureDefaultWidth = 1600;
inline constexpr int kCaptureDefaultHeight = 900;
inline constexpr double kTurnsSweep = -1.0;  // --turns sweep
inline constexpr double kMinScale = 1.0, kMaxScale = 4.0;  // --scale

// The run options (--state, --demo, --keys and how it is read, --state-out) as the window's.
struct CaptureOptions : RunOptions {
    std::string output;
    Size size{kCaptureDefaultWidth, kCaptureDefaultHeight};
    double scale = 1.0;  // device pixels per logical pixel, [kMinScale, kMaxScale]
    std::optional<double> alpha;
    std::optional<double> time;  // checked against the keys' range once the state is known
    std::optional<SplineScheme> scheme;
    std::optional<Quat> from, to;
    PaneCrop pane = PaneCrop::All;
    std::optional<float> fontSize;
    bool noInspector = false;
    std::optional<int> frames;
    std::optional<Size> sheet;  // columns × rows
    std::optional<std::string> inputFile;
    OutputFormat format = OutputFormat::Png;
    std::optional<double> fps;
    std::optional<int> loop;
    bool pingPong = false;
    std::optional<std::string> caption;
    std::optional<EulerConvention> euler;
    bool noRings = false;
    std::optional<double> turns;  // the step, or kTurnsSweep
    bool help = false;
};

// `rotlab capture ARGS...` → the options, every value checked (UsageError naming the flag:
// a bad value, an unknown or repeated option, a conflicting pair, a missing -o, an output
// that cannot take what was asked, e.g. --frames onto a device). With --help, only help.
CaptureOptions parseCaptureOptions(const std::vector<std::string>& args);

}  // namespace rotlab::app
