// placeholder (ui work)
#include "ui/frame.h"
namespace rotlab::ui { void applyInput(AppState&, const FrameInput&) {} }
