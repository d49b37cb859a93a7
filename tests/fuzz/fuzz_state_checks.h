// Shared by the fuzz targets that end in a state (the link decoder, the demo loader): what
// every accepted state must look like. A violation traps (fuzz_checks.h).
#pragma once

#include "app/files/state_file.h"
#include "fuzz_checks.h"
#include "sandbox/app_state.h"

#include <cmath>
#include <string>
#include <vector>

namespace rotlab::fuzz {

// Every documented range holds, every rotation is unit, the card within its limits, and the
// state round-trips exactly through serializeState.
inline void checkState(const sandbox::AppState& state) {
    if (state.keys.size() < sandbox::kMinKeys || state.keys.size() > sandbox::kMaxKeys) violated("key count out of [2, 64]");
    if (!(state.time >= 0.0 && state.time <= static_cast<double>(state.keys.size() - 1)))
        violated("time out of [0, N-1]");
    if (state.selectedKey >= state.keys.size()) violated("selected key out of range");
    if (!(state.fontSize >= app::kMinStateFontSize && state.fontSize <= app::kMaxStateFontSize))
        violated("font_size out of range");
    std::vector<const Rbt*> rbts{&state.eye};
    for (const Rbt& key : state.keys) rbts.push_back(&key);
    for (const Rbt* m : rbts) {
        checkUnit(m->r, "a key or eye rotation");
        for (int i = 0; i < 3; ++i)
            if (!(std::abs(m->t[i]) <= app::kMaxStateTranslation)) violated("translation out of range");
    }
    if (state.lastDrag) {
        checkUnit(state.lastDrag->quat, "last_drag.quat");
        checkUnit(state.lastDrag->v0, "last_drag.v0");
        checkUnit(state.lastDrag->v1, "last_drag.v1");
    }
    if (state.card && (state.card->title.empty() || state.card->title.size() > app::kMaxCardTitleBytes ||
                       state.card->text.size() > app::kMaxCardTextBytes ||
                       state.card->claim.size() > app::kMaxCardClaimBytes))
        violated("card string out of its limit");
    const std::string saved = app::serializeState(state);
    const std::string again = app::serializeState(app::parseState(saved));
    if (saved != again) violated("serialize(parse(serialize(s))) != serialize(s)", saved);
}

}  // namespace rotlab::fuzz
