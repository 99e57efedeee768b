# The engine every front end drives (the window, the headless renderer, scripted sessions, the soak, the
# tests): the Session, its requests and loop, steering, the scene description, scripts, the state dump.
# Plain C++ on sim/ and io/: no ImGui, GLFW or GL.
file(GLOB SNAKESIM_SESSION_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(snakesim_session STATIC ${SNAKESIM_SESSION_SOURCES})
target_link_libraries(snakesim_session PUBLIC snakesim_io snakesim_sim nlohmann_json::nlohmann_json fmt::fmt)
target_compile_options(snakesim_session PRIVATE ${SNAKESIM_WARNINGS})
