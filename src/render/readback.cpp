// readFramebuffer: glReadPixels of the default framebuffer, flipped to top-down rows.
#include "render/readback.h"

#include "render/gl.h"

#include <algorithm>
#include <stdexcept>

namespace rotlab::render {

RgbaImage readFramebuffer(int width, int height) {
    if (width <= 0 || height <= 0) throw std::invalid_argument("readFramebuffer: empty size");
    RgbaImage image(width, height);
    GLint previousFramebuffer = 0;
    glGetIntegerv(GL_READ_FRAMEBUFFER_BINDING, &previousFramebuffer);
    glBindFramebuffer(GL_READ_FRAMEBUFFER, 0);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadPixels(0, 0, width, height, GL_RGBA, GL_UNSIGNED_BYTE, image.rgba.data());
    glBindFramebuffer(GL_READ_FRAMEBUFFER, static_cast<GLuint>(previousFramebuffer));
    // Row 0 of glReadPixels is the bottom one: swap rows to put the top row first.
    const std::size_t rowBytes = 4 * static_cast<std::size_t>(width);
    for (int top = 0, bottom = height - 1; top < bottom; ++top, --bottom) {
        std::swap_ranges(image.rgba.begin() + static_cast<std::ptrdiff_t>(rowBytes * top),
                         image.rgba.begin() + static_cast<std::ptrdiff_t>(rowBytes * (top + 1)),
                         image.rgba.begin() + static_cast<std::ptrdiff_t>(rowBytes * bottom));
    }
    return image;
}

}  // namespace rotlab::render
