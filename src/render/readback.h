// Reading the current context's pixels back to memory: the screenshot API that capture, the
// window's --screenshot and the render tests share.
#pragma once

#include "render/image.h"

namespace rotlab::render {

// The default framebuffer's width × height pixels from its bottom-left corner, as RGBA8
// rows top-down (glReadPixels reads bottom-up; rows are flipped). Waits for the GPU to finish.
RgbaImage readFramebuffer(int width, int height);

}  // namespace rotlab::render
