// The state file's JSON (app/state_file.h) as the ui layer's copy/paste codec: both hosts
// hand this to ui::Frame so Ctrl+C / Ctrl+V speak the state-file format.
#pragma once

#include "app/state_file.h"
#include "ui/frame.h"

namespace rotlab::app {

// serialize = serializeState, parse = parseState over the current state.
inline ui::StateCodec stateFileCodec() {
    ui::StateCodec codec;
    codec.serialize = [](const ui::AppState& s) { return serializeState(s); };
    codec.parse = [](const std::string& json, const ui::AppState& current) {
        return parseState(json, current);
    };
    return codec;
}

}  // namespace rotlab::app
