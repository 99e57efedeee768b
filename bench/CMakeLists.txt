# The measurements behind `snakesim bench`. The frame figures (frame_bench.cpp) draw through the headless
# renderer, so the library links ui/headless; the loop figures use sim/ and io/ only.
file(GLOB SNAKESIM_BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(snakesim_bench STATIC ${SNAKESIM_BENCH_SOURCES})
target_link_libraries(snakesim_bench PUBLIC snakesim_batch snakesim_session snakesim_io snakesim_sim fmt::fmt PRIVATE snakesim_headless)
target_compile_options(snakesim_bench PRIVATE ${SNAKESIM_WARNINGS})
# py_step_us (python_bench.cpp) runs the module from the build tree with its interpreter.
if(SNAKESIM_PYTHON)
  target_compile_definitions(snakesim_bench PRIVATE SNAKESIM_PYTHON_EXECUTABLE="${SNAKESIM_PYTHON_EXECUTABLE}"
                                                    SNAKESIM_PYTHON_DIR="${SNAKESIM_PYTHON_DIR}")
endif()
