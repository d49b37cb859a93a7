// A synthetic recording in TUM's layout (`timestamp tx ty tz qx qy qz qw`, blank-separated,
// four and six decimals as TUM prints them): `rows` poses 10 ms apart turning about z while
// the position runs round a circle. Written for the key-file tests at real size.
#pragma once

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>

namespace rotlab::testing {

inline void writeTumRecording(const std::filesystem::path& path, int rows, bool withHeader) {
    std::ofstream out(path);
    if (withHeader) out << "# timestamp tx ty tz qx qy qz qw\n";
    char row[160];
    for (int i = 0; i < rows; ++i) {
        const double a = 0.001 * i;
        std::snprintf(row, sizeof row, "%.4f %.4f %.4f %.4f %.6f %.6f %.6f %.6f\n", 1305031098.0 + 0.01 * i,
                      std::cos(a), std::sin(a), 0.0, 0.0, 0.0, std::sin(a / 2), std::cos(a / 2));
        out << row;
    }
}

}  // namespace rotlab::testing
