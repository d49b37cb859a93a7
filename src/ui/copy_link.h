// The inspector's "Copy link" button, for hosts that have a link to share (StateCodec::copyLink,
// the web page). Kept apart from the inspector's own file while the panels are being split.
#pragma once

#include "ui/app_state.h"
#include "ui/frame.h"

namespace rotlab::ui {

// When codec.copyLink is set and the inspector is shown: a "Copy link" button appended to the
// inspector's window; a click calls codec.copyLink(state) and says so in the status line.
void drawCopyLinkButton(AppState& state, const StateCodec& codec);

}  // namespace rotlab::ui
