# singplot: pictures (PNG, SVG, PDF through cairo) and VTK exports of solver results.
# The library holds everything but the command line, so the tests can reuse the transforms.
pkg_check_modules(CAIRO REQUIRED IMPORTED_TARGET cairo)

add_library(singplot_core STATIC read_result.cpp projection.cpp colors.cpp decorations.cpp
  draw_2d.cpp draw_3d.cpp markers.cpp shading.cpp render.cpp vtk_export.cpp)
target_include_directories(singplot_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(singplot_core PUBLIC PkgConfig::CAIRO PRIVATE nlohmann_json::nlohmann_json)
singc_warnings(singplot_core)

# The mechanism drawings (--mechanism) place a linkage with the frontend, so they live apart
# from the plots, whose readers the fuzz target links without GiNaC.
add_library(singplot_mechanism STATIC mechanism_sketch.cpp mechanism_view.cpp)
target_link_libraries(singplot_mechanism PUBLIC singplot_core singc_frontend)
singc_warnings(singplot_mechanism)

# The interactive page (--html) inlines three.js from Debian's libjs-three, read when a page is
# written; its template, html/viewer.html, is compiled in.
find_file(SINGPLOT_THREE_JS three.min.js PATHS /usr/share/javascript/three NO_DEFAULT_PATH
  DOC "three.js for singplot --html (Debian: libjs-three)")
find_file(SINGPLOT_ORBIT_CONTROLS_JS OrbitControls.js
  PATHS /usr/share/javascript/three/examples/js/controls NO_DEFAULT_PATH
  DOC "three.js's OrbitControls for singplot --html (Debian: libjs-three)")
if(NOT SINGPLOT_THREE_JS OR NOT SINGPLOT_ORBIT_CONTROLS_JS)
  message(FATAL_ERROR "singplot --html needs three.js: apt-get install libjs-three "
    "(or tools/install-dependencies.sh)")
endif()
set(viewer_source "${CMAKE_CURRENT_BINARY_DIR}/viewer_template.cpp")
add_custom_command(OUTPUT "${viewer_source}"
  COMMAND ${CMAKE_COMMAND} -DINPUT=${CMAKE_CURRENT_SOURCE_DIR}/html/viewer.html
    -DOUTPUT=${viewer_source} -P ${CMAKE_CURRENT_SOURCE_DIR}/html/embed.cmake
  DEPENDS html/viewer.html html/embed.cmake
  COMMENT "singplot: embedding the page template" VERBATIM)
add_library(singplot_html STATIC html_view.cpp "${viewer_source}")
target_link_libraries(singplot_html PUBLIC singplot_core PRIVATE nlohmann_json::nlohmann_json)
target_compile_definitions(singplot_html PRIVATE SINGPLOT_THREE_JS="${SINGPLOT_THREE_JS}"
  SINGPLOT_ORBIT_CONTROLS_JS="${SINGPLOT_ORBIT_CONTROLS_JS}")
singc_warnings(singplot_html)

add_executable(singplot main.cpp)
target_link_libraries(singplot PRIVATE singplot_mechanism singplot_html CLI11::CLI11)
singc_warnings(singplot)
install(TARGETS singplot RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
