# The frontend: .sym text to the IR (GiNaC lives here and in codegen, never in the runtime).
add_library(singc_frontend STATIC
  src/parser.cpp
  src/resolve.cpp
  src/resolve_linkage.cpp
  src/slice.cpp
  src/vector_algebra.cpp
  src/velocity.cpp
  src/linkage.cpp
  src/planar_linkage.cpp
  src/spatial_placement.cpp
  src/spatial_velocity.cpp
  src/rigid_motion.cpp
  src/mobility.cpp
  src/assembly_equations.cpp
  src/pose.cpp
  src/numeric_polynomial.cpp
  src/names.cpp
  src/urdf.cpp
  src/urdf_frames.cpp
  src/quadratic_form.cpp
  src/systems.cpp
  src/print.cpp
  src/expression_text.cpp
  src/frontend.cpp)
target_include_directories(singc_frontend PUBLIC include PRIVATE src)
# The runtime provides the numeric helpers (interval enclosures) shared with the solvers.
target_link_libraries(singc_frontend PUBLIC PkgConfig::GINAC singc::runtime
  PRIVATE Eigen3::Eigen tinyxml2::tinyxml2)
singc_warnings(singc_frontend)
