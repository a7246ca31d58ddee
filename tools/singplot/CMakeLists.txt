# singplot: pictures (PNG, SVG, PDF through cairo) and VTK exports of solver results.
# The library holds everything but the command line, so the tests can reuse the transforms.
pkg_check_modules(CAIRO REQUIRED IMPORTED_TARGET cairo)

add_library(singplot_core STATIC read_result.cpp projection.cpp colors.cpp decorations.cpp
  draw_2d.cpp draw_3d.cpp render.cpp vtk_export.cpp)
target_include_directories(singplot_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(singplot_core PUBLIC PkgConfig::CAIRO PRIVATE nlohmann_json::nlohmann_json)
singc_warnings(singplot_core)

# The mechanism drawings (--mechanism) place a linkage with the frontend, so they live apart
# from the plots, whose readers the fuzz target links without GiNaC.
add_library(singplot_mechanism STATIC mechanism_sketch.cpp mechanism_view.cpp)
target_link_libraries(singplot_mechanism PUBLIC singplot_core singc_frontend)
singc_warnings(singplot_mechanism)

add_executable(singplot main.cpp)
target_link_libraries(singplot PRIVATE singplot_mechanism CLI11::CLI11)
singc_warnings(singplot)
