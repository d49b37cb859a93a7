// How a key file's rows are laid out (app/files/keys_csv.h): the format names, and the layout
// (which field holds the time, the quaternion, the translation) that a header or the first
// data row declares: rotlab's CSV, a CSV with named columns (EuRoC's included), TUM, KITTI.
// The row reader (keys_csv.cpp) reads every row through the layout decided here.
#pragma once

#include "app/files/keys_csv.h"

#include <array>
#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace rotlab::app::keyfile {

// Where each value of a row sits: field indices (−1: absent), and how the row is split.
struct Layout {
    KeysFormat format = KeysFormat::Csv;  // the format read (never Auto)
    bool blankSeparated = false;
    std::size_t fields = 0;    // fields a row has
    int time = -1;             // the time field
    double timeScale = 1.0;    // seconds per unit of it
    std::array<int, 4> q{-1, -1, -1, -1};   // w, x, y, z
    std::array<int, 3> t{-1, -1, -1};       // translation x, y, z
    bool kitti = false;        // 12 fields: R row-major with t in fields 3, 7, 11
    int headerLine = 0;        // the header's line, 0 without one
    std::string describe;      // "4 comma-separated numbers", for the count's message
    bool byColumnName = false; // a bad number is named by its column (a header with extra columns)
};

// `s` without leading and trailing blanks (spaces, tabs).
std::string_view trimmedView(std::string_view s);
// The fields of `line` between commas (empty ones kept), into `out`.
void splitCommas(std::string_view line, std::vector<std::string_view>& out);
// The blank-separated fields of `line` (runs of blanks are one separator), into `out`.
void splitBlanks(std::string_view line, std::vector<std::string_view>& out);
// How many blank-separated fields `line` has.
std::size_t blankFields(std::string_view line);

// A '#' line before any data, line `line` of `source`: EuRoC's header ("#timestamp
// [ns],p_RS_R_x [m],...") when it names a quaternion and `requested` reads CSVs; nullopt for
// a comment. Throws UsageError "SOURCE:LINE: ..." for a header that is inconsistent.
std::optional<Layout> commentHeaderLayout(std::string_view text, KeysFormat requested,
                                          std::string_view source, int line);
// The first line that is not blank or a comment, line `line` of `source`: a header (the
// layout's headerLine is `line`), or data whose shape decides (auto: commas → csv, 8 blank-
// separated numbers → tum, 12 → kitti). Throws UsageError "SOURCE:LINE: ..." when it fits
// no layout.
Layout firstLineLayout(std::string_view text, KeysFormat requested, std::string_view source, int line);

}  // namespace rotlab::app::keyfile
