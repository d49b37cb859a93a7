// libFuzzer target: the key-file reader (app/files/keys_csv.h parseKeysCsv) in all its formats
// (w,x,y,z or t,w,x,y,z, with or without a header, a leading BOM, CRLF, comments). The first
// byte picks the options (--fix-flips, the jump threshold); the rest is the file. An accepted
// file has 1 to kMaxKeyFileRows samples, each unit, on increasing lines (t increasing when
// there is a t column); every warning and refusal is one clean line.
#include "app/cli/cli_args.h"
#include "app/files/keys_csv.h"
#include "fuzz_checks.h"

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string_view>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    using namespace rotlab;
    if (size == 0) return 0;
    app::KeysCsvOptions options;
    options.fixSignFlips = (data[0] & 1u) != 0;
    options.maxJumpRadians = (data[0] >> 1) * 0.05;  // 0 (every step a jump) … 6.35 rad
    const std::string_view text(reinterpret_cast<const char*>(data + 1), size - 1);
    try {
        const app::KeysCsv csv = app::parseKeysCsv(text, "fuzz.csv", options);
        if (csv.samples.empty() || csv.samples.size() > app::kMaxKeyFileRows) fuzz::violated("sample count out of range");
        for (std::size_t i = 0; i < csv.samples.size(); ++i) {
            const app::KeySample& s = csv.samples[i];
            fuzz::checkUnit(s.q, "a key sample");
            if (!std::isfinite(s.t)) fuzz::violated("t not finite");
            if (i > 0 && !(s.line > csv.samples[i - 1].line)) fuzz::violated("lines not increasing");
            if (i > 0 && csv.hasTime && !(s.t > csv.samples[i - 1].t)) fuzz::violated("t not increasing");
            if (i > 0 && options.fixSignFlips && dot(csv.samples[i - 1].q, s.q) < 0.0)
                fuzz::violated("a sign flip left in with --fix-flips");
        }
        for (const std::string& warning : csv.warnings) fuzz::checkMessage(warning);
    } catch (const app::UsageError& e) {
        fuzz::checkMessage(e.what());
    }
    return 0;
}
