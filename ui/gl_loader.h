#pragma once
// The OpenGL loader (imgl3w, from the ImGui OpenGL 3 backend) without its GL declarations, for code that
// includes another GL header (OSMesa's) or none. Every gl* call of snakesim goes through this table.
namespace snakesim::ui {

using GlProc = void (*)();
using GlGetProcAddress = GlProc (*)(const char* name);

// Fills the table from the current context's proc-address function (glfwGetProcAddress,
// OSMesaGetProcAddress). False if that fails or the context is older than OpenGL 3.
bool LoadGl(GlGetProcAddress get);

}  // namespace snakesim::ui
