# Figures as data (figure.h), their markup and layout, the figures of traces and cairo's PNG/SVG/PDF files.
# No ImGui: the widget that draws the same figures is ui/figure_draw.h.
file(GLOB SNAKESIM_FIGURE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(snakesim_figure STATIC ${SNAKESIM_FIGURE_SOURCES})
target_link_libraries(snakesim_figure PUBLIC snakesim_io snakesim_sim fmt::fmt PRIVATE PkgConfig::CAIRO)
target_compile_options(snakesim_figure PRIVATE ${SNAKESIM_WARNINGS})
