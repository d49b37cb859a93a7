// libFuzzer target: the state codec (app/files/state_file.h parseState), the one way every state
// comes in (--state, Ctrl+V, a link). An accepted state is within every documented range and
// round-trips exactly through serializeState; a refused one is one clean line.
#include "app/files/state_file.h"
#include "app/cli/cli_args.h"
#include "fuzz_checks.h"

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    using namespace rotlab;
    const std::string text(reinterpret_cast<const char*>(data), size);
    sandbox::AppState state;
    try {
        state = app::parseState(text);
    } catch (const app::UsageError& e) {
        fuzz::checkMessage(e.what());
        return 0;
    }
    if (state.keys.size() < sandbox::kMinKeys || state.keys.size() > sandbox::kMaxKeys) fuzz::violated("key count out of [2, 64]");
    if (!(state.time >= 0.0 && state.time <= static_cast<double>(state.keys.size() - 1)))
        fuzz::violated("time out of [0, N-1]");
    if (state.selectedKey >= state.keys.size()) fuzz::violated("selected key out of range");
    if (!(state.fontSize >= app::kMinStateFontSize && state.fontSize <= app::kMaxStateFontSize))
        fuzz::violated("font_size out of range");
    std::vector<const Rbt*> rbts{&state.eye};
    for (const Rbt& key : state.keys) rbts.push_back(&key);
    for (const Rbt* m : rbts) {
        fuzz::checkUnit(m->r, "a key or eye rotation");
        for (int i = 0; i < 3; ++i)
            if (!(std::abs(m->t[i]) <= app::kMaxStateTranslation)) fuzz::violated("translation out of range");
    }
    if (state.lastDrag) {
        fuzz::checkUnit(state.lastDrag->quat, "last_drag.quat");
        fuzz::checkUnit(state.lastDrag->v0, "last_drag.v0");
        fuzz::checkUnit(state.lastDrag->v1, "last_drag.v1");
    }
    // Saving and loading again gives the same text (the state round-trips exactly).
    const std::string saved = app::serializeState(state);
    const std::string again = app::serializeState(app::parseState(saved));
    if (saved != again) fuzz::violated("serialize(parse(serialize(s))) != serialize(s)", saved);
    return 0;
}
