# File formats around the simulation: scenario JSON, trace CSV and HDF5, metrics JSON.
file(GLOB SNAKESIM_IO_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
# The version string (io/version.h), written at every build by cmake/version.cmake (only when it changes).
set(SNAKESIM_VERSION_CPP ${CMAKE_CURRENT_BINARY_DIR}/version.cpp)
add_custom_target(snakesim_version
  COMMAND ${CMAKE_COMMAND} -DVERSION=${PROJECT_VERSION} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DOUT=${SNAKESIM_VERSION_CPP}
          -P ${PROJECT_SOURCE_DIR}/cmake/version.cmake
  BYPRODUCTS ${SNAKESIM_VERSION_CPP}
  COMMENT "snakesim version"
  VERBATIM)
add_library(snakesim_io STATIC ${SNAKESIM_IO_SOURCES} ${SNAKESIM_VERSION_CPP})
add_dependencies(snakesim_io snakesim_version)
target_link_libraries(snakesim_io PUBLIC snakesim_sim nlohmann_json::nlohmann_json fmt::fmt)
target_compile_options(snakesim_io PRIVATE ${SNAKESIM_WARNINGS})
target_compile_definitions(snakesim_io PRIVATE SNAKESIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_include_directories(snakesim_io PRIVATE ${HDF5_INCLUDE_DIRS})
target_compile_definitions(snakesim_io PRIVATE ${HDF5_DEFINITIONS})
target_link_libraries(snakesim_io PUBLIC ${HDF5_C_LIBRARIES})
