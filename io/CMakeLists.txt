# File formats around the simulation: scenario JSON, trace CSV and HDF5, metrics JSON.
file(GLOB SNAKESIM_IO_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(snakesim_io STATIC ${SNAKESIM_IO_SOURCES})
target_link_libraries(snakesim_io PUBLIC snakesim_sim nlohmann_json::nlohmann_json fmt::fmt)
target_compile_options(snakesim_io PRIVATE ${SNAKESIM_WARNINGS})
target_compile_definitions(snakesim_io PRIVATE SNAKESIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_include_directories(snakesim_io PRIVATE ${HDF5_INCLUDE_DIRS})
target_compile_definitions(snakesim_io PRIVATE ${HDF5_DEFINITIONS})
target_link_libraries(snakesim_io PUBLIC ${HDF5_C_LIBRARIES})
