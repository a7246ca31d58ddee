# The frontend: .sym text (or a URDF file) to the IR (GiNaC lives here and in codegen, never in
# the runtime). Its folders are its stages, in the order frontend.cpp runs them.
add_library(singc_frontend STATIC
  # language/: the .sym language, parsed and resolved (names, lowering to polynomials)
  src/language/parser.cpp
  src/language/resolve.cpp
  src/language/resolve_linkage.cpp
  src/language/vector_algebra.cpp
  # urdf/: a robot's URDF file read into the same linkage
  src/urdf/urdf.cpp
  src/urdf/urdf_frames.cpp
  # linkage/: links and joints to loop equations and the velocity matrix
  src/linkage/linkage.cpp
  src/linkage/planar_linkage.cpp
  src/linkage/spatial_placement.cpp
  src/linkage/spatial_velocity.cpp
  src/linkage/rigid_motion.cpp
  # assembly/: linkages assembled numerically (mobility checks, poses for drawing)
  src/assembly/mobility.cpp
  src/assembly/assembly_equations.cpp
  src/assembly/pose.cpp
  src/assembly/numeric_polynomial.cpp
  # systems/: the sets' systems in quadratic form, slices, the equations form's L
  src/systems/velocity.cpp
  src/systems/slice.cpp
  src/systems/quadratic_form.cpp
  src/systems/systems.cpp
  # text/: how things are written (identifiers, expressions, the IR)
  src/text/decimal.cpp
  src/text/names.cpp
  src/text/print.cpp
  src/text/expression_text.cpp
  src/frontend.cpp)
target_include_directories(singc_frontend PUBLIC include PRIVATE src)
# The runtime provides the numeric helpers (interval enclosures) shared with the solvers.
target_link_libraries(singc_frontend PUBLIC PkgConfig::GINAC singc::runtime
  PRIVATE Eigen3::Eigen tinyxml2::tinyxml2)
singc_warnings(singc_frontend)
