// libFuzzer target: the demo loader from bytes (app/files/demo.h parseDemo): the state codec on the
// demo's text, then its "input" replayed through sandbox::applyInput. An accepted demo has a card
// and a state in every documented range that round-trips; a refusal is one clean line.
#include "app/cli/cli_args.h"
#include "app/files/demo.h"
#include "fuzz_state_checks.h"

#include <cstddef>
#include <cstdint>
#include <string>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    using namespace rotlab;
    const std::string text(reinterpret_cast<const char*>(data), size);
    try {
        const app::Demo demo = app::parseDemo(text, "fuzz.json", "demo file 'fuzz.json'");
        if (!demo.state.card) fuzz::violated("a demo without a card");
        if (demo.state.drag || demo.state.s3Drag) fuzz::violated("a drag left running after the replay");
        fuzz::checkState(demo.state);
    } catch (const app::UsageError& e) {
        fuzz::checkMessage(e.what());
    }
    return 0;
}
