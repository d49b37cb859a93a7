// The state file's JSON (app/files/state_file.h) as the ui layer's copy/paste codec: both hosts
// hand this to ui::Frame so Ctrl+C / Ctrl+V speak the state-file format.
#pragma once

#include "app/files/state_file.h"
#include "sandbox/frame_input.h"

namespace rotlab::app {

// serialize = serializeState, parse = parseState over the current state.
inline sandbox::StateCodec stateFileCodec() {
    sandbox::StateCodec codec;
    codec.serialize = [](const sandbox::AppState& s) { return serializeState(s); };
    codec.parse = [](const std::string& json, const sandbox::AppState& current) {
        return parseState(json, current);
    };
    return codec;
}

}  // namespace rotlab::app
