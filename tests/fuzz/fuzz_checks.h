// Shared by the fuzz targets: what every accepted input and every refusal must look like.
// A violation traps (libFuzzer saves the input; the replay test fails on it).
#pragma once

#include "math/quat.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string_view>

namespace rotlab::fuzz {

[[noreturn]] inline void violated(const char* what, std::string_view detail = {}) {
    std::fprintf(stderr, "fuzz check failed: %s: %.*s\n", what, static_cast<int>(detail.size()),
                 detail.data());
    std::abort();
}

// A refusal's message: one line, no byte a terminal would act on.
inline void checkMessage(std::string_view message) {
    if (message.empty()) violated("empty message");
    for (const char c : message) {
        const auto b = static_cast<unsigned char>(c);
        if (b < 0x20 || b == 0x7f) violated("control byte in a message", message);
    }
}

// Every quaternion rotlab hands on is unit to 4e-16.
inline void checkUnit(const Quat& q, const char* what) {
    if (!isFinite(q)) violated(what, "not finite");
    if (!(std::abs(norm(q) - 1.0) <= 4e-16)) violated(what, toString(q));
}

inline void checkUnit(const Vec3& v, const char* what) {
    const double n = std::sqrt(v.x * v.x + v.y * v.y + v.z * v.z);
    if (!(std::abs(n - 1.0) <= 4e-16)) violated(what, "direction not unit");
}

}  // namespace rotlab::fuzz
