# File formats around the simulation: scenario JSON, trace CSV, metrics JSON.
file(GLOB SNAKESIM_IO_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(snakesim_io STATIC ${SNAKESIM_IO_SOURCES})
target_link_libraries(snakesim_io PUBLIC snakesim_sim nlohmann_json::nlohmann_json fmt::fmt)
target_compile_options(snakesim_io PRIVATE ${SNAKESIM_WARNINGS})
target_compile_definitions(snakesim_io PRIVATE SNAKESIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
