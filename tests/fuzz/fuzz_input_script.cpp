// libFuzzer target: the capture's --input script reader (app/files/input_script.h). Accepted
// events have frames in 0..kMaxScriptFrame, never decreasing, finite pixels and a known
// button; a refusal is one clean line.
#include "app/cli/cli_args.h"
#include "app/files/input_script.h"
#include "fuzz_checks.h"

#include <cstddef>
#include <cstdint>
#include <string_view>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    using namespace rotlab;
    const std::string_view text(reinterpret_cast<const char*>(data), size);
    try {
        const auto events = app::parseInputScript(text, "--input fuzz.txt");
        int previous = 0;
        for (const app::ScriptedMouseEvent& e : events) {
            if (e.frame < previous || e.frame > app::kMaxScriptFrame) fuzz::violated("frame out of order or range");
            previous = e.frame;
            if (!std::isfinite(e.event.position.x) || !std::isfinite(e.event.position.y))
                fuzz::violated("pixel not finite");
            if (e.event.button < 0 || e.event.button > 2) fuzz::violated("unknown button");
        }
    } catch (const app::UsageError& e) {
        fuzz::checkMessage(e.what());
    }
    return 0;
}
