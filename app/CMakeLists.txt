file(GLOB SNAKESIM_APP_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(snakesim ${SNAKESIM_APP_SOURCES})
target_link_libraries(snakesim PRIVATE snakesim_figure snakesim_batch snakesim_session snakesim_io snakesim_sim CLI11::CLI11 fmt::fmt Threads::Threads)
target_compile_options(snakesim PRIVATE ${SNAKESIM_WARNINGS})
snakesim_unity(snakesim 7)
target_compile_definitions(snakesim PRIVATE SNAKESIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
# The interactive window (ui/ and GLFW); OSMesa for the headless renderer. No libGL: GL goes through imgl3w.
target_link_libraries(snakesim PRIVATE snakesim_headless snakesim_ui glfw)
target_link_libraries(snakesim PRIVATE snakesim_bench)
