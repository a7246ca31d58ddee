# singplot: pictures (PNG, SVG, PDF through cairo) and VTK exports of solver results.
# The library holds everything but the command line, so the tests can reuse the transforms.
pkg_check_modules(CAIRO REQUIRED IMPORTED_TARGET cairo)

add_library(singplot_core STATIC read_result.cpp projection.cpp colors.cpp decorations.cpp
  draw_2d.cpp draw_3d.cpp render.cpp vtk_export.cpp)
target_include_directories(singplot_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(singplot_core PUBLIC PkgConfig::CAIRO PRIVATE nlohmann_json::nlohmann_json)
singc_warnings(singplot_core)

add_executable(singplot main.cpp)
target_link_libraries(singplot PRIVATE singplot_core CLI11::CLI11)
singc_warnings(singplot)
