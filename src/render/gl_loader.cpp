// placeholder: the glad loader lands here (render work)
#include "render/gl_context.h"
namespace rotlab::render { bool loadGl(GetProcAddress) { return false; } }
