# The interactive simulator's drawing and editing code (Dear ImGui), and the ImGui backends.
#
# Debian's libimgui.a carries prebuilt backends whose OpenGL 3 loader dlopens libGL.so.1 and fails under
# OSMesa, so the GLFW and OpenGL 3 backends are compiled here from the package's example sources with the
# imgl3w loader and a custom init (imgl3wInit2 with GLFW's or OSMesa's proc-address function). They form
# an OBJECT library so that their objects always win over the prebuilt ones in libimgui.a
# (docs/architecture.md, "The graphics stack on Debian 12"). Nothing links libGL: every gl* call goes
# through the loader.
set(SNAKESIM_IMGUI_BACKENDS_DIR /usr/share/doc/libimgui-dev/examples/backends)
foreach(f imgui_impl_glfw.cpp imgui_impl_opengl3.cpp)
  if(NOT EXISTS ${SNAKESIM_IMGUI_BACKENDS_DIR}/${f})
    message(FATAL_ERROR "snakesim needs ${SNAKESIM_IMGUI_BACKENDS_DIR}/${f}: install the Debian package 'libimgui-dev'")
  endif()
endforeach()
if(NOT EXISTS /usr/include/imgui/backends/imgui_impl_opengl3_loader.h)
  message(FATAL_ERROR "snakesim needs imgui_impl_opengl3_loader.h: install the Debian package 'libimgui-dev'")
endif()

add_library(snakesim_imgui_backends OBJECT
  ${SNAKESIM_IMGUI_BACKENDS_DIR}/imgui_impl_glfw.cpp
  ${SNAKESIM_IMGUI_BACKENDS_DIR}/imgui_impl_opengl3.cpp
  backends/gl_loader.cpp)
target_include_directories(snakesim_imgui_backends PUBLIC /usr/include/imgui/backends PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_definitions(snakesim_imgui_backends PUBLIC IMGUI_IMPL_OPENGL_LOADER_CUSTOM GLFW_INCLUDE_NONE)
set_source_files_properties(${SNAKESIM_IMGUI_BACKENDS_DIR}/imgui_impl_opengl3.cpp PROPERTIES
  COMPILE_OPTIONS "-include;imgui_impl_opengl3_loader.h")
# Debian's imgui 1.86 (libimgui-dev 1.86+ds) loader declares `GL3WglProc ptr[53]` in a union with 54 procs
# and imgl3wInit2 fills all 54 through ptr[i]: it works (the union is large enough), but index 53 is out of
# bounds to UBSan. Not our code, so no bounds check in the file that compiles it.
if(SNAKESIM_SANITIZE)
  set_source_files_properties(backends/gl_loader.cpp PROPERTIES COMPILE_OPTIONS "-fno-sanitize=bounds")
endif()
target_link_libraries(snakesim_imgui_backends PUBLIC PkgConfig::IMGUI glfw ${CMAKE_DL_LIBS})
set_target_properties(snakesim_imgui_backends PROPERTIES POSITION_INDEPENDENT_CODE ON)

file(GLOB SNAKESIM_UI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(snakesim_ui STATIC ${SNAKESIM_UI_SOURCES})
target_link_libraries(snakesim_ui PUBLIC snakesim_session snakesim_sim snakesim_io snakesim_figure PkgConfig::IMGUI
                                         snakesim_imgui_backends)
target_compile_options(snakesim_ui PRIVATE ${SNAKESIM_WARNINGS})

# Headless rendering (OSMesa): the same frame function into an offscreen context, for `snakesim render`
# and the screenshot tests. A library of its own so that the tests link it; the window stays in app/.
file(GLOB SNAKESIM_HEADLESS_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/headless/*.cpp)
add_library(snakesim_headless STATIC ${SNAKESIM_HEADLESS_SOURCES})
target_link_libraries(snakesim_headless PUBLIC snakesim_ui PkgConfig::OSMESA)
target_compile_options(snakesim_headless PRIVATE ${SNAKESIM_WARNINGS})
