// The numbers every way into rotlab shares, so that one flag means one range everywhere.
#pragma once

#include <cstddef>

namespace rotlab::app {

// --frames N, for the window (render N frames, then exit) and for capture (N pictures).
inline constexpr int kMaxFrames = 10000;
// The largest FRAME an --input script may name (frames with no event cost nothing: the
// replay renders only frames that have events, then the settle frames).
inline constexpr int kMaxScriptFrame = 100000;
// The largest --input script, in bytes (about 200,000 events).
inline constexpr std::size_t kMaxScriptBytes = 4u << 20;

}  // namespace rotlab::app
