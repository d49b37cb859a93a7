// render::loadGl: fills glad's function pointers from the host's get-proc-address.
#include "render/gl.h"
#include "render/gl_context.h"

namespace rotlab::render {

bool loadGl(GetProcAddress getProcAddress) {
    if (getProcAddress == nullptr) return false;
    // GlProc and GLADapiproc are both `void (*)(void)`: the same function-pointer type.
    const int version = gladLoadGL(reinterpret_cast<GLADloadfunc>(getProcAddress));
    if (version == 0) return false;
    return GLAD_VERSION_MAJOR(version) > 3 ||
           (GLAD_VERSION_MAJOR(version) == 3 && GLAD_VERSION_MINOR(version) >= 3);
}

}  // namespace rotlab::render
