// Keys from a CSV of samples, the kind of file an IMU or a motion-capture export gives:
//
//   w,x,y,z          one unit quaternion per row
//   t,w,x,y,z        with a time column (strictly increasing)
//
// A header row naming exactly those columns ("t" may also be "time"; case and spaces are
// ignored) is allowed; without one the first data row's count (4 or 5) decides. Blank lines
// and lines starting with '#' are skipped; CRLF line ends are fine. The reader flags what such
// data usually hides, one warning line each (the line named):
//   - a sign flip between consecutive samples, q_k·q_{k+1} < 0 (q → −q: the same rotation,
//     but an interpolation between them would go the long way); fixSignFlips negates the row;
//   - a jump: the rotation angle of q_k⁻¹ q_{k+1} larger than maxJump (sign-free: a pure flip
//     is no jump);
//   - a non-unit row, | |q| − 1 | > kNonUnitTolerance: normalized.
// A bad row (wrong number of columns, not a number, a zero quaternion, t not increasing, a row
// past maxRows) is a UsageError "FILE:LINE: reason" (exit 2). A leading UTF-8 byte order mark
// (Excel's "CSV UTF-8") is skipped. |q| in a warning is computed scale-safely (1e200 and
// 1e-170 rows say their true length).
#pragma once

#include "math/quat.h"
#include "ui/app_state.h"

#include <numbers>
#include <string>
#include <string_view>
#include <vector>

namespace rotlab::app {

inline constexpr double kNonUnitTolerance = 1e-6;
// A key file is at most this many bytes (app/bounded_read.h) and data rows: a state holds
// at most ui::kMaxKeys keys, so the reader stops at the first row past them.
inline constexpr std::size_t kMaxKeyFileBytes = 64u << 20;
inline constexpr std::size_t kMaxKeyFileRows = ui::kMaxKeys;
inline constexpr double kDefaultMaxJumpRadians = 45.0 * std::numbers::pi / 180.0;

struct KeysCsvOptions {
    double maxJumpRadians = kDefaultMaxJumpRadians;  // a larger step between samples is flagged
    bool fixSignFlips = false;                        // negate a row whose dot with the one before is < 0
    std::size_t maxRows = kMaxKeyFileRows;            // a data row past this many is an error
};

struct KeySample {
    int line = 0;    // 1-based line in the file
    double t = 0.0;  // the t column, or the row's index when there is none
    Quat q;          // normalized (and sign-fixed when asked)
};

struct KeysCsv {
    bool hasTime = false;               // the file has a t column
    std::vector<KeySample> samples;     // in file order
    std::vector<std::string> warnings;  // one line each: "FILE:LINE: ..."
};

// Reads `text` (named `source` in messages). Throws UsageError for a bad row or no rows.
KeysCsv parseKeysCsv(std::string_view text, std::string_view source, const KeysCsvOptions& options = {});
// Reads the file at `path` (app/bounded_read.h: at most kMaxKeyFileBytes). Throws UsageError
// when it cannot be read or is too large ("cannot read key file 'x': ..."), or as parseKeysCsv.
KeysCsv readKeysCsv(const std::string& path, const KeysCsvOptions& options = {});

// --keys FILE.csv (the window and capture): the samples become the state's keys c_0 … c_{N−1}
// at times 0 … N−1 (a t column orders the rows only), rotations with t = 0; each warning is
// printed on stderr ("rotlab: warning: FILE:LINE: ..."); the time and the selected key are
// brought into the new range. UsageError "FILE: N samples; a state holds 2 to 64 keys" unless
// 2 ≤ N ≤ 64, or as readKeysCsv.
void loadKeysIntoState(const std::string& path, const KeysCsvOptions& options, ui::AppState& state);

}  // namespace rotlab::app
