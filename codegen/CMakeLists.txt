# Codegen: the IR to C++ sources for one mechanism, and their build into a solver binary.
configure_file(src/build_config.hpp.in "${CMAKE_CURRENT_BINARY_DIR}/build_config.hpp" @ONLY)

add_library(singc_codegen STATIC
  src/c_expression.cpp
  src/emit_model.cpp
  src/emit_project.cpp
  src/build.cpp
  src/solver_cache.cpp)
target_include_directories(singc_codegen PUBLIC include
  PRIVATE src "${CMAKE_CURRENT_BINARY_DIR}")
target_link_libraries(singc_codegen PUBLIC singc_frontend)
singc_warnings(singc_codegen)
