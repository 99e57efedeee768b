// The imgl3w OpenGL loader's implementation, compiled once. imgl3wInit2(proc) fills its table from GLFW's
// or OSMesa's proc-address function after a context is made current (ui/gl.h).
#define IMGL3W_IMPL
#include "ui/gl_loader.h"

#include "imgui_impl_opengl3_loader.h"

namespace snakesim::ui {

bool LoadGl(GlGetProcAddress get) { return imgl3wInit2(reinterpret_cast<GL3WGetProcAddressProc>(get)) == 0; }

}  // namespace snakesim::ui
