// Keys from a file of recorded orientations, in the layouts such data is published in:
//
//   csv    rotlab's CSV: rows w,x,y,z or t,w,x,y,z (a headerless 4- or 5-column file is
//          always read this way), or a header row naming its columns in any order:
//            time         t | time | timestamp (EuRoC's "#timestamp [ns]": nanoseconds)
//            quaternion   w x y z | qw qx qy qz | q_w … | quat_w … | q_RS_w … (EuRoC)
//            translation  tx ty tz | px py pz | t_x … | p_x … | pos_x … | p_RS_R_x … (EuRoC)
//          names are matched without case, quotes ("qw" as R writes it) and a trailing unit
//          in brackets ("p_RS_R_x [m]"); other columns are ignored (not even read as numbers).
//          A header may start with '#' (EuRoC's does); any other '#' line is a comment.
//   tum    TUM RGB-D: blank-separated "timestamp tx ty tz qx qy qz qw", '#' comments.
//   euroc  a csv whose time is in nanoseconds whatever its header says.
//   kitti  KITTI odometry poses: 12 blank-separated numbers a row, the 3x4 [R | t] row-major;
//          the times are the row indices; R becomes a quaternion by math's fromMat3 (a row
//          whose R is not a rotation to kRotationMatrixTolerance = 1e-6 is refused).
//   auto   (the default) the first data row decides: commas → csv (a header saying ns → its
//          time in ns), 8 blank-separated numbers → tum, 12 → kitti.
//
// Times are seconds (a nanosecond column divided by 1e9). Blank lines are skipped; CRLF line
// ends are fine; a leading UTF-8 byte order mark (Excel's "CSV UTF-8") is skipped.
//
// Real data's quirks, each kind of warning summarized in ONE line (its first occurrence, then
// how many more and their first lines: "…; 62 more like it (lines 4, 5, 6, 7, 8, ...)"):
//   - a sign flip, q_{k−1}·q_k < 0 between consecutive rows AS GIVEN (q → −q: the same
//     rotation, but an interpolation between them would go the long way): one event per such
//     pair, fixed or not; fixSignFlips negates every row from a flip to the next one, so the
//     rows after one real flip need (and report) nothing more;
//   - a jump: the angle of q_{k−1}⁻¹ q_k larger than maxJump (sign-free: a flip is no jump);
//   - a non-unit row, normalized: | |q| − 1 | beyond what its printed digits allow, i.e. beyond
//     max(kNonUnitTolerance, sqrt(Σ h_i²)) with h_i half a unit of component i's last printed
//     decimal (0 for a component without a decimal point): four-decimal data is normalized
//     silently. |q| is computed scale-safely (1e200 and 1e-170 rows say their true length);
//   - a time equal to the row before's: the later row dropped.
// A time going back, a bad row (wrong number of columns, not a number, a zero quaternion, an R
// that is no rotation), a row past maxRows is a UsageError "FILE:LINE: reason" (exit 2).
// `every` N keeps the rows 0, N, 2N, … (counted after repeats are dropped) and the last one;
// the warnings still look at every row.
#pragma once

#include "math/quat.h"
#include "sandbox/app_state.h"

#include <functional>
#include <numbers>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace rotlab::app {

inline constexpr double kNonUnitTolerance = 1e-6;
// A key file is at most this many bytes (app/files/bounded_read.h), this long a line, and this many
// rows kept (sandbox::kMaxKeys: a state holds them all); the reader stops at the first row past.
inline constexpr std::size_t kMaxKeyFileBytes = 64u << 20;
inline constexpr std::size_t kMaxKeyFileLineBytes = 64u << 10;
inline constexpr std::size_t kMaxKeyFileRows = sandbox::kMaxKeys;
inline constexpr double kDefaultMaxJumpRadians = 45.0 * std::numbers::pi / 180.0;

enum class KeysFormat { Auto, Csv, Tum, Euroc, Kitti };
// "auto" | "csv" | "tum" | "euroc" | "kitti".
std::optional<KeysFormat> parseKeysFormat(std::string_view name);
std::string_view toString(KeysFormat format);
// The option value's one-line refusal: "<flag>: expected auto, csv, tum, euroc or kitti, got 'x'".
KeysFormat parseKeysFormatOption(std::string_view flag, std::string_view text);
// --every N: a whole number from 1 to kMaxKeyFileRows; UsageError "<flag>: ..." otherwise.
std::size_t parseEveryOption(std::string_view flag, std::string_view text);

struct KeysCsvOptions {
    double maxJumpRadians = kDefaultMaxJumpRadians;  // a larger step between samples is flagged
    bool fixSignFlips = false;                        // negate the rows from a sign flip to the next
    std::size_t maxRows = kMaxKeyFileRows;            // a kept row past this many is an error
    KeysFormat format = KeysFormat::Auto;
    std::size_t every = 1;  // keep rows 0, N, 2N, … and the last
};

struct KeySample {
    int line = 0;          // 1-based line in the file
    double t = 0.0;        // the time in seconds, or the row's index when there is none
    Quat q;                // normalized (and sign-fixed when asked)
    Vec3 translation{0.0};  // the row's translation (0 when the file has none)
};

struct KeysCsv {
    KeysFormat format = KeysFormat::Csv;  // the layout read (never Auto)
    bool hasTime = false;                 // the rows carry times (t is not the row index)
    bool hasTranslation = false;          // the rows carry translations
    std::vector<KeySample> samples;       // in file order (kept rows only)
    std::vector<std::string> warnings;    // one line per kind: "FILE:LINE: ..."
};

// Reads `text` (named `source` in messages). Throws UsageError for a bad row or no rows.
KeysCsv parseKeysCsv(std::string_view text, std::string_view source, const KeysCsvOptions& options = {});
// Reads the file at `path` line by line (app/files/bounded_read.h: at most kMaxKeyFileBytes; the
// memory held is the kept samples and one line, never the file). Throws UsageError when it
// cannot be read or is too large ("cannot read key file 'x': ..."), or as parseKeysCsv.
KeysCsv readKeysCsv(const std::string& path, const KeysCsvOptions& options = {});

// --keys FILE (the window and capture): the samples become the state's keys c_0 … c_{N−1},
// each the row's rotation and translation; with times, at the file's times less the first
// (keyTimes, seconds from 0), else at 0 … N−1. Each warning is printed on stderr ("rotlab:
// warning: FILE:LINE: ..."); the time and the selected key are brought into the new range.
// UsageError "FILE: N samples; a state holds 2 to 100000 keys" unless 2 ≤ N ≤ kMaxKeys, or as
// readKeysCsv (the state is then unchanged). Returns the warnings it printed (the page shows
// them too).
std::vector<std::string> loadKeysIntoState(const std::string& path, const KeysCsvOptions& options,
                                           sandbox::AppState& state);

}  // namespace rotlab::app
