# Running many scenarios: the headless run, the parallel runner, sweeps, the paper table and the
# reproduction plan and report. On sim/ and io/ only (the figures are drawn by the app through ui/).
file(GLOB SNAKESIM_BATCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(snakesim_batch STATIC ${SNAKESIM_BATCH_SOURCES})
target_link_libraries(snakesim_batch PUBLIC snakesim_io snakesim_sim nlohmann_json::nlohmann_json fmt::fmt
                                     Threads::Threads ${SNAKESIM_NLOPT})
target_compile_options(snakesim_batch PRIVATE ${SNAKESIM_WARNINGS})
