# Command-line tools: singc itself.
add_executable(singc singc/main.cpp)
target_link_libraries(singc PRIVATE singc_codegen CLI11::CLI11)
singc_warnings(singc)
set_target_properties(singc PROPERTIES EXPORT_NAME compiler)
add_executable(singc::compiler ALIAS singc)
add_subdirectory(singplot)
