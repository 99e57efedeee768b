# The simulation library: Eigen and Box2D only (no UI, no GL, no I/O formats).
file(GLOB SNAKESIM_SIM_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(snakesim_sim STATIC ${SNAKESIM_SIM_SOURCES})
target_include_directories(snakesim_sim PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(snakesim_sim PUBLIC Eigen3::Eigen box2d::box2d)
target_compile_options(snakesim_sim PRIVATE ${SNAKESIM_WARNINGS})
